// Nearest-point queries on a fixed set of double points in R³ (a k-d tree). Used by estimates
// that are labelled as such (the sampling diagnosis's feature-size estimate, proofs/checks/
// sampling_diagnosis.h): no geometric or topological fact is decided with it.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace flowcert {

class NearestPointIndex3 {
 public:
  explicit NearestPointIndex3(const std::vector<std::array<double, 3>>& points);
  ~NearestPointIndex3();
  NearestPointIndex3(NearestPointIndex3&&) noexcept;
  NearestPointIndex3& operator=(NearestPointIndex3&&) noexcept;

  bool empty() const;
  /// Euclidean distance from x to the nearest indexed point (∞ when the set is empty).
  double distance_to_nearest(const std::array<double, 3>& x) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace flowcert
