#include "algorithms/critical_points.h"

#include "algorithms/critical_classify.h"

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

CriticalAnalysis find_critical_points(const PointSet& sites, const CriticalOptions& options) {
  switch (sites.dimension()) {
    case 2: return detail::find_critical_points_2(sites, options);
    case 3: return detail::find_critical_points_3(sites, options);
    default:
      throw std::invalid_argument("find_critical_points: dimension " +
                                  std::to_string(sites.dimension()) + " is not supported (2 or 3)");
  }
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

void finish_analysis(const Kernel& kernel, CriticalAnalysis& out) {
  out.filter.merge(kernel.stats());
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
