#include "algorithms/critical_points.h"

#include "algorithms/critical_classify.h"
#include "kernel/power_kernel.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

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

// Site order along a Hilbert curve: the analysis runs on renumbered sites so that consecutive
// ids are near in space, and the flat per-site and per-cell arrays are read with locality.
std::vector<std::uint32_t> spatial_order(const PointSet& sites) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<std::size_t> order(sites.size());
  std::iota(order.begin(), order.end(), 0);
  if (sites.dimension() == 2) {
    std::vector<K::Point_2> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1));
    CGAL::hilbert_sort(order.begin(), order.end(),
                       CGAL::Spatial_sort_traits_adapter_2<K, CGAL::Pointer_property_map<K::Point_2>::type>(
                           CGAL::make_property_map(points)));
  } else {
    std::vector<K::Point_3> points;
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      points.emplace_back(sites.approx(SiteId(i), 0), sites.approx(SiteId(i), 1), sites.approx(SiteId(i), 2));
    CGAL::hilbert_sort(order.begin(), order.end(),
                       CGAL::Spatial_sort_traits_adapter_3<K, CGAL::Pointer_property_map<K::Point_3>::type>(
                           CGAL::make_property_map(points)));
  }
  return std::vector<std::uint32_t>(order.begin(), order.end());
}

PointSet permuted(const PointSet& sites, const std::vector<std::uint32_t>& order) {
  PointSet out(sites.dimension(), sites.weighted(), sites.mode());
  for (std::uint32_t original : order) {
    const SiteId s(original);
    if (sites.mode() == ArithmeticMode::ExactRational) {
      out.add_exact(sites.exact_point(s), sites.exact_weight(s));
    } else {
      std::vector<double> x(static_cast<std::size_t>(sites.dimension()));
      for (int a = 0; a < sites.dimension(); ++a) x[a] = sites.approx(s, a);
      out.add_double(x, sites.approx_weight(s));
    }
  }
  return out;
}

// Maps every site id of `a` through `original` (renumbered id → input id) and re-sorts.
void restore_site_ids(CriticalAnalysis& a, const std::vector<std::uint32_t>& original) {
  auto back = [&](SiteId s) { return SiteId(original[s.value()]); };
  for (Simplex& sigma : a.critical) {
    std::vector<SiteId> v;
    for (SiteId s : sigma) v.push_back(back(s));
    sigma = Simplex(v);
  }
  for (Degeneracy& d : a.degeneracies) {
    for (SiteId& s : d.simplex) s = back(s);
    std::sort(d.simplex.begin(), d.simplex.end());
    if (d.witness) d.witness = back(*d.witness);
  }
  for (SiteId& s : a.hidden_sites) s = back(s);
}

// A critical edge or facet with a vertex in an Assumption 1.3 group (sites on one empty sphere)
// is retested against the group's sites: one can lie on its smallest sphere without sharing a
// cell with it — e.g. four cocircular sites on a plane inside a 3D set, where every sphere
// through three of them holds the fourth (fuzz regression coplanar_cocircular_site_off_link).
// Degenerate inputs only; the groups are the ones already reported.
void retest_against_cospherical_groups(const PointSet& sites, const CriticalOptions& options, CriticalAnalysis& a) {
  std::vector<std::vector<SiteId>> groups;
  for (const Degeneracy& d : a.degeneracies)
    if (d.assumption == "1.3") groups.push_back(d.simplex);  // sorted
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
      found.push_back(Degeneracy{"2.2", sigma.vertices(),
                                 "critical point z(σ) of this " + std::to_string(sigma.dimension()) +
                                     "-simplex has another site on its smallest orthogonal sphere",
                                 witness});
  }
  a.critical = std::move(kept);
  a.degeneracies.insert(a.degeneracies.end(), found.begin(), found.end());
  a.filter.merge(kernel.stats());
}

}  // namespace

CriticalAnalysis find_critical_points(const PointSet& sites, const CriticalOptions& options) {
  if (sites.dimension() != 2 && sites.dimension() != 3)
    throw std::invalid_argument("find_critical_points: dimension " + std::to_string(sites.dimension()) +
                                " is not supported (2 or 3)");
  const std::vector<std::uint32_t> order = spatial_order(sites);
  const PointSet renumbered = permuted(sites, order);
  CriticalAnalysis a = sites.dimension() == 2 ? detail::find_critical_points_2(renumbered, options)
                                              : detail::find_critical_points_3(renumbered, options);
  retest_against_cospherical_groups(renumbered, options, a);
  restore_site_ids(a, order);
  detail::sort_results(a);
  return a;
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
        Degeneracy{"1.3", std::vector<SiteId>(members.begin(), members.end()),
                   std::to_string(members.size()) + " " + detail});
  }
}

void finish_analysis(const Kernel& kernel, CriticalAnalysis& out) { out.filter.merge(kernel.stats()); }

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
