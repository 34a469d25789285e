#include "flowcert/apps/sample_input.h"

#include "flowcert/io/point_io.h"

#include <sstream>

namespace flowcert::app {

std::shared_ptr<const checks::Surface> load_surface(const std::string& spec) {
  return spec.empty() ? nullptr : std::shared_ptr<const checks::Surface>(surfaces::make_surface(spec));
}

void require_spanning(const PointSet& sites, const std::string& name) {
  if (sites.size() < static_cast<std::size_t>(sites.dimension() + 1) || affine_rank(sites) < sites.dimension())
    throw InputError(name + ": the points do not span R^" + std::to_string(sites.dimension()));
}

checks::SampleOptions construction_options() {
  checks::SampleOptions options;
  options.probes = 0;
  options.boundary_probes = 0;
  options.traced_lines = 0;
  return options;
}

std::unique_ptr<checks::SampleContext> make_sample(const std::string& name, PointSet sites,
                                                   const std::shared_ptr<const checks::Surface>& surface,
                                                   const checks::SampleOptions& options) {
  if (surface && sites.weighted())
    throw InputError("--weighted points cannot be a sample of a surface (" + surface->spec() + ")");
  if (surface && sites.dimension() != surface->dimension())
    throw InputError(name + ": the points lie in R^" + std::to_string(sites.dimension()) + ", the surface " +
                     surface->spec() + " in R^" + std::to_string(surface->dimension()));
  require_spanning(sites, name);
  return checks::SampleContext::from_points(name, std::move(sites), surface, options);
}

std::unique_ptr<checks::SampleContext> load_sample_points(const std::string& file,
                                                          const std::shared_ptr<const checks::Surface>& surface,
                                                          const checks::SampleOptions& options,
                                                          const PointFileOptions& read_options) {
  if (surface && read_options.weighted)
    throw InputError("--weighted points cannot be a sample of a surface (" + surface->spec() + ")");
  PointReadOptions read;
  read.dimension = surface ? surface->dimension() : 0;
  read.weighted = read_options.weighted;
  read.mode = read_options.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  return make_sample(file, read_points(file, read).sites, surface, options);
}

EpsRange parse_eps_range(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ':')) parts.push_back(item);
  EpsRange r;
  try {
    if (parts.size() != 3) throw std::invalid_argument("");
    std::size_t used = 0;
    r.a = std::stod(parts[0], &used);
    if (used != parts[0].size()) throw std::invalid_argument("");
    r.b = std::stod(parts[1], &used);
    if (used != parts[1].size()) throw std::invalid_argument("");
    r.steps = std::stol(parts[2], &used);
    if (used != parts[2].size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw InputError(option + " must be A:B:STEPS, got '" + text + "'");
  }
  if (!(r.a > 0 && r.b < 1 && r.a <= r.b) || r.steps < 1 || r.steps > 200)
    throw InputError(option + " needs 0 < A <= B < 1 and 1 <= STEPS <= 200");
  return r;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<const checks::Check*> select_checks(const std::string& ids) {
  std::vector<const checks::Check*> out;
  if (ids.empty()) {
    for (const checks::Check& c : checks::registry()) out.push_back(&c);
    return out;
  }
  for (const std::string& id : split_commas(ids)) {
    const checks::Check* c = checks::find_check(id);
    if (!c) {
      std::string known;
      for (const checks::Check& k : checks::registry()) known += (known.empty() ? "" : ", ") + k.id;
      throw InputError("unknown check '" + id + "' (known: " + known + ")");
    }
    out.push_back(c);
  }
  return out;
}

void validate_eps(double e) {
  if (!(e > 0 && e < 1)) throw InputError("--eps values must lie in (0, 1), got " + std::to_string(e));
}

}  // namespace flowcert::app
