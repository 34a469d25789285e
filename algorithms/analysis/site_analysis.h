// The one analysis pipeline of a site set (thesis Ch. 1-2): points -> Kernel -> DelaunayComplex
// -> critical points, each built once, on first use, and shared by everything downstream — the
// flows, the stable and unstable manifolds, the flow complexes, Reconstruct and Wrap. The apps,
// the benches, the fuzz targets and the theorem checks' SampleContext all start here, so a site
// set is triangulated once per run.
#pragma once

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/point_set.h"
#include "flowcert/kernel/power_kernel.h"

#include <any>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace flowcert {

class SiteAnalysis {
 public:
  /// Takes the sites (no duplicates; spanning R^n, checked when the complex is built).
  explicit SiteAnalysis(PointSet sites, CriticalOptions options = {});
  // The kernel refers to sites(): the pipeline stays where it was built.
  SiteAnalysis(const SiteAnalysis&) = delete;
  SiteAnalysis& operator=(const SiteAnalysis&) = delete;

  const PointSet& sites() const { return sites_; }
  int dimension() const { return sites_.dimension(); }

  /// The exact, filtered predicates and constructions on the sites.
  const Kernel& kernel();
  /// The Delaunay (regular) triangulation of the sites: the only one this pipeline builds.
  /// Throws std::invalid_argument if the (non-hidden) sites do not span R^n.
  const DelaunayComplex& complex();
  /// Every critical point of h (weighted iff sites().weighted()), found on complex().
  const CriticalAnalysis& critical();

  /// A result derived from the sites that several users share (a flow complex, the saddle poset,
  /// Σ̃, ...): `make()` once under `name`, then the cached value. The cache is typed: asking for
  /// `name` as another type than it was made with is a std::logic_error, never a reinterpretation.
  template <class T>
  const T& derived(const std::string& name, const std::function<T()>& make) {
    auto it = derived_.find(name);
    if (it == derived_.end())
      it = derived_.emplace(name, std::make_shared<const T>(make())).first;
    const auto* held = std::any_cast<std::shared_ptr<const T>>(&it->second);
    if (!held)
      throw std::logic_error("SiteAnalysis::derived: '" + name + "' is cached as another type than " +
                             typeid(T).name());
    return **held;
  }
  /// Forgets every derived result (after an input they depend on was replaced, e.g. by a test).
  void drop_derived() { derived_.clear(); }

 private:
  PointSet sites_;
  CriticalOptions options_;
  std::unique_ptr<Kernel> kernel_;
  std::unique_ptr<DelaunayComplex> complex_;
  std::optional<CriticalAnalysis> critical_;
  std::map<std::string, std::any> derived_;
};

}  // namespace flowcert
