// The point-set readers: XYZ / CSV text, exact p/q and decimal coordinates, OFF vertices, and
// parse_exact_rational on its own. The first byte chooses the options (dimension 0/2/3,
// weighted, exact or double mode, dedupe); the rest is the file. Aborts unless:
//  - parse_points returns or throws flowcert::InputError (anything else escapes and crashes);
//  - an accepted set has dimension 2 or 3, a source line per site (increasing), finite doubles
//    that are the nearest doubles to the exact values, enclosing intervals, and no two sites
//    equal (coordinates and weight) — with dedupe off, nothing was merged;
//  - writing the set back as text (exact p/q, or %.17g doubles) and reading it again gives the
//    same numbers;
//  - parse_exact_rational accepts or rejects the first token, and to_exact_string round-trips.
#include "fuzz/byte_reader.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"
#include "flowcert/io/point_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>

using namespace flowcert;

namespace {

std::vector<Rational> row(const PointSet& sites, SiteId s) {
  std::vector<Rational> r = sites.exact_point(s);
  if (sites.weighted()) r.push_back(sites.exact_weight(s));
  return r;
}

std::string write_back(const PointSet& sites) {
  std::ostringstream out;
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    for (const Rational& c : row(sites, SiteId(i))) {
      if (sites.mode() == ArithmeticMode::ExactRational) {
        out << to_exact_string(c) << " ";
      } else {
        char buffer[40];
        std::snprintf(buffer, sizeof buffer, "%.17g ", c.get_d());
        out << buffer;
      }
    }
    out << "\n";
  }
  return out.str();
}

// d is the double nearest to x (ties to even), decided from d's two neighbours, exactly.
bool is_nearest_double(const Rational& x, double d) {
  if (std::isnan(d)) return false;
  if (std::isinf(d)) {  // overflow: |x| ≥ DBL_MAX + ½ ulp = 2^1024 − 2^970, same sign
    mpz_class a, b;
    mpz_ui_pow_ui(a.get_mpz_t(), 2, 1024);
    mpz_ui_pow_ui(b.get_mpz_t(), 2, 970);
    return (d > 0 ? x : Rational(-x)) >= Rational(a - b);
  }
  const Rational gap = abs(x - Rational(d));
  for (double neighbour : {std::nextafter(d, -HUGE_VAL), std::nextafter(d, HUGE_VAL)}) {
    if (!std::isfinite(neighbour)) continue;
    const Rational other = abs(x - Rational(neighbour));
    if (other < gap) return false;
    if (other == gap) {  // a tie: the even significand wins
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      if (bits & 1) return false;
    }
  }
  return true;
}

void check_rational_token(const std::string& text) {
  std::istringstream in(text);
  std::string token;
  if (!(in >> token) || token.size() > 200) return;
  Rational value;
  std::string error;
  if (!parse_exact_rational(token, value, error)) {
    FUZZ_CHECK(!error.empty(), "a rejected number says why");
    return;
  }
  Rational again;
  FUZZ_CHECK(parse_exact_rational(to_exact_string(value), again, error) && again == value,
             "to_exact_string round-trips through parse_exact_rational");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const std::uint8_t flags = in.byte();
  PointReadOptions options;
  static const int kDimensions[] = {0, 2, 3, 0};
  options.dimension = kDimensions[flags & 3];
  options.weighted = flags & 4;
  options.mode = (flags & 8) ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  options.dedupe = flags & 16;
  const std::string text = in.rest_as_text();
  check_rational_token(text);

  PointReadResult result{PointSet(2, false, options.mode), {}, 0, ""};
  try {
    result = parse_points(text, "fuzz", options);
  } catch (const InputError& error) {
    FUZZ_CHECK(std::string(error.what()).rfind("fuzz", 0) == 0, "InputError names the input");
    return 0;
  }
  const PointSet& sites = result.sites;
  FUZZ_CHECK(sites.dimension() == 2 || sites.dimension() == 3, "dimension 2 or 3");
  FUZZ_CHECK(options.dimension == 0 || sites.dimension() == options.dimension, "the dimension asked for");
  FUZZ_CHECK(!sites.empty(), "an accepted input has points");
  FUZZ_CHECK(result.source_line.size() == sites.size(), "a source line per site");
  for (std::size_t i = 1; i < result.source_line.size(); ++i)
    FUZZ_CHECK(result.source_line[i - 1] < result.source_line[i], "source lines increase");
  FUZZ_CHECK(options.dedupe || result.duplicates_merged == 0, "nothing merged without dedupe");
  FUZZ_CHECK(result.format == "xyz" || result.format == "xyz+normals" || result.format == "off", "format xyz, xyz+normals or off");
  FUZZ_CHECK(sites.weighted() == options.weighted, "weighted as asked");

  std::set<std::vector<Rational>> seen;
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    const SiteId s(i);
    for (int a = 0; a < sites.dimension(); ++a) {
      const Rational x = sites.exact(s, a);
      const double d = sites.approx(s, a);
      // Exact mode keeps coordinates beyond the double range exactly (approx() is then ±inf).
      FUZZ_CHECK(std::isfinite(d) || options.mode == ArithmeticMode::ExactRational,
                 "double-mode coordinates are finite doubles");
      if (!is_nearest_double(x, d))
        std::fprintf(stderr, "site %u axis %d: approx %.17g, exact %s\n", i, a, d, to_exact_string(x).c_str());
      FUZZ_CHECK(is_nearest_double(x, d), "approx() is the double nearest to exact()");
      const Interval box = sites.interval(s, a);
      FUZZ_CHECK((std::isinf(box.inf()) || Rational(box.inf()) <= x) && (std::isinf(box.sup()) || x <= Rational(box.sup())),
                 "interval() encloses exact()");
    }
    FUZZ_CHECK(is_nearest_double(sites.exact_weight(s), sites.approx_weight(s)),
               "approx_weight() is the double nearest to exact_weight()");
    FUZZ_CHECK(seen.insert(row(sites, s)).second, "no two sites are equal");
  }
  const int rank = affine_rank(sites);
  FUZZ_CHECK(rank >= 0 && rank <= sites.dimension(), "affine rank in 0..n");

  PointReadOptions again = options;
  again.dimension = sites.dimension();
  again.dedupe = false;
  const PointReadResult reread = parse_points(write_back(sites), "fuzz-reread", again);
  FUZZ_CHECK(reread.sites.size() == sites.size(), "write-back re-reads the same number of sites");
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    FUZZ_CHECK(row(reread.sites, SiteId(i)) == row(sites, SiteId(i)), "write-back re-reads the same numbers");
  return 0;
}
