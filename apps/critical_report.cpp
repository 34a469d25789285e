#include "flowcert/apps/critical_report.h"

#include "flowcert/io/point_io.h"

#include <iomanip>

namespace flowcert::app {

namespace {
std::vector<std::uint32_t> ids(const std::vector<SiteId>& sites) {
  std::vector<std::uint32_t> out;
  for (SiteId s : sites) out.push_back(s.value());
  return out;
}
}  // namespace

void require_full_dimensional(const PointSet& sites, const std::string& name) {
  const int rank = affine_rank(sites);
  if (rank < sites.dimension())
    throw InputError(name + ": the " + std::to_string(sites.size()) + " points span only a " +
                     std::to_string(rank) + "-dimensional affine subspace; R^" +
                     std::to_string(sites.dimension()) + " needs at least " +
                     std::to_string(sites.dimension() + 1) + " affinely independent points");
}

nlohmann::json critical_to_json(const CriticalAnalysis& a, const std::string& input_name,
                                std::size_t duplicates_merged) {
  nlohmann::json doc;
  doc["input"] = input_name;
  doc["dimension"] = a.dimension;
  doc["points"] = a.points;
  doc["weighted"] = a.weighted;
  doc["arithmetic"] = to_string(a.arithmetic);
  doc["duplicates_merged"] = duplicates_merged;
  doc["critical_counts"] = a.critical_counts;
  doc["euler_sum"] = a.euler_sum();
  doc["morse_relation_holds"] = a.euler_sum() == 1;
  doc["general_position"] = a.general_position();
  nlohmann::json degeneracies = nlohmann::json::array();
  for (const Degeneracy& d : a.degeneracies)
  {
    nlohmann::json entry{{"assumption", to_string(d.assumption)}, {"simplex", ids(d.simplex)}, {"detail", d.detail}};
    if (d.witness) entry["witness"] = d.witness->value();
    degeneracies.push_back(entry);
  }
  doc["degeneracies"] = degeneracies;
  doc["hidden_sites"] = ids(a.hidden_sites);
  doc["delaunay_simplices"] = a.delaunay_simplices;
  doc["filter_failures"] = a.filter.failures;
  doc["filter_evaluations"] = a.filter.evaluations;
  return doc;
}

void print_critical_summary(std::ostream& out, const CriticalAnalysis& a, const std::string& input_name,
                            std::size_t duplicates_merged) {
  out << "flowcert critical: " << input_name << "\n";
  out << "  " << a.points << " sites in R^" << a.dimension << ", "
      << (a.weighted ? "weighted (power distance h_Q)" : "unweighted (h_P)")
      << ", arithmetic: " << to_string(a.arithmetic) << "\n";
  if (duplicates_merged > 0) out << "  merged " << duplicates_merged << " duplicate points (--dedupe)\n";
  if (!a.hidden_sites.empty()) out << "  hidden sites (empty power cell): " << a.hidden_sites.size() << "\n";
  out << "  critical points by index:";
  for (std::size_t k = 0; k < a.critical_counts.size(); ++k) out << "  c" << k << "=" << a.critical_counts[k];
  out << "\n  Morse relation  sum (-1)^k c_k = " << a.euler_sum()
      << (a.euler_sum() == 1 ? "  (= 1: holds)" : (a.general_position() ? "  (!= 1: VIOLATED)" : "  (!= 1; not in general position)"))
      << "\n";
  out << "  general position (Assumptions 1.3, 2.2): " << (a.general_position() ? "yes" : "NO") << "\n";
  const std::size_t shown = std::min<std::size_t>(a.degeneracies.size(), 10);
  for (std::size_t i = 0; i < shown; ++i) {
    const Degeneracy& d = a.degeneracies[i];
    out << "    Assumption " << to_string(d.assumption) << " at {";
    for (std::size_t j = 0; j < d.simplex.size(); ++j) out << (j ? "," : "") << d.simplex[j];
    out << "}: " << d.detail;
    if (d.witness) out << " (witness site " << *d.witness << ")";
    out << "\n";
  }
  if (a.degeneracies.size() > shown)
    out << "    ... and " << (a.degeneracies.size() - shown) << " more (see --json)\n";
  out << "  filter: " << a.filter.evaluations << " evaluations, " << a.filter.failures
      << " exact fallbacks (rate " << std::setprecision(3) << a.filter.failure_rate() << ")\n";
}

ExactPoint critical_location(const Kernel& kernel, const Simplex& sigma) {
  return sigma.dimension() == 0 ? kernel.sites().exact_point(sigma[0]) : kernel.weighted_circumcenter(sigma);
}

void write_critical_list(std::ostream& out, const Kernel& kernel, const CriticalAnalysis& a) {
  out << "# flowcert critical points: index, simplex vertex ids, exact coordinates, exact h\n";
  out << "# arithmetic: " << to_string(a.arithmetic) << "\n";
  for (const Simplex& sigma : a.critical) {
    out << sigma.dimension() << '\t';
    for (int i = 0; i < sigma.size(); ++i) out << (i ? "," : "") << sigma[i];
    const ExactPoint z = critical_location(kernel, sigma);
    out << '\t';
    for (std::size_t axis = 0; axis < z.size(); ++axis) out << (axis ? " " : "") << to_exact_string(z[axis]);
    out << '\t' << to_exact_string(kernel.power(sigma[0], z)) << '\n';
  }
}

}  // namespace flowcert::app
