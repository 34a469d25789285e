#include "flowcert/algorithms/critical/critical_points.h"

#include "flowcert/algorithms/critical/internal/critical_classify.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/power_kernel.h"


#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

namespace flowcert {

long long CriticalAnalysis::euler_sum() const {
  long long sum = 0;
  for (std::size_t k = 0; k < critical_counts.size(); ++k)
    sum += (k % 2 == 0 ? 1 : -1) * static_cast<long long>(critical_counts[k]);
  return sum;
}

namespace {

// A critical edge or facet with a vertex in an Assumption 1.3 group (sites on one empty sphere)
// is retested against the group's sites: one can lie on its smallest sphere without sharing a
// cell with it — e.g. four cocircular sites on a plane inside a 3D set, where every sphere
// through three of them holds the fourth (fuzz regression coplanar_cocircular_site_off_link).
// Degenerate inputs only; the groups are the ones already reported.
void retest_against_cospherical_groups(const PointSet& sites, const CriticalOptions& options, CriticalAnalysis& a) {
  std::vector<std::vector<SiteId>> groups;
  for (const Degeneracy& d : a.degeneracies)
    if (d.assumption == Assumption::VoronoiGeneralPosition) groups.push_back(d.simplex);  // sorted
  if (groups.empty()) return;
  const Kernel kernel(sites, options.evaluation);
  std::vector<Simplex> kept;
  std::vector<Degeneracy> found;
  for (const Simplex& sigma : a.critical) {
    bool conflict = false;
    std::optional<SiteId> witness;
    for (const std::vector<SiteId>& group : groups) {
      if (sigma.dimension() == 0 || sigma.dimension() == sites.dimension() || conflict) break;
      if (std::none_of(sigma.begin(), sigma.end(),
                       [&](SiteId v) { return std::binary_search(group.begin(), group.end(), v); }))
        continue;
      for (SiteId p : group) {
        if (sigma.contains(p)) continue;
        const CGAL::Bounded_side side = kernel.side_of_orthogonal_sphere(sigma, p);
        if (side == CGAL::ON_BOUNDED_SIDE) {
          conflict = true;  // z(σ) ∉ V(σ): not critical at all
          break;
        }
        if (side == CGAL::ON_BOUNDARY && !witness) witness = p;
      }
    }
    if (!conflict && !witness) {
      kept.push_back(sigma);
      continue;
    }
    --a.critical_counts[static_cast<std::size_t>(sigma.dimension())];
    if (witness)
      found.push_back(Degeneracy{Assumption::CriticalGeneralPosition, sigma.vertices(),
                                 "critical point z(σ) of this " + std::to_string(sigma.dimension()) +
                                     "-simplex has another site on its smallest orthogonal sphere",
                                 witness});
  }
  a.critical = std::move(kept);
  a.degeneracies.insert(a.degeneracies.end(), found.begin(), found.end());
  a.filter.merge(kernel.stats());
}

}  // namespace

CriticalAnalysis find_critical_points(const PointSet& sites, const DelaunayComplex& complex,
                                      const CriticalOptions& options) {
  const int n = sites.dimension();
  if (complex.dimension() != n || complex.site_count() != sites.size())
    throw std::invalid_argument("find_critical_points: the DelaunayComplex is not of these sites");
  CriticalAnalysis a;
  a.dimension = n;
  a.points = sites.size();
  a.weighted = sites.weighted();
  a.arithmetic = sites.mode();
  a.critical_counts.assign(static_cast<std::size_t>(n + 1), 0);
  a.delaunay_simplices.assign(static_cast<std::size_t>(n + 1), 0);
  const unsigned threads = n == 3 ? detail::worker_count(options.threads) : 1;
  detail::PhaseTimer timer(a, threads != 1);
  const Kernel kernel(sites, options.evaluation);
  detail::CriticalCollector collect(kernel, a);

  // Index 0: a site in its own cell. Unweighted always (no duplicates); weighted: its point must
  // not be in conflict with any neighbour's power.
  a.hidden_sites = complex.hidden_sites();
  std::vector<bool> hidden(sites.size(), false);
  for (SiteId h : a.hidden_sites) hidden[h.value()] = true;
  std::vector<SiteId> link;
  for (std::uint32_t v = 0; v < sites.size(); ++v) {
    if (hidden[v]) continue;
    if (sites.weighted()) link = complex.adjacent_sites(SiteId(v));
    collect.classify(Simplex{SiteId(v)}, link, true);
  }
  timer.lap("index 0");

  if (n == 2)
    detail::classify_simplices_2(sites, complex, collect, a, timer);
  else
    detail::classify_simplices_3(sites, complex, collect, a, timer, threads);
  a.filter.merge(kernel.stats());
  retest_against_cospherical_groups(sites, options, a);
  detail::sort_results(a);
  return a;
}

CriticalAnalysis find_critical_points(const PointSet& sites, const CriticalOptions& options) {
  if (sites.dimension() != 2 && sites.dimension() != 3)
    throw std::invalid_argument("find_critical_points: dimension " + std::to_string(sites.dimension()) +
                                " is not supported (2 or 3)");
  const DelaunayComplex complex(sites);
  return find_critical_points(sites, complex, options);
}

namespace detail {

void CosphericalGroups::add_pair(const std::vector<SiteId>& a, const std::vector<SiteId>& b) {
  std::vector<SiteId> sa(a), sb(b);
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  pairs_.push_back(std::move(sa));
  pairs_.push_back(std::move(sb));
}

void CosphericalGroups::report(CriticalAnalysis& out, const std::string& detail) const {
  // Union-find over the cells appearing in degenerate adjacencies.
  std::map<std::vector<SiteId>, std::size_t> cell_index;
  for (const auto& cell : pairs_) cell_index.emplace(cell, cell_index.size());
  std::vector<std::size_t> parent(cell_index.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t i = 0; i + 1 < pairs_.size(); i += 2)
    parent[find(cell_index[pairs_[i]])] = find(cell_index[pairs_[i + 1]]);
  std::map<std::size_t, std::set<SiteId>> groups;
  for (const auto& [cell, index] : cell_index) groups[find(index)].insert(cell.begin(), cell.end());
  for (const auto& [root, members] : groups) {
    (void)root;
    out.degeneracies.push_back(
        Degeneracy{Assumption::VoronoiGeneralPosition, std::vector<SiteId>(members.begin(), members.end()),
                   std::to_string(members.size()) + " " + detail});
  }
}

void sort_results(CriticalAnalysis& out) {
  std::sort(out.critical.begin(), out.critical.end());
  // Assumption 1.3 (the sites) before 2.2 (the critical points), each in simplex order.
  std::stable_sort(out.degeneracies.begin(), out.degeneracies.end(),
                   [](const Degeneracy& a, const Degeneracy& b) {
                     if (a.assumption != b.assumption) return a.assumption < b.assumption;
                     return a.simplex < b.simplex;
                   });
  std::sort(out.hidden_sites.begin(), out.hidden_sites.end());
}

}  // namespace detail
}  // namespace flowcert
