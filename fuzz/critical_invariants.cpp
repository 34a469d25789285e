#include "fuzz/critical_invariants.h"

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"
#include "flowcert/io/point_io.h"
#include "support/brute_force.h"

#include <iostream>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace flowcert::fuzz {

namespace {

using DegeneracyKey = std::tuple<Assumption, std::vector<SiteId>, bool, std::uint32_t>;

std::vector<DegeneracyKey> keys(const CriticalAnalysis& a) {
  std::vector<DegeneracyKey> out;
  for (const Degeneracy& d : a.degeneracies)
    out.emplace_back(d.assumption, d.simplex, d.witness.has_value(), d.witness ? d.witness->value() : 0);
  std::sort(out.begin(), out.end());
  return out;
}

void fail(const char* what, const PointSet& sites) {
  std::cerr << "fuzz_critical: " << what << "\n" << describe(sites);
}

}  // namespace

void check_critical_points(const PointSet& sites, std::size_t complete_up_to) {
  const int n = sites.dimension();
  if (affine_rank(sites) < n) return;
  // One triangulation, both evaluations on it (the pipeline's way: algorithms/analysis/).
  std::optional<DelaunayComplex> complex;
  try {
    complex.emplace(sites);
  } catch (const std::invalid_argument& error) {
    // Documented limitation, not a finding: weighted sites that span R^n while the non-hidden
    // ones do not (their power diagram has no vertex) are rejected.
    FUZZ_CHECK(sites.weighted() && std::string(error.what()).find("non-hidden") != std::string::npos,
               "find_critical_points rejects only weighted sets whose non-hidden sites are flat");
    return;
  }
  const CriticalAnalysis filtered = find_critical_points(sites, *complex, {Evaluation::Filtered});
  const CriticalAnalysis exact = find_critical_points(sites, *complex, {Evaluation::ExactOnly});

  const bool agree = filtered.critical_counts == exact.critical_counts && filtered.critical == exact.critical &&
                     keys(filtered) == keys(exact) && filtered.hidden_sites == exact.hidden_sites &&
                     filtered.delaunay_simplices == exact.delaunay_simplices;
  if (!agree) fail("filtered and exact-only evaluation disagree", sites);
  FUZZ_CHECK(agree, "filtered and exact-only evaluation give identical results");

  FUZZ_CHECK(filtered.critical_counts.size() == static_cast<std::size_t>(n + 1), "one count per index 0..n");
  std::vector<std::uint64_t> by_index(static_cast<std::size_t>(n + 1), 0);
  for (const Simplex& sigma : filtered.critical) ++by_index[static_cast<std::size_t>(sigma.dimension())];
  FUZZ_CHECK(by_index == filtered.critical_counts, "c_k counts the listed critical k-simplices");

  if (filtered.general_position() && filtered.euler_sum() != 1) fail("Morse relation fails", sites);
  FUZZ_CHECK(!filtered.general_position() || filtered.euler_sum() == 1,
             "Morse relation: sum (-1)^k c_k = 1 in general position");

  const Kernel kernel(sites, Evaluation::ExactOnly);
  for (const Simplex& sigma : filtered.critical) {
    const bool ok = testing::brute_force_is_critical(kernel, sigma);
    if (!ok) {
      fail("a reported critical simplex fails the brute-force recheck", sites);
      std::cerr << "  simplex:";
      for (SiteId v : sigma) std::cerr << " " << v;
      std::cerr << "\n";
    }
    FUZZ_CHECK(ok, "every reported critical simplex is critical by the definition (exact, all sites)");
  }
  if (sites.size() <= complete_up_to) {
    const std::vector<Simplex> all = testing::brute_force_critical_simplices(kernel);
    if (all != filtered.critical) fail("reported critical simplices differ from brute force", sites);
    FUZZ_CHECK(all == filtered.critical, "every critical simplex (by the definition) is reported");
  }

  for (const Degeneracy& d : filtered.degeneracies) {
    FUZZ_CHECK(d.assumption == Assumption::VoronoiGeneralPosition || d.assumption == Assumption::CriticalGeneralPosition, "degeneracies name Assumption 1.3 or 2.2");
    FUZZ_CHECK(!d.simplex.empty(), "a degeneracy names its sites");
    for (SiteId s : d.simplex) FUZZ_CHECK(s.value() < sites.size(), "degeneracy sites are site ids");
    if (d.assumption == Assumption::CriticalGeneralPosition && d.witness) {
      FUZZ_CHECK(d.simplex.size() <= static_cast<std::size_t>(n + 1), "a 2.2 degeneracy names a simplex");
      const Simplex sigma(d.simplex);
      const bool on = !kernel.is_flat(sigma) && kernel.side_of_orthogonal_sphere(sigma, *d.witness) == CGAL::ON_BOUNDARY;
      if (!on) fail("2.2 witness not on the orthogonal sphere", sites);
      FUZZ_CHECK(on, "a 2.2 witness lies on the smallest orthogonal sphere of its simplex");
    }
  }
  for (SiteId q : filtered.hidden_sites) {
    FUZZ_CHECK(sites.weighted(), "only weighted sites can be hidden");
    const ExactPoint centre = sites.exact_point(q);
    bool beaten = false;
    for (std::uint32_t p = 0; p < sites.size() && !beaten; ++p)
      beaten = SiteId(p) != q && kernel.power(SiteId(p), centre) < kernel.power(q, centre);
    FUZZ_CHECK(beaten, "a hidden site is beaten at its own centre by another site");
  }
}

}  // namespace flowcert::fuzz
