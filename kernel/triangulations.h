// CGAL triangulation types FlowCert builds on (the kernels: cgal_kernels.h; STYLE.md 2). The sites
// are triangulated once, in algorithms/delaunay/; the benches use these types for their baselines.
//
// Double-input mode triangulates with Epick (exact predicates on the doubles); exact-rational
// mode with Epeck (lazy exact rationals). Each vertex carries the SiteId of its input site; each
// face (2D) and cell (3D) an index the analyses use for flat per-cell arrays.
#pragma once

#include "flowcert/kernel/cgal_kernels.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <cstdint>

namespace flowcert::triangulation {

template <class K>
using Delaunay2 = CGAL::Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<
           CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>,
           CGAL::Triangulation_face_base_with_info_2<std::uint32_t, K>>>;

template <class K>
using Regular2 = CGAL::Regular_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<
           CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K,
                                                       CGAL::Regular_triangulation_vertex_base_2<K>>,
           CGAL::Triangulation_face_base_with_info_2<std::uint32_t, K,
                                                     CGAL::Regular_triangulation_face_base_2<K>>>>;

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

}  // namespace flowcert::triangulation
