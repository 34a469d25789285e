#include "flowcert/kernel/point_set.h"

#include <CGAL/Gmpq.h>

#include <cmath>
#include <stdexcept>

namespace flowcert {

namespace {
Interval enclose(const Rational& value) {
  // mpq -> interval with outward rounding, via CGAL's Gmpq conversion.
  const std::pair<double, double> range = CGAL::to_interval(CGAL::Gmpq(value.get_mpq_t()));
  return Interval(range.first, range.second);
}
}  // namespace

PointSet::PointSet(int dimension, bool weighted, ArithmeticMode mode)
    : dimension_(dimension), weighted_(weighted), mode_(mode) {
  if (dimension < 1 || dimension > kMaxDimension)
    throw std::invalid_argument("PointSet: dimension must be between 1 and " +
                                std::to_string(kMaxDimension));
}

void PointSet::note_magnitudes(const std::vector<double>& coordinates, double weight) {
  for (double c : coordinates) moderate_ = moderate_ && std::fabs(c) <= 0x1.0p+100;
  moderate_ = moderate_ && std::fabs(weight) <= 0x1.0p+200;
}

void PointSet::add_exact(const std::vector<Rational>& coordinates, const Rational& weight) {
  if (mode_ != ArithmeticMode::ExactRational)
    throw std::logic_error("PointSet::add_exact on a double-input set");
  if (static_cast<int>(coordinates.size()) != dimension_)
    throw std::invalid_argument("PointSet::add_exact: wrong number of coordinates");
  for (const Rational& c : coordinates) {
    exact_.push_back(c);
    const Interval enclosure = enclose(c);
    interval_.push_back(enclosure);
    approx_.push_back(nearest_double(c));  // not to_double(enclosure): its midpoint may be 1 ulp off
  }
  exact_weight_.push_back(weighted_ ? weight : Rational(0));
  interval_weight_.push_back(enclose(exact_weight_.back()));
  approx_weight_.push_back(nearest_double(exact_weight_.back()));  // get_d() truncates
  note_magnitudes(std::vector<double>(approx_.end() - dimension_, approx_.end()), approx_weight_.back());
}

void PointSet::add_double(const std::vector<double>& coordinates, double weight) {
  if (mode_ != ArithmeticMode::DoubleInput)
    throw std::logic_error("PointSet::add_double on an exact-rational set");
  if (static_cast<int>(coordinates.size()) != dimension_)
    throw std::invalid_argument("PointSet::add_double: wrong number of coordinates");
  approx_.insert(approx_.end(), coordinates.begin(), coordinates.end());
  approx_weight_.push_back(weighted_ ? weight : 0.0);
  note_magnitudes(coordinates, approx_weight_.back());
}

Interval PointSet::interval(SiteId site, int axis) const {
  return mode_ == ArithmeticMode::DoubleInput ? Interval(approx_[index(site, axis)])
                                              : interval_[index(site, axis)];
}

Interval PointSet::interval_weight(SiteId site) const {
  return mode_ == ArithmeticMode::DoubleInput ? Interval(approx_weight_[site.value()])
                                              : interval_weight_[site.value()];
}

Rational PointSet::exact(SiteId site, int axis) const {
  return mode_ == ArithmeticMode::DoubleInput ? Rational(approx_[index(site, axis)])
                                              : exact_[index(site, axis)];
}

Rational PointSet::exact_weight(SiteId site) const {
  return mode_ == ArithmeticMode::DoubleInput ? Rational(approx_weight_[site.value()])
                                              : exact_weight_[site.value()];
}

ExactPoint PointSet::exact_point(SiteId site) const {
  ExactPoint point(static_cast<std::size_t>(dimension_));
  for (int axis = 0; axis < dimension_; ++axis) point[axis] = exact(site, axis);
  return point;
}

}  // namespace flowcert
