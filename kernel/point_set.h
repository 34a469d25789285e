// A finite set of (possibly weighted) sites in R^n, n = 2 or 3, with its exact values.
//
// Thesis Sec. 1.4.2: a weighted point q = (q̃, w_q) has power π_q(x) = ‖x − q̃‖² − w_q; an
// unweighted set has all weights 0. The analysed numbers are exact: in exact-rational mode the
// rationals written in the input, in double-input mode the doubles nearest to them.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/kernel/ids.h"

#include <array>
#include <vector>

namespace flowcert {

/// Largest ambient dimension compiled in. The predicates are written for any n; raising this
/// constant (and adding a triangulation adaptor) is what dD support needs.
constexpr int kMaxDimension = 3;

/// An exact point of R^n (n coordinates).
using ExactPoint = std::vector<Rational>;

class PointSet {
 public:
  PointSet(int dimension, bool weighted, ArithmeticMode mode);

  /// Appends a site given exactly (exact-rational mode).
  void add_exact(const std::vector<Rational>& coordinates, const Rational& weight);
  /// Appends a site given by doubles (double-input mode).
  void add_double(const std::vector<double>& coordinates, double weight);

  int dimension() const { return dimension_; }
  bool weighted() const { return weighted_; }
  ArithmeticMode mode() const { return mode_; }
  std::size_t size() const { return approx_weight_.size(); }
  bool empty() const { return size() == 0; }

  /// Nearest double (the value itself in double-input mode).
  double approx(SiteId site, int axis) const { return approx_[index(site, axis)]; }
  double approx_weight(SiteId site) const { return approx_weight_[site.value()]; }
  /// Interval enclosing the exact value.
  Interval interval(SiteId site, int axis) const;
  Interval interval_weight(SiteId site) const;
  /// The exact value analysed.
  Rational exact(SiteId site, int axis) const;
  Rational exact_weight(SiteId site) const;
  ExactPoint exact_point(SiteId site) const;
  /// All |coordinates| ≤ 2¹⁰⁰ and |weights| ≤ 2²⁰⁰: the error-bounded double stage applies.
  bool moderate_magnitudes() const { return moderate_; }

 private:
  std::size_t index(SiteId site, int axis) const {
    return static_cast<std::size_t>(site.value()) * static_cast<std::size_t>(dimension_) +
           static_cast<std::size_t>(axis);
  }

  int dimension_;
  bool weighted_;
  ArithmeticMode mode_;
  std::vector<double> approx_, approx_weight_;
  // Exact-rational mode only: the rationals and their enclosing intervals.
  std::vector<Rational> exact_, exact_weight_;
  std::vector<Interval> interval_, interval_weight_;
  bool moderate_ = true;
  void note_magnitudes(const std::vector<double>& coordinates, double weight);
};

}  // namespace flowcert
