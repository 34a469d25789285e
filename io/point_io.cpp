#include "flowcert/io/point_io.h"

#include "flowcert/io/mesh_io.h"

#include "flowcert/kernel/power_kernel.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <sstream>

namespace flowcert {

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  for (char c : line) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\r' || c == ';') {
      if (!current.empty()) fields.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) fields.push_back(current);
  return fields;
}

std::string strip_comment(const std::string& line) {
  const auto hash = line.find('#');
  return hash == std::string::npos ? line : line.substr(0, hash);
}

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
  throw InputError(name + ":" + std::to_string(line) + ": " + what);
}

struct NumberParser {
  const std::string& name;
  ArithmeticMode mode;

  // Returns the exact rational (exact mode) or fills `as_double` (double mode).
  void parse(const std::string& field, std::size_t line, Rational& exact, double& as_double) const {
    std::string error;
    if (mode == ArithmeticMode::DoubleInput && field.find('/') == std::string::npos) {
      // Fast path: glibc's strtod is correctly rounded; validate the syntax exactly anyway.
      errno = 0;
      char* end = nullptr;
      as_double = std::strtod(field.c_str(), &end);
      const bool syntax_ok = end == field.c_str() + field.size();
      if (syntax_ok && std::isfinite(as_double) && errno == 0) {
        std::string lower = field;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lower.find_first_of("xpn") == std::string::npos) return;  // no hex, nan, inf
      }
    }
    if (!parse_exact_rational(field, exact, error)) fail(name, line, error);
    if (mode == ArithmeticMode::DoubleInput) {
      as_double = nearest_double(exact);
      if (!std::isfinite(as_double))
        fail(name, line, "'" + field + "' overflows a double (use --exact-input)");
      if (as_double == 0 && exact != 0)
        fail(name, line, "'" + field + "' underflows to 0 as a double (use --exact-input)");
    }
  }
};

}  // namespace

PointReadResult parse_points(const std::string& text, const std::string& name,
                             const PointReadOptions& options) {
  if (options.dimension != 0 && options.dimension != 2 && options.dimension != 3)
    throw InputError("dimension must be 2 or 3, not " + std::to_string(options.dimension));
  std::istringstream in(text);
  std::string raw;
  std::size_t line_number = 0;

  struct Row {
    std::vector<Rational> exact;
    std::vector<double> approx;
    std::size_t line;
  };
  std::vector<Row> rows;
  const int extra = options.weighted ? 1 : 0;
  int dimension = options.dimension;
  std::string format = "xyz";
  long off_vertices_left = -1;  // OFF: vertices still to read; -1 = not OFF / header pending
  bool off_header_pending = false;
  int ignored_columns = 0;  // the normals of an "x y z nx ny nz" file
  const NumberParser parser{name, options.mode};

  while (std::getline(in, raw)) {
    ++line_number;
    const std::vector<std::string> fields = split_fields(strip_comment(raw));
    if (fields.empty()) continue;
    if (rows.empty() && format == "xyz" && !off_header_pending &&
        (fields[0] == "OFF" || fields[0] == "COFF" || fields[0] == "NOFF")) {
      if (fields[0] != "OFF") fail(name, line_number, "only plain OFF is supported, not " + fields[0]);
      if (options.weighted) fail(name, line_number, "OFF files carry no weights; drop --weighted");
      if (dimension == 2) fail(name, line_number, "OFF vertices are 3D; drop --dim 2");
      format = "off";
      dimension = 3;
      off_header_pending = true;
      if (fields.size() == 1) continue;
      // "OFF nv nf ne" on one line is also accepted.
    }
    if (off_header_pending) {
      std::vector<std::string> counts(fields.begin() + (fields[0] == "OFF" ? 1 : 0), fields.end());
      if (counts.size() < 2) fail(name, line_number, "OFF header needs vertex and face counts");
      long parsed[3] = {0, 0, 0};
      const char* what[3] = {"vertex", "face", "edge"};
      for (std::size_t c = 0; c < std::min<std::size_t>(counts.size(), 3); ++c) {
        char* end = nullptr;
        errno = 0;
        parsed[c] = std::strtol(counts[c].c_str(), &end, 10);
        if (*end != '\0' || errno != 0 || parsed[c] < 0 || parsed[c] > 100000000)
          fail(name, line_number, std::string("bad OFF ") + what[c] + " count '" + counts[c] + "'");
      }
      const long nv = parsed[0];
      off_vertices_left = nv;
      off_header_pending = false;
      if (nv == 0) break;
      continue;
    }
    if (format == "off" && off_vertices_left == 0) break;  // faces follow; ignored
    if (rows.empty() && format == "xyz" && !options.weighted && fields.size() == 6 &&
        (dimension == 0 || dimension == 3)) {
      // x y z nx ny nz: a point set with normals (.pwn, CGAL's xyz with normals). The normals
      // are checked to be numbers and otherwise ignored: the flow needs the points only.
      format = "xyz+normals";
      dimension = 3;
      ignored_columns = 3;
    }
    if (dimension == 0) {
      dimension = static_cast<int>(fields.size()) - extra;
      if (dimension != 2 && dimension != 3)
        fail(name, line_number,
             "first point has " + std::to_string(fields.size()) + " columns; expected " +
                 std::to_string(2 + extra) + " or " + std::to_string(3 + extra) +
                 (options.weighted ? " (coordinates + weight)" : ""));
    }
    const std::size_t expected = static_cast<std::size_t>(dimension + (format == "off" ? 0 : extra));
    if (ignored_columns > 0 && fields.size() != expected + static_cast<std::size_t>(ignored_columns))
      fail(name, line_number,
           "expected 6 columns (point and normal, as on the first line), found " + std::to_string(fields.size()));
    if (ignored_columns == 0 && fields.size() != expected && !(format == "off" && fields.size() > expected))
      fail(name, line_number,
           "expected " + std::to_string(expected) + " columns, found " +
               std::to_string(fields.size()) + " (mixed-width lines?)");
    Row row;
    row.line = line_number;
    for (std::size_t i = 0; i < expected; ++i) {
      Rational exact;
      double approx = 0;
      parser.parse(fields[i], line_number, exact, approx);
      row.exact.push_back(exact);
      row.approx.push_back(approx);
    }
    for (std::size_t i = expected; i < expected + static_cast<std::size_t>(ignored_columns); ++i) {
      Rational unused;
      double unused_double = 0;
      parser.parse(fields[i], line_number, unused, unused_double);
    }
    rows.push_back(std::move(row));
    if (format == "off") --off_vertices_left;
  }
  if (off_header_pending) fail(name, line_number, "OFF header incomplete");
  if (format == "off" && off_vertices_left > 0)
    fail(name, line_number, "OFF file ends after " + std::to_string(rows.size()) + " vertices, header promised " +
                                std::to_string(rows.size() + static_cast<std::size_t>(off_vertices_left)));
  if (rows.empty()) throw InputError(name + ": no points in input");
  // An OFF file's face section is validated too (the mesh reader's rules), so that a file one
  // FlowCert command accepts is not rejected by another.
  if (format == "off") topology::parse_mesh(text, name, topology::MeshFormat::Off);

  // Duplicates: identical coordinates (and weight, when weighted). Same coordinates with
  // different weights are not duplicates: the lighter site is hidden (reported later).
  const bool exact_mode = options.mode == ArithmeticMode::ExactRational;
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = 0; i < rows[a].exact.size(); ++i) {
      if (exact_mode) {
        if (rows[a].exact[i] != rows[b].exact[i]) return rows[a].exact[i] < rows[b].exact[i];
      } else if (rows[a].approx[i] != rows[b].approx[i]) {
        return rows[a].approx[i] < rows[b].approx[i];
      }
    }
    return a < b;
  };
  auto same = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = 0; i < rows[a].exact.size(); ++i)
      if (exact_mode ? rows[a].exact[i] != rows[b].exact[i] : rows[a].approx[i] != rows[b].approx[i])
        return false;
    return true;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<bool> keep(rows.size(), true);
  std::size_t merged = 0;
  for (std::size_t i = 1; i < order.size(); ++i) {
    // order is sorted with ties by input position, so order[j] of a run is the first occurrence.
    if (!same(order[i - 1], order[i])) continue;
    std::size_t first = order[i - 1];
    while (!keep[first]) --first;  // unreachable in practice; keeps the first occurrence
    if (!options.dedupe)
      fail(name, rows[order[i]].line,
           "duplicate point: repeats line " + std::to_string(rows[order[i - 1]].line) +
               " (use --dedupe to merge duplicates)");
    keep[order[i]] = false;
    ++merged;
  }

  PointReadResult result{PointSet(dimension, options.weighted, options.mode), {}, merged, format};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (!keep[r]) continue;
    const Row& row = rows[r];
    const std::vector<Rational> coordinates(row.exact.begin(), row.exact.begin() + dimension);
    const std::vector<double> approx(row.approx.begin(), row.approx.begin() + dimension);
    const bool has_weight = options.weighted && format != "off";
    if (exact_mode)
      result.sites.add_exact(coordinates, has_weight ? row.exact[dimension] : Rational(0));
    else
      result.sites.add_double(approx, has_weight ? row.approx[dimension] : 0.0);
    result.source_line.push_back(row.line);
  }
  return result;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return text.str();
}

PointReadResult read_points(const std::string& path, const PointReadOptions& options) {
  return parse_points(read_text_file(path), path, options);
}

int affine_rank(const PointSet& sites) {
  if (sites.empty()) return -1;
  // Greedy: extend an affinely independent set with any site that keeps it independent.
  const Kernel kernel(sites);
  std::vector<SiteId> basis{SiteId(0)};
  for (std::uint32_t i = 1; i < sites.size() && static_cast<int>(basis.size()) <= sites.dimension(); ++i) {
    std::vector<SiteId> candidate = basis;
    candidate.push_back(SiteId(i));
    if (!kernel.is_flat(Simplex(candidate))) basis = candidate;
  }
  return static_cast<int>(basis.size()) - 1;
}

}  // namespace flowcert
