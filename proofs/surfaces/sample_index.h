// A uniform-grid hash over sample points (doubles), for choosing candidates. It never decides a
// bound by itself: the certificates use it only to pick *which* sample point to bound against
// (any choice gives a valid upper bound), or, for δ, to know which points lie far away, with one
// whole cell of slack against the rounding of the cell computation (see `ring_complete`).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace flowcert::surfaces {

using SamplePoint = std::array<double, 3>;

class SampleIndex {
 public:
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  SampleIndex(int dimension, double cell) : dimension_(dimension), cell_(cell) {}

  int dimension() const { return dimension_; }
  double cell() const { return cell_; }
  std::size_t size() const { return points_.size(); }
  const SamplePoint& operator[](std::size_t i) const { return points_[i]; }
  const std::vector<SamplePoint>& points() const { return points_; }

  void insert(const SamplePoint& p) {
    cells_[key(cell_of(p))].push_back(static_cast<std::uint32_t>(points_.size()));
    points_.push_back(p);
    for (int i = 0; i < dimension_; ++i) {
      lo_[i] = std::min(lo_[i], cell_of(p)[i]);
      hi_[i] = std::max(hi_[i], cell_of(p)[i]);
    }
  }

  static double squared(const SamplePoint& a, const SamplePoint& b, int dimension) {
    double s = 0;
    for (int i = 0; i < dimension; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return s;
  }

  /// Index of an (approximately) nearest point other than `exclude`, npos if none.
  std::size_t nearest(const SamplePoint& x, std::size_t exclude = npos) const {
    std::size_t best = npos;
    double best_d2 = std::numeric_limits<double>::infinity();
    const auto c = cell_of(x);
    const long max_ring = max_ring_from(c);
    for (long k = 0; k <= max_ring; ++k) {
      visit_ring(c, k, [&](std::uint32_t i) {
        if (i == exclude) return;
        const double d2 = squared(x, points_[i], dimension_);
        if (d2 < best_d2) best_d2 = d2, best = i;
      });
      if (best != npos && std::sqrt(best_d2) <= static_cast<double>(k) * cell_) break;
    }
    return best;
  }

  /// True iff some point lies within `radius` of x (double arithmetic: a sampling heuristic).
  bool any_within(const SamplePoint& x, double radius) const {
    const auto c = cell_of(x);
    const long rings = static_cast<long>(std::ceil(radius / cell_)) + 1;
    bool found = false;
    for (long k = 0; k <= rings && !found; ++k)
      visit_ring(c, k, [&](std::uint32_t i) {
        if (!found && squared(x, points_[i], dimension_) < radius * radius) found = true;
      });
    return found;
  }

  /// Calls f(i) for every point in the cells of Chebyshev ring ≤ `rings` around x's cell. Every
  /// point not visited has some coordinate differing from x's by more than (rings − 1)·cell:
  /// its computed cell index differs by ≥ rings + 1 and rounding moves an index by at most one.
  template <class F>
  void for_each_in_rings(const SamplePoint& x, long rings, F f) const {
    const auto c = cell_of(x);
    for (long k = 0; k <= rings; ++k) visit_ring(c, k, f);
  }

 private:
  using Cell = std::array<long, 3>;
  Cell cell_of(const SamplePoint& p) const {
    Cell c{0, 0, 0};
    for (int i = 0; i < dimension_; ++i) c[i] = static_cast<long>(std::floor(p[i] / cell_));
    return c;
  }
  static std::uint64_t key(const Cell& c) {
    auto part = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & ((1ULL << 21) - 1); };
    return part(c[0]) | (part(c[1]) << 21) | (part(c[2]) << 42);
  }
  long max_ring_from(const Cell& c) const {
    long m = 0;
    for (int i = 0; i < dimension_; ++i) m = std::max({m, std::abs(c[i] - lo_[i]), std::abs(c[i] - hi_[i])});
    return m;
  }
  template <class F>
  void visit_ring(const Cell& c, long k, F&& f) const {
    const long kz = dimension_ == 3 ? k : 0;
    for (long dx = -k; dx <= k; ++dx)
      for (long dy = -k; dy <= k; ++dy)
        for (long dz = -kz; dz <= kz; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != k) continue;
          auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (std::uint32_t i : it->second) f(i);
        }
  }

  int dimension_;
  double cell_;
  std::vector<SamplePoint> points_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  Cell lo_{std::numeric_limits<long>::max(), std::numeric_limits<long>::max(), 0};
  Cell hi_{std::numeric_limits<long>::min(), std::numeric_limits<long>::min(), 0};
};

}  // namespace flowcert::surfaces
