// See convex_nerve_2.h.
#include "flowcert/algorithms/topology/convex_nerve_2.h"

#include "flowcert/algorithms/topology/betti_numbers.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace flowcert::topology {

namespace {

/// a·x + b·y + c ≤ 0.
struct HalfPlane {
  Rational a, b, c;
  Rational value(const ExactPoint& p) const { return a * p[0] + b * p[1] + c; }
};

Rational cross(const ExactPoint& o, const ExactPoint& p, const ExactPoint& q) {
  return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]);
}

/// {x : cross(q − p, x − p) ≥ 0}, x left of the directed line pq.
HalfPlane left_of(const ExactPoint& p, const ExactPoint& q) {
  const Rational dx = q[0] - p[0], dy = q[1] - p[1];
  // cross = dx (y − p_y) − dy (x − p_x) ≥ 0  ⇔  dy·x − dx·y + (dx p_y − dy p_x) ≤ 0
  return {dy, -dx, dx * p[1] - dy * p[0]};
}

/// {x : ⟨x − p, q − p⟩ ≥ 0}.
HalfPlane ahead_of(const ExactPoint& p, const ExactPoint& q) {
  const Rational dx = q[0] - p[0], dy = q[1] - p[1];
  return {-dx, -dy, dx * p[0] + dy * p[1]};
}

struct Piece {
  std::vector<ExactPoint> vertices;  ///< 1 point, 2 segment ends, or a counter-clockwise polygon
  std::vector<HalfPlane> constraints;
  Rational lo[2], hi[2];
};

Piece make_piece(std::vector<ExactPoint> v, std::size_t index) {
  const std::string where = "convex_union_betti_2: piece " + std::to_string(index);
  if (v.empty()) throw std::invalid_argument(where + " is empty");
  for (const ExactPoint& p : v)
    if (p.size() != 2) throw std::invalid_argument(where + " has a point not in the plane");
  // consecutive duplicates (a closed cycle may repeat its first vertex at the end) go
  std::vector<ExactPoint> u;
  for (ExactPoint& p : v)
    if (u.empty() || !(p == u.back())) u.push_back(std::move(p));
  while (u.size() > 1 && u.front() == u.back()) u.pop_back();
  Piece piece;
  if (u.size() >= 3) {
    int turn = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      const int s = sgn(cross(u[i], u[(i + 1) % u.size()], u[(i + 2) % u.size()]));
      if (s != 0 && turn != 0 && s != turn) throw std::invalid_argument(where + ": its vertices are not in convex position");
      if (s != 0) turn = s;
    }
    if (turn == 0) {  // collinear: the segment between the extremes
      std::sort(u.begin(), u.end());
      u = {u.front(), u.back()};
    } else if (turn < 0) {
      std::reverse(u.begin(), u.end());
    }
  }
  if (u.size() == 1) {
    const ExactPoint& p = u[0];
    piece.constraints = {{1, 0, -p[0]}, {-1, 0, p[0]}, {0, 1, -p[1]}, {0, -1, p[1]}};
  } else if (u.size() == 2) {
    piece.constraints = {left_of(u[0], u[1]), left_of(u[1], u[0]), ahead_of(u[0], u[1]), ahead_of(u[1], u[0])};
  } else {
    for (std::size_t i = 0; i < u.size(); ++i) piece.constraints.push_back(left_of(u[i], u[(i + 1) % u.size()]));
  }
  for (int a = 0; a < 2; ++a) {
    piece.lo[a] = piece.hi[a] = u[0][static_cast<std::size_t>(a)];
    for (const ExactPoint& p : u) {
      if (p[static_cast<std::size_t>(a)] < piece.lo[a]) piece.lo[a] = p[static_cast<std::size_t>(a)];
      if (p[static_cast<std::size_t>(a)] > piece.hi[a]) piece.hi[a] = p[static_cast<std::size_t>(a)];
    }
  }
  piece.vertices = std::move(u);
  return piece;
}

/// Sutherland-Hodgman: the convex set conv(cycle) ∩ {h ≤ 0} by its vertices (empty: disjoint).
std::vector<ExactPoint> clip(const std::vector<ExactPoint>& cycle, const HalfPlane& h) {
  std::vector<ExactPoint> out;
  const std::size_t n = cycle.size();
  if (n == 1) {
    if (sgn(h.value(cycle[0])) <= 0) out.push_back(cycle[0]);
    return out;
  }
  std::vector<Rational> value(n);
  for (std::size_t i = 0; i < n; ++i) value[i] = h.value(cycle[i]);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (sgn(value[i]) <= 0 && (out.empty() || !(out.back() == cycle[i]))) out.push_back(cycle[i]);
    if ((sgn(value[i]) < 0 && sgn(value[j]) > 0) || (sgn(value[i]) > 0 && sgn(value[j]) < 0)) {
      const Rational t = value[i] / (value[i] - value[j]);
      ExactPoint p{cycle[i][0] + t * (cycle[j][0] - cycle[i][0]), cycle[i][1] + t * (cycle[j][1] - cycle[i][1])};
      if (out.empty() || !(out.back() == p)) out.push_back(std::move(p));
    }
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

std::vector<ExactPoint> intersect(std::vector<ExactPoint> set, const Piece& piece) {
  for (const HalfPlane& h : piece.constraints) {
    set = clip(set, h);
    if (set.empty()) break;
  }
  return set;
}

bool boxes_meet(const Piece& a, const Piece& b) {
  for (int k = 0; k < 2; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

}  // namespace

bool convex_pieces_meet_2(const std::vector<std::vector<ExactPoint>>& input) {
  if (input.empty()) return true;
  std::vector<ExactPoint> common = make_piece(input[0], 0).vertices;
  for (std::size_t i = 1; i < input.size() && !common.empty(); ++i) common = intersect(common, make_piece(input[i], i));
  return !common.empty();
}

ConvexUnionBetti convex_union_betti_2(const std::vector<std::vector<ExactPoint>>& input) {
  std::vector<Piece> pieces;
  pieces.reserve(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) pieces.push_back(make_piece(input[i], i));
  ConvexUnionBetti out;
  out.pieces = pieces.size();
  // pairs: candidates by boxes, swept along x
  std::vector<std::size_t> order(pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pieces[a].lo[0] < pieces[b].lo[0]; });
  std::vector<std::vector<std::size_t>> neighbours(pieces.size());  // j > i that meet i
  for (std::size_t x = 0; x < order.size(); ++x)
    for (std::size_t y = x + 1; y < order.size() && !(pieces[order[x]].hi[0] < pieces[order[y]].lo[0]); ++y) {
      const std::size_t i = std::min(order[x], order[y]), j = std::max(order[x], order[y]);
      if (!boxes_meet(pieces[i], pieces[j])) continue;
      if (!intersect(pieces[i].vertices, pieces[j]).empty()) neighbours[i].push_back(j);
    }
  std::vector<std::vector<VertexId>> facets;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    std::sort(neighbours[i].begin(), neighbours[i].end());
    for (std::size_t j : neighbours[i]) {
      facets.push_back({VertexId(static_cast<std::uint32_t>(i)), VertexId(static_cast<std::uint32_t>(j))});
      ++out.meeting_pairs;
    }
  }
  // triples i < j < k, all three pairs meeting; the common part of i and j clipped by k
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (std::size_t j : neighbours[i]) {
      std::vector<std::size_t> both;
      std::set_intersection(neighbours[i].begin(), neighbours[i].end(), neighbours[j].begin(), neighbours[j].end(),
                            std::back_inserter(both));
      if (both.empty()) continue;
      const std::vector<ExactPoint> ij = intersect(pieces[i].vertices, pieces[j]);
      for (std::size_t k : both) {
        if (intersect(ij, pieces[k]).empty()) continue;
        facets.push_back({VertexId(static_cast<std::uint32_t>(i)), VertexId(static_cast<std::uint32_t>(j)),
                          VertexId(static_cast<std::uint32_t>(k))});
        ++out.meeting_triples;
      }
    }
  const SimplicialComplex nerve = SimplicialComplex::from_facets(pieces.size(), facets);
  for (const FieldBetti& b : betti_numbers(nerve, {2, 3})) {
    std::vector<int> values = b.values;
    values.resize(2, 0);  // β₀, β₁ of the 2-skeleton are those of the union; the rest is dropped
    (b.prime == 2 ? out.betti_z2 : out.betti_z3) = values;
  }
  return out;
}

}  // namespace flowcert::topology
