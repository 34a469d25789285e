// Shared per-simplex step of the critical-point search (internal to critical/).
#pragma once

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/power_kernel.h"

#include <time.h>
#include <optional>

namespace flowcert::detail {

/// Collects the outcome of classifying simplices into a CriticalAnalysis.
class CriticalCollector {
 public:
  CriticalCollector(const Kernel& kernel, CriticalAnalysis& out) : kernel_(kernel), out_(out) {}
  const Kernel& kernel() const { return kernel_; }

  /// Classifies σ. `for_each_link(visit)` must call visit(p) for the sites p whose bisectors
  /// bound V(σ) (the link of σ; repeats and members of σ are harmless) and stop when visit
  /// returns false. `centred_shortcut`: the caller knows z(σ) ∈ rel int σ.
  template <class ForEachLinkSite>
  void classify_streaming(const Simplex& sigma, ForEachLinkSite&& for_each_link, bool centred_shortcut = false) {
    count_examined(sigma);
    bool on_simplex_boundary = false;
    if (!centred_shortcut && !circumcenter_in_simplex(sigma, on_simplex_boundary)) return;
    std::optional<SiteId> on_sphere;
    bool regular = false;
    for_each_link([&](SiteId p) {
      if (sigma.contains(p)) return true;
      const CGAL::Bounded_side side = link_side(sigma, p);
      if (side == CGAL::ON_BOUNDED_SIDE) {
        regular = true;  // z(σ) ∉ V(σ)
        return false;
      }
      if (side == CGAL::ON_BOUNDARY && !on_sphere) on_sphere = p;
      return true;
    });
    if (!regular) record(sigma, on_simplex_boundary, on_sphere);
  }

  void count_examined(const Simplex& sigma) {
    ++out_.delaunay_simplices[static_cast<std::size_t>(sigma.dimension())];
  }

  /// False iff z(σ) ∉ σ; `on_boundary` is set when z(σ) lies on the relative boundary of σ.
  bool circumcenter_in_simplex(const Simplex& sigma, bool& on_boundary) const {
    if (sigma.dimension() == 0) return true;
    BarycentricSigns signs;
    if (!kernel_.sites().weighted() && sigma.dimension() == 2) {
      // Unweighted triangle: barycentric signs of the circumcenter = signs of its angles.
      signs.size = 3;
      for (int i = 0; i < 3; ++i) {
        signs.signs[i] = kernel_.angle_sign(sigma[(i + 1) % 3], sigma[i], sigma[(i + 2) % 3]);
        if (signs.signs[i] == CGAL::NEGATIVE) return false;  // obtuse: z(σ) ∉ σ
      }
    } else {
      signs = kernel_.circumcenter_barycentric_signs(sigma);
    }
    if (signs.any_negative()) return false;
    on_boundary = signs.any_zero();
    return true;
  }

  /// Site p against the smallest orthogonal sphere of σ (ON_BOUNDED_SIDE: z(σ) ∉ V(σ)).
  CGAL::Bounded_side link_side(const Simplex& sigma, SiteId p) const {
    if (!kernel_.sites().weighted() && sigma.dimension() == 1) {
      // Unweighted edge ab: p inside / on / outside the diametral sphere iff the angle apb is
      // obtuse / right / acute.
      const CGAL::Sign angle = kernel_.angle_sign(sigma[0], p, sigma[1]);
      return angle == CGAL::NEGATIVE ? CGAL::ON_BOUNDED_SIDE
                                     : (angle == CGAL::ZERO ? CGAL::ON_BOUNDARY : CGAL::ON_UNBOUNDED_SIDE);
    }
    return kernel_.side_of_orthogonal_sphere(sigma, p);
  }

  /// Records σ, whose z(σ) lies in σ ∩ V(σ): critical, or a degeneracy (Assumption 2.2).
  void record(const Simplex& sigma, bool on_simplex_boundary, std::optional<SiteId> on_sphere) {
    if (!on_simplex_boundary && !on_sphere) {
      ++out_.critical_counts[static_cast<std::size_t>(sigma.dimension())];
      out_.critical.push_back(sigma);
      return;
    }
    Degeneracy d;
    d.assumption = Assumption::CriticalGeneralPosition;
    d.simplex = sigma.vertices();
    if (on_simplex_boundary)
      d.detail = "critical point z(σ) of this " + std::to_string(sigma.dimension()) +
                 "-simplex lies on its relative boundary (a zero barycentric coordinate)";
    if (on_sphere) {
      if (!d.detail.empty()) d.detail += "; ";
      d.detail += "the witness site lies on the smallest orthogonal sphere: z(σ) on the relative boundary of V(σ)";
      d.witness = on_sphere;
    }
    out_.degeneracies.push_back(std::move(d));
  }

  /// Same, with the link given as a range.
  template <class LinkRange>
  void classify(const Simplex& sigma, const LinkRange& link, bool centred_shortcut = false) {
    classify_streaming(
        sigma,
        [&](auto&& visit) {
          for (SiteId p : link)
            if (!visit(p)) return;
        },
        centred_shortcut);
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

/// Records the CPU time of consecutive phases into CriticalAnalysis::phase_seconds (thread CPU
/// time, so that other processes on the machine do not distort the split).
class PhaseTimer {
 public:
  explicit PhaseTimer(CriticalAnalysis& out) : out_(out), start_(now()) {}
  void lap(const std::string& phase) {
    const double t = now();
    out_.phase_seconds.emplace_back(phase, t - start_);
    start_ = t;
  }

 private:
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  CriticalAnalysis& out_;
  double start_;
};

/// Canonical order: critical simplices sorted, degeneracies by assumption then sites.
void sort_results(CriticalAnalysis& out);

/// The critical edges and cells of the sites (index 1..n), on their complex; the vertices (index 0)
/// are classified by the caller, the same in every dimension.
void classify_simplices_2(const PointSet& sites, const DelaunayComplex& complex, CriticalCollector& collect,
                          CriticalAnalysis& out, PhaseTimer& timer);
void classify_simplices_3(const PointSet& sites, const DelaunayComplex& complex, CriticalCollector& collect,
                          CriticalAnalysis& out, PhaseTimer& timer);

}  // namespace flowcert::detail
