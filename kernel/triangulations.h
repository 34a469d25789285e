// CGAL triangulation types FlowCert builds on, one place for every kernel choice (STYLE.md 2).
//
// Double-input mode triangulates with Epick (exact predicates on the doubles); exact-rational
// mode with Epeck (lazy exact rationals). Each vertex carries the SiteId of its input site; each
// 3D cell an index the analyses use for flat per-cell arrays.
#pragma once

#include "kernel/arithmetic.h"
#include "kernel/point_set.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <cstdint>

namespace flowcert::triangulation {

using DoubleKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;

template <class K>
using Delaunay2 = CGAL::Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<
           CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>,
           CGAL::Triangulation_face_base_2<K>>>;

template <class K>
using Regular2 = CGAL::Regular_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<
           CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K,
                                                       CGAL::Regular_triangulation_vertex_base_2<K>>,
           CGAL::Regular_triangulation_face_base_2<K>>>;

template <class K>
using Delaunay3 = CGAL::Delaunay_triangulation_3<
    K, CGAL::Triangulation_data_structure_3<
           CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>,
           CGAL::Triangulation_cell_base_with_info_3<std::uint32_t, K,
                                                     CGAL::Delaunay_triangulation_cell_base_3<K>>>>;

template <class K>
using Regular3 = CGAL::Regular_triangulation_3<
    K, CGAL::Triangulation_data_structure_3<
           CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K,
                                                       CGAL::Regular_triangulation_vertex_base_3<K>>,
           CGAL::Triangulation_cell_base_with_info_3<std::uint32_t, K,
                                                     CGAL::Regular_triangulation_cell_base_3<K>>>>;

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

}  // namespace flowcert::triangulation
