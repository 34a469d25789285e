// Shared per-simplex step of the critical-point search (internal to critical/).
#pragma once

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/power_kernel.h"

#include <time.h>
#include <algorithm>
#include <exception>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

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
  /// Appends another collection's pairs (a worker's, in range order).
  void append(const CosphericalGroups& other) { pairs_.insert(pairs_.end(), other.pairs_.begin(), other.pairs_.end()); }
  /// Emits one Assumption 1.3 degeneracy per group.
  void report(CriticalAnalysis& out, const std::string& detail) const;

 private:
  std::vector<std::vector<SiteId>> pairs_;
};

/// Records the CPU time of consecutive phases into CriticalAnalysis::phase_seconds (thread CPU
/// time, so that other processes on the machine do not distort the split).
class PhaseTimer {
 public:
  /// `wall`: wall-clock time instead (phases run on several threads).
  explicit PhaseTimer(CriticalAnalysis& out, bool wall = false) : out_(out), wall_(wall), start_(now()) {}
  void lap(const std::string& phase) {
    const double t = now();
    out_.phase_seconds.emplace_back(phase, t - start_);
    start_ = t;
  }

 private:
  double now() const {
    timespec t{};
    clock_gettime(wall_ ? CLOCK_MONOTONIC : CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  CriticalAnalysis& out_;
  bool wall_;
  double start_;
};

/// Cells below which a classification pass in R³ runs on one worker whatever the thread count.
constexpr std::size_t kParallelPassMinimumCells = 4096;

/// CriticalOptions::threads resolved: 0 is one per core.
inline unsigned worker_count(unsigned requested) {
  return requested != 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
}

/// The workers of a parallel classification pass. Each has its own kernel (filter statistics
/// are per kernel), partial result and collector; run(count, pass) calls
/// pass(worker, collector, begin, end) on contiguous ranges of [0, count), one per worker, and
/// appends the partial results to the main one in range order — the order the sequential pass
/// records in. One worker: the pass runs on the main collector itself.
class ClassificationWorkers {
 public:
  ClassificationWorkers(CriticalCollector& main, CriticalAnalysis& out, unsigned threads) : main_(main), out_(out) {
    if (threads <= 1) return;
    for (unsigned k = 0; k < threads; ++k) workers_.push_back(std::make_unique<Worker>(main.kernel(), out));
  }
  ~ClassificationWorkers() {
    for (const auto& w : workers_) out_.filter.merge(w->kernel.stats());
  }
  unsigned size() const { return workers_.empty() ? 1u : static_cast<unsigned>(workers_.size()); }

  template <class Pass>
  void run(std::size_t count, Pass&& pass) {
    if (workers_.empty()) {
      pass(0u, main_, std::size_t(0), count);
      return;
    }
    const std::size_t t = workers_.size();
    std::vector<std::exception_ptr> failures(t);
    auto work = [&](std::size_t k) {
      try {
        pass(static_cast<unsigned>(k), workers_[k]->collect, k * count / t, (k + 1) * count / t);
      } catch (...) {
        failures[k] = std::current_exception();
      }
    };
    std::vector<std::thread> threads;
    for (std::size_t k = 1; k < t; ++k) threads.emplace_back(work, k);
    work(0);
    for (std::thread& thread : threads) thread.join();
    for (const std::exception_ptr& failure : failures)
      if (failure) std::rethrow_exception(failure);
    for (const auto& w : workers_) {
      CriticalAnalysis& part = w->part;
      for (std::size_t k = 0; k < part.critical_counts.size(); ++k) {
        out_.critical_counts[k] += part.critical_counts[k];
        out_.delaunay_simplices[k] += part.delaunay_simplices[k];
        part.critical_counts[k] = part.delaunay_simplices[k] = 0;
      }
      out_.critical.insert(out_.critical.end(), part.critical.begin(), part.critical.end());
      out_.degeneracies.insert(out_.degeneracies.end(), part.degeneracies.begin(), part.degeneracies.end());
      part.critical.clear();
      part.degeneracies.clear();
    }
  }

 private:
  struct Worker {
    Worker(const Kernel& main, const CriticalAnalysis& out)
        : kernel(main.sites(), main.evaluation()), collect(kernel, part) {
      part.critical_counts.assign(out.critical_counts.size(), 0);
      part.delaunay_simplices.assign(out.delaunay_simplices.size(), 0);
    }
    Kernel kernel;
    CriticalAnalysis part;
    CriticalCollector collect;
  };
  CriticalCollector& main_;
  CriticalAnalysis& out_;
  std::vector<std::unique_ptr<Worker>> workers_;
};

/// Canonical order: critical simplices sorted, degeneracies by assumption then sites.
void sort_results(CriticalAnalysis& out);

/// The critical edges and cells of the sites (index 1..n), on their complex; the vertices (index 0)
/// are classified by the caller, the same in every dimension.
void classify_simplices_2(const PointSet& sites, const DelaunayComplex& complex, CriticalCollector& collect,
                          CriticalAnalysis& out, PhaseTimer& timer);
/// `threads`: CriticalOptions::threads (the passes in R³ run on that many workers).
void classify_simplices_3(const PointSet& sites, const DelaunayComplex& complex, CriticalCollector& collect,
                          CriticalAnalysis& out, PhaseTimer& timer, unsigned threads);

}  // namespace flowcert::detail
