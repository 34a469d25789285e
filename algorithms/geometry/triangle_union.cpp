// See triangle_union.h.
#include "flowcert/algorithms/geometry/triangle_union.h"

#include "flowcert/algorithms/geometry/exact_convex.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_vertical_decomposition_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>

#include <iterator>
#include <stdexcept>

namespace flowcert {

namespace {
using ChartKernel = CGAL::Simple_cartesian<Rational>;  // exact: every construction is rational
using ChartPoint = ChartKernel::Point_2;
using ChartPolygon = CGAL::Polygon_2<ChartKernel>;
using ChartPolygonWithHoles = CGAL::Polygon_with_holes_2<ChartKernel>;
using ChartSet = CGAL::Polygon_set_2<ChartKernel>;

/// conv(points) on the chart (b1, b2), counter-clockwise.
ChartPolygon chart_polygon(const std::vector<ExactPoint>& barycentric) {
  const std::vector<ExactPoint> hull = planar_extreme_points(barycentric);
  if (hull.size() < 3) throw std::invalid_argument("TriangleUnion: a polygon of dimension below 2");
  ChartPolygon polygon;
  for (const ExactPoint& b : hull) {
    if (b.size() != 3) throw std::invalid_argument("TriangleUnion: barycentric points of a triangle have 3 coordinates");
    polygon.push_back(ChartPoint(b[1], b[2]));
  }
  if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
  return polygon;
}

ExactPoint barycentric(const ChartPoint& p) { return {Rational(1 - p.x() - p.y()), p.x(), p.y()}; }

ChartPolygon whole_triangle() {
  ChartPolygon t;
  t.push_back(ChartPoint(0, 0));
  t.push_back(ChartPoint(1, 0));
  t.push_back(ChartPoint(0, 1));
  return t;
}
}  // namespace

struct TriangleUnion::Set {
  ChartSet set;
};

TriangleUnion::TriangleUnion() : set_(std::make_unique<Set>()) {}
TriangleUnion::~TriangleUnion() = default;
TriangleUnion::TriangleUnion(TriangleUnion&&) noexcept = default;
TriangleUnion& TriangleUnion::operator=(TriangleUnion&&) noexcept = default;

void TriangleUnion::add(const std::vector<ExactPoint>& polygon) { set_->set.join(chart_polygon(polygon)); }

void TriangleUnion::join(const TriangleUnion& other) { set_->set.join(other.set_->set); }

bool TriangleUnion::empty() const { return set_->set.is_empty(); }

bool TriangleUnion::whole() const {
  ChartSet rest(whole_triangle());
  rest.difference(set_->set);
  return rest.is_empty();
}

std::vector<std::vector<ExactPoint>> TriangleUnion::convex_pieces_minus(const TriangleUnion& done) const {
  ChartSet delta = set_->set;
  if (!done.empty()) delta.difference(done.set_->set);
  std::vector<ChartPolygonWithHoles> regions;
  delta.polygons_with_holes(std::back_inserter(regions));
  std::vector<std::vector<ExactPoint>> out;
  const CGAL::Polygon_vertical_decomposition_2<ChartKernel> decompose;
  for (const ChartPolygonWithHoles& region : regions) {
    std::vector<ChartPolygon> convex;
    if (!region.has_holes() && region.outer_boundary().is_convex()) convex.push_back(region.outer_boundary());
    else decompose(region, std::back_inserter(convex));
    for (const ChartPolygon& c : convex) {
      std::vector<ExactPoint> piece;
      for (auto v = c.vertices_begin(); v != c.vertices_end(); ++v) piece.push_back(barycentric(*v));
      out.push_back(std::move(piece));
    }
  }
  return out;
}

}  // namespace flowcert
