// A surface whose ground truth lies in a controlled way (tests only): theorem checks must say
// `violated` when their ground truth is doctored, which shows they can fail (issue [ch3-checks]
// item 4). Everything not doctored is delegated to the real surface.
#pragma once

#include "flowcert/proofs/surfaces/surface.h"

#include <memory>
#include <optional>

namespace flowcert::test {

struct Doctoring {
  Rational feature_scale = 1;        ///< f ← scale·f
  Rational feature_growth = 0;       ///< f ← f·(1 + growth·s(x))
  bool zero_medial_distance = false; ///< m ← 0 (every point reported on the medial axis side)
  bool reflect_centre = false;       ///< x̌ ← 2x − x̌
  bool swap_normal_axes = false;     ///< ∇F with its first two coordinates swapped (normals only)
  std::optional<surfaces::Betti> inner_shape_betti;  ///< claimed Betti numbers of S
};

class DoctoredSurface : public surfaces::Surface {
 public:
  DoctoredSurface(std::shared_ptr<const surfaces::Surface> real, Doctoring d) : real_(std::move(real)), d_(d) {}
  std::string name() const override { return real_->name(); }
  std::string spec() const override { return "doctored(" + real_->spec() + ")"; }
  int dimension() const override { return real_->dimension(); }
  std::vector<surfaces::ParamBox> parameter_domain() const override { return real_->parameter_domain(); }
  using Surface::point;
  std::vector<surfaces::Ival> point(int c, const std::vector<surfaces::Ival>& u) const override { return real_->point(c, u); }
  std::vector<surfaces::Ad> point_ad(int c, const std::vector<surfaces::Ad>& u) const override { return real_->point_ad(c, u); }
  std::array<double, 3> point_double(int c, const double* u) const override { return real_->point_double(c, u); }
  Rational implicit(const std::vector<Rational>& x) const override { return real_->implicit(x); }
  surfaces::Ad implicit_ad(const std::vector<surfaces::Ad>& x) const override {
    surfaces::Ad F = real_->implicit_ad(x);
    if (d_.swap_normal_axes && F.gradient.size() >= 2) std::swap(F.gradient[0], F.gradient[1]);
    return F;
  }
  surfaces::Ival medial_distance(const std::vector<Rational>& z) const override { return real_->medial_distance(z); }
  surfaces::Ival feature_size_over(const surfaces::ParamBox& b) const override { return real_->feature_size_over(b); }
  double feature_size_double(int c, const double* u) const override { return real_->feature_size_double(c, u); }
  surfaces::Ival min_feature_size() const override { return real_->min_feature_size(); }
  surfaces::Betti betti_surface() const override { return real_->betti_surface(); }
  surfaces::Betti betti_inner_shape() const override {
    return d_.inner_shape_betti ? *d_.inner_shape_betti : real_->betti_inner_shape();
  }

  surfaces::GroundTruth ground_truth(const std::vector<Rational>& x) const override {
    surfaces::GroundTruth t = real_->ground_truth(x);
    using surfaces::Ival;
    t.feature_size = t.feature_size * Ival(d_.feature_scale) * (Ival(1) + Ival(d_.feature_growth) * t.distance);
    if (d_.zero_medial_distance) t.m = Ival(0);
    if (d_.reflect_centre && !t.centre.empty())
      for (std::size_t a = 0; a < t.centre.size(); ++a) t.centre[a] = Ival(2) * Ival(x[a]) - t.centre[a];
    return t;
  }

 private:
  std::shared_ptr<const surfaces::Surface> real_;
  Doctoring d_;
};

/// A surface whose local feature size is `scale` times the real one everywhere (ground truth,
/// certified bounds and the sampler's doubles): a sample of it is a (scale-times) finer ε-sample
/// on paper. Tests only: it lets a check whose hypotheses need a tiny ε run on a small sample.
class InflatedFeature : public DoctoredSurface {
 public:
  InflatedFeature(std::shared_ptr<const surfaces::Surface> real, int scale)
      : DoctoredSurface(real, scaled(scale)), real_(std::move(real)), scale_(scale) {}
  std::string spec() const override { return "inflated-f(" + real_->spec() + ")"; }
  static Doctoring scaled(int scale) {
    Doctoring d;
    d.feature_scale = scale;
    return d;
  }
  surfaces::Ival feature_size_over(const surfaces::ParamBox& b) const override {
    return real_->feature_size_over(b) * surfaces::Ival(scale_);
  }
  double feature_size_double(int c, const double* u) const override { return real_->feature_size_double(c, u) * scale_; }
  surfaces::Ival min_feature_size() const override { return real_->min_feature_size() * surfaces::Ival(scale_); }

 private:
  std::shared_ptr<const surfaces::Surface> real_;
  int scale_;
};

}  // namespace flowcert::test
