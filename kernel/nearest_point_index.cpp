#include "flowcert/kernel/nearest_point_index.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <cmath>
#include <limits>

namespace flowcert {

namespace {
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Search_traits_3<Epick>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
}  // namespace

struct NearestPointIndex3::Tree {
  Search::Tree tree;
};

NearestPointIndex3::NearestPointIndex3(const std::vector<std::array<double, 3>>& points) : tree_(new Tree) {
  for (const auto& p : points) tree_->tree.insert(Epick::Point_3(p[0], p[1], p[2]));
  // CGAL's build() dereferences the first point: an empty tree stays unbuilt (fuzz_reconstruct:
  // a sample with no pole at all).
  if (!points.empty()) tree_->tree.build();
}

NearestPointIndex3::~NearestPointIndex3() = default;
NearestPointIndex3::NearestPointIndex3(NearestPointIndex3&&) noexcept = default;
NearestPointIndex3& NearestPointIndex3::operator=(NearestPointIndex3&&) noexcept = default;

bool NearestPointIndex3::empty() const { return tree_->tree.empty(); }

double NearestPointIndex3::distance_to_nearest(const std::array<double, 3>& x) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  Search search(tree_->tree, Epick::Point_3(x[0], x[1], x[2]), 1);
  return std::sqrt(search.begin()->second);  // the search reports squared distances
}

}  // namespace flowcert
