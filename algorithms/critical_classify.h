// Shared per-simplex step of the critical-point search (internal to algorithms/).
#pragma once

#include "algorithms/critical_points.h"
#include "kernel/power_kernel.h"

#include <unordered_set>

namespace flowcert::detail {

/// Collects the outcome of classifying simplices into a CriticalAnalysis.
class CriticalCollector {
 public:
  CriticalCollector(const Kernel& kernel, CriticalAnalysis& out) : kernel_(kernel), out_(out) {}

  /// Classifies σ given the sites whose bisectors bound V(σ) (the link of σ; duplicates and
  /// members of σ are ignored). `centred_shortcut`: the caller knows z(σ) ∈ rel int σ.
  template <class LinkRange>
  void classify(const Simplex& sigma, const LinkRange& link, bool centred_shortcut = false) {
    ++out_.delaunay_simplices[static_cast<std::size_t>(sigma.dimension())];
    bool on_simplex_boundary = false;
    if (!centred_shortcut && sigma.dimension() > 0) {
      const BarycentricSigns signs = kernel_.circumcenter_barycentric_signs(sigma);
      if (signs.any_negative()) return;  // z(σ) ∉ σ: regular
      on_simplex_boundary = signs.any_zero();
    }
    SiteId on_sphere{};
    bool any_on_sphere = false;
    for (SiteId p : link) {
      if (sigma.contains(p)) continue;
      const CGAL::Bounded_side side = kernel_.side_of_orthogonal_sphere(sigma, p);
      if (side == CGAL::ON_BOUNDED_SIDE) return;  // z(σ) ∉ V(σ): regular
      if (side == CGAL::ON_BOUNDARY && !any_on_sphere) {
        any_on_sphere = true;
        on_sphere = p;
      }
    }
    if (!on_simplex_boundary && !any_on_sphere) {
      ++out_.critical_counts[static_cast<std::size_t>(sigma.dimension())];
      out_.critical.push_back(sigma);
      return;
    }
    Degeneracy d;
    d.assumption = "2.2";
    d.simplex = sigma.vertices();
    if (on_simplex_boundary)
      d.detail = "critical point z(σ) of this " + std::to_string(sigma.dimension()) +
                 "-simplex lies on its relative boundary (a zero barycentric coordinate)";
    if (any_on_sphere) {
      if (!d.detail.empty()) d.detail += "; ";
      d.detail += "site " + std::to_string(on_sphere.value()) +
                  " lies on the smallest orthogonal sphere: z(σ) on the relative boundary of V(σ)";
    }
    out_.degeneracies.push_back(std::move(d));
  }

 private:
  const Kernel& kernel_;
  CriticalAnalysis& out_;
};

/// Groups pairs of adjacent Delaunay cells that share a circumsphere into cospherical groups.
class CosphericalGroups {
 public:
  void add_pair(const std::vector<SiteId>& a, const std::vector<SiteId>& b);
  /// Emits one Assumption 1.3 degeneracy per group.
  void report(CriticalAnalysis& out, const std::string& detail) const;

 private:
  std::vector<std::vector<SiteId>> pairs_;
};

void finish_analysis(const Kernel& kernel, CriticalAnalysis& out);

CriticalAnalysis find_critical_points_2(const PointSet& sites, const CriticalOptions& options);
CriticalAnalysis find_critical_points_3(const PointSet& sites, const CriticalOptions& options);

}  // namespace flowcert::detail
