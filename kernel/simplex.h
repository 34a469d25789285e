// A simplex of the (weighted) Delaunay complex, named by its sorted vertex ids.
#pragma once

#include "flowcert/kernel/ids.h"
#include "flowcert/kernel/point_set.h"

#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <initializer_list>
#include <vector>

namespace flowcert {

class Simplex {
 public:
  static constexpr int kMaxVertices = kMaxDimension + 1;
  Simplex() = default;
  Simplex(std::initializer_list<SiteId> vertices) {
    for (SiteId v : vertices) push(v);
    normalise();
  }
  explicit Simplex(const std::vector<SiteId>& vertices) {
    for (SiteId v : vertices) push(v);
    normalise();
  }
  /// From a range of at most kMaxVertices ids (no allocation: for enumerating many faces).
  Simplex(const SiteId* first, const SiteId* last) {
    for (; first != last; ++first) push(*first);
    normalise();
  }

  int size() const { return size_; }
  int dimension() const { return size_ - 1; }
  SiteId operator[](int i) const { return vertices_[static_cast<std::size_t>(i)]; }
  const SiteId* begin() const { return vertices_.data(); }
  const SiteId* end() const { return vertices_.data() + size_; }
  bool contains(SiteId v) const { return std::find(begin(), end(), v) != end(); }
  std::vector<SiteId> vertices() const { return {begin(), end()}; }

  friend bool operator==(const Simplex& a, const Simplex& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator<(const Simplex& a, const Simplex& b) {
    if (a.size_ != b.size_) return a.size_ < b.size_;
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  void push(SiteId v) {
    if (size_ >= kMaxVertices) throw std::invalid_argument("Simplex: too many vertices");
    vertices_[static_cast<std::size_t>(size_++)] = v;
  }
  void normalise() {  // insertion sort: at most kMaxVertices entries
    for (int i = 1; i < size_; ++i)
      for (int j = i; j > 0 && vertices_[j] < vertices_[j - 1]; --j) std::swap(vertices_[j], vertices_[j - 1]);
  }

  std::array<SiteId, kMaxVertices> vertices_{};
  int size_ = 0;
};

/// Signs of the barycentric coordinates of a point with respect to a simplex, in vertex order.
struct BarycentricSigns {
  std::array<CGAL::Sign, Simplex::kMaxVertices> signs{};
  int size = 0;

  bool all_positive() const { return count(CGAL::POSITIVE) == size; }
  bool any_negative() const { return count(CGAL::NEGATIVE) > 0; }
  bool any_zero() const { return count(CGAL::ZERO) > 0; }
  int count(CGAL::Sign s) const {
    return static_cast<int>(std::count(signs.begin(), signs.begin() + size, s));
  }
};

}  // namespace flowcert
