// The 800×800 SVG frame of the planar drawings (flowcert stable, unstable): the sites' bounding
// square with a 5% margin, y up. Drawing only: the geometry is exact, its picture is in doubles.
#pragma once

#include "flowcert/kernel/point_set.h"

#include <algorithm>
#include <ostream>
#include <string>

namespace flowcert::app {

class PlanarSvgFrame {
 public:
  explicit PlanarSvgFrame(const PointSet& sites) {
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      for (int a = 0; a < 2; ++a) {
        lo_[a] = std::min(lo_[a], sites.approx(SiteId(i), a));
        hi_[a] = std::max(hi_[a], sites.approx(SiteId(i), a));
      }
    span_ = std::max(hi_[0] - lo_[0], hi_[1] - lo_[1]);
    margin_ = 0.05 * span_;
  }
  double span() const { return span_; }
  double x(double value) const { return (value - lo_[0] + margin_) / (span_ + 2 * margin_) * kSize; }
  double y(double value) const { return kSize - (value - lo_[1] + margin_) / (span_ + 2 * margin_) * kSize; }
  double x(const Rational& value) const { return x(value.get_d()); }
  double y(const Rational& value) const { return y(value.get_d()); }
  /// The XML header, the <svg> element with its title, and a white background.
  void open(std::ostream& out, const std::string& title) const {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kSize
        << "\" height=\"" << kSize << "\" viewBox=\"0 0 " << kSize << " " << kSize << "\">\n"
        << "<title>" << title << "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  }

 private:
  static constexpr double kSize = 800;
  double lo_[2] = {1e300, 1e300}, hi_[2] = {-1e300, -1e300};
  double span_ = 0, margin_ = 0;
};

}  // namespace flowcert::app
