// The CGAL kernels FlowCert's triangulations and predicates run on, and the conversion of a
// site's coordinates into them: Epick (exact predicates on the doubles) in double-input mode,
// Epeck (lazy exact rationals) in exact-rational mode. Without the triangulation headers
// (kernel/triangulations.h), so the units that only evaluate predicates compile faster.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/kernel/point_set.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdint>
#include <type_traits>
#include <vector>

namespace flowcert::triangulation {

using DoubleKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;

/// A kernel's field number built from an exact rational (Epeck) or the site's double (Epick).
template <class K>
typename K::FT coordinate(const PointSet& sites, SiteId site, int axis) {
  if constexpr (std::is_same_v<K, DoubleKernel>) {
    return sites.approx(site, axis);
  } else {
    return typename K::FT(typename K::FT::ET(sites.exact(site, axis).get_mpq_t()));
  }
}
template <class K>
typename K::FT weight(const PointSet& sites, SiteId site) {
  if constexpr (std::is_same_v<K, DoubleKernel>) {
    return sites.approx_weight(site);
  } else {
    return typename K::FT(typename K::FT::ET(sites.exact_weight(site).get_mpq_t()));
  }
}

/// The unweighted point of a (weighted) triangulation point.
template <bool Weighted, class P>
auto bare(const P& p) {
  if constexpr (Weighted)
    return p.point();
  else
    return p;
}

/// A kernel choice as a type: K and whether the sites are weighted.
template <class K, bool Weighted>
struct KernelChoice {
  using Kernel = K;
  static constexpr bool weighted = Weighted;
};

/// Calls `body(KernelChoice<K, W>{})` for the sites' kernel (Epeck for exact-rational input, Epick
/// otherwise) and weightedness: the one place the number type is picked from the input.
template <class Body>
decltype(auto) with_kernel_of(const PointSet& sites, Body&& body) {
  const bool exact = sites.mode() == ArithmeticMode::ExactRational;
  if (sites.weighted())
    return exact ? body(KernelChoice<ExactKernel, true>{}) : body(KernelChoice<DoubleKernel, true>{});
  return exact ? body(KernelChoice<ExactKernel, false>{}) : body(KernelChoice<DoubleKernel, false>{});
}

/// The sites as points of K in R^N (2 or 3), weighted points when Weighted, in site order.
template <class K, bool Weighted, int N>
auto cgal_points(const PointSet& sites) {
  using Bare = std::conditional_t<N == 2, typename K::Point_2, typename K::Point_3>;
  using Weighted_point = std::conditional_t<N == 2, typename K::Weighted_point_2, typename K::Weighted_point_3>;
  std::vector<std::conditional_t<Weighted, Weighted_point, Bare>> points;
  points.reserve(sites.size());
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    const SiteId s(i);
    Bare p = [&] {
      if constexpr (N == 2)
        return Bare(coordinate<K>(sites, s, 0), coordinate<K>(sites, s, 1));
      else
        return Bare(coordinate<K>(sites, s, 0), coordinate<K>(sites, s, 1), coordinate<K>(sites, s, 2));
    }();
    if constexpr (Weighted)
      points.emplace_back(p, weight<K>(sites, s));
    else
      points.push_back(p);
  }
  return points;
}

}  // namespace flowcert::triangulation
