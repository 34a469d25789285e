// Analytic surfaces with certified geometry: the ground truth the theorem checks need
// (thesis Sec. 1.6, thesis.txt lines 1416-1924).
//
// A `Surface` is a closed curve in R² or a closed surface in R³, Σ = ∂S for a bounded inner
// shape S, given both implicitly (F < 0 on int S, F > 0 outside) and by a parametrisation over
// rational parameter boxes. Every quantity is a certified enclosure (MPFI, outward rounding,
// kernel/certified/interval.h):
//   x̂ closest point, s(x) = ‖x − x̂‖, side, x̌ the centre of the medial ball tangent at x̂ on x's
//   side (or at infinity), µ(x) = ‖x̂ − x̌‖, m(x) = ‖x − x̌‖, f(y) = dist(y, M) the local feature
//   size (M = inner ∪ outer medial axis), f₀ = min_Σ f, the outward normal, the area (length)
//   element, and the Betti numbers of Σ and of S.
// Thesis conventions: for x on M, x̂ is not unique, x̌ = x and µ(x) = s(x) (so m(x) = 0).
// Decisions (side, "x is on the medial axis", "x̌ at infinity") are taken on exact rational
// expressions of the rational query point; no tolerance decides anything.
#pragma once

#include "flowcert/kernel/certified/ad.h"
#include "flowcert/kernel/certified/interval.h"

#include <CGAL/enum.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flowcert::surfaces {

using certified::Ad;
using certified::Ival;

/// An axis-aligned box in the parameter domain of one patch of the parametrisation. A patch is
/// one smooth formula X_patch(u) (a piece of a piecewise surface such as the stadium's sides and
/// caps, or one connected component); a box never straddles two patches. The endpoints are
/// doubles, i.e. exact dyadic rationals; only the first `parameter_dimension()` are used.
struct ParamBox {
  int patch = 0;
  std::array<double, 2> lo{}, hi{};
  std::array<double, 2> centre() const {
    return {0.5 * lo[0] + 0.5 * hi[0], 0.5 * lo[1] + 0.5 * hi[1]};
  }
};

/// Betti numbers b0, b1, b2 (b2 = 0 for curves and solids).
using Betti = std::array<int, 3>;

/// Certified ground truth at one rational query point x (DESIGN.md, "Ground truth").
struct GroundTruth {
  enum class Closest {
    Unique,      ///< x ∉ M: x̂ is the unique closest point
    OnMedialAxis ///< x ∈ M (decided exactly): several closest points; x̌ = x, µ = s, m = 0
  };
  std::vector<Rational> x;
  CGAL::Oriented_side side = CGAL::ON_ORIENTED_BOUNDARY;  ///< negative = inside S
  Closest closest_status = Closest::Unique;
  std::vector<Ival> closest;  ///< x̂ (for x ∈ M: one of the closest points)
  Ival distance;              ///< s(x)
  bool centre_at_infinity = false;
  std::vector<Ival> centre;   ///< x̌ (empty when at infinity or x ∈ Σ)
  Ival mu, m;                 ///< unset (NaN-free but meaningless) when at infinity or x ∈ Σ
  Ival feature_size;          ///< f(x̂); for x ∈ M the hull over all closest points
};

class Surface {
 public:
  virtual ~Surface() = default;

  /// Family name ("torus") and canonical spec ("torus:R=2,r=7/10").
  virtual std::string name() const = 0;
  virtual std::string spec() const = 0;
  /// Ambient dimension n (2: curve in R², 3: surface in R³).
  virtual int dimension() const = 0;
  int parameter_dimension() const { return dimension() - 1; }

  /// Boxes whose images under `point` cover Σ (images of any parameter lie on Σ), one or more
  /// per patch.
  virtual std::vector<ParamBox> parameter_domain() const = 0;
  /// The parametrisation X(u) over a box of parameters (interval, certified) ...
  virtual std::vector<Ival> point(int patch, const std::vector<Ival>& u) const = 0;
  /// ... with derivatives (automatic differentiation) ...
  virtual std::vector<Ad> point_ad(int patch, const std::vector<Ad>& u) const = 0;
  /// ... and in plain doubles (only for choosing candidates and sample positions).
  virtual std::array<double, 3> point_double(int patch, const double* u) const = 0;
  std::vector<Ival> point(const ParamBox& box) const;
  /// A rational point exactly on Σ near X(u) (within about 2⁻¹⁶ of u's angles; F = 0 verified
  /// exactly), for families with a rational parametrisation (rational_trig.h); nullopt otherwise.
  virtual std::optional<std::vector<Rational>> exact_point_near(int patch, const double* u) const;

  /// The implicit function F (exact on a rational point; Ad for the gradient).
  virtual Rational implicit(const std::vector<Rational>& x) const = 0;
  virtual Ad implicit_ad(const std::vector<Ad>& x) const = 0;
  /// Inside (negative) / on Σ / outside (positive), exactly.
  CGAL::Oriented_side side(const std::vector<Rational>& x) const;

  /// Outward unit normal ∇F/‖∇F‖ over X(box).
  std::vector<Ival> normal(const ParamBox& box) const;
  /// Area (length) element ‖∂X/∂u₁ × ∂X/∂u₂‖ (‖X'‖ for curves) over the box.
  Ival area_element(const ParamBox& box) const;

  /// dist(z, M) for a rational point z anywhere (certified).
  virtual Ival medial_distance(const std::vector<Rational>& z) const = 0;
  /// An enclosure of f over X(box). Default: f is 1-Lipschitz (thesis line 1642), so
  /// f(X(box)) ⊂ dist(z, M) ± sup‖X(box) − z‖ for a rational z near X(centre).
  virtual Ival feature_size_over(const ParamBox& box) const;
  /// f at the points of an enclosure (same Lipschitz argument).
  Ival feature_size_at(const std::vector<Ival>& y) const;
  /// A plain-double estimate of f at X(u) (sampler density only, never a bound).
  virtual double feature_size_double(int patch, const double* u) const;
  /// f₀ = min over Σ of f.
  virtual Ival min_feature_size() const = 0;

  /// Certified ground truth at a rational point x.
  virtual GroundTruth ground_truth(const std::vector<Rational>& x) const = 0;
  /// sign(‖a − x̌‖ − µ(x)) decided exactly (0: a on the sphere of x's medial ball), for a rational
  /// x ∉ Σ ∪ M with x̌ finite; nullopt where the family has no exact decision for x (the default).
  /// Enclosures cannot decide a sample point on that sphere, e.g. on the circle along which a
  /// torus's inner medial ball touches Σ.
  virtual std::optional<CGAL::Sign> medial_sphere_side(const std::vector<Rational>& x,
                                                       const std::vector<Rational>& a) const;
  /// sign(µ(x) − f(x̂)) decided exactly (never negative: x̌ ∈ M), for x ∉ Σ ∪ M with x̌ finite;
  /// nullopt where the family has no exact decision (the default). Zero inside a torus R ≥ 2r.
  virtual std::optional<CGAL::Sign> medial_radius_excess(const std::vector<Rational>& x) const;

  virtual Betti betti_surface() const = 0;
  virtual Betti betti_inner_shape() const = 0;
};

/// Parses `name:key=value,...` (values exact decimals or p/q). Throws flowcert::InputError
/// for unknown names, unknown or missing keys, and parameters out of range.
std::unique_ptr<Surface> make_surface(const std::string& spec);
/// The names make_surface knows, for messages.
std::string known_surfaces();

// ---- helpers on enclosures -------------------------------------------------------------------
/// Endpoints rounded outward to doubles (certified: MPFR directed rounding).
double lower_double(const Ival& x);
double upper_double(const Ival& x);
/// Interval of an exact double, and the hull of two doubles (no exact-rational tag: fast).
Ival ival(double value);
Ival ival(double lo, double hi);
/// Working precision of new enclosures for a scope (restored on exit).
class PrecisionScope {
 public:
  explicit PrecisionScope(long bits) : saved_(Ival::precision()) { Ival::set_precision(bits); }
  ~PrecisionScope() { Ival::set_precision(saved_); }
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;

 private:
  long saved_;
};
/// min / max of two enclosures.
Ival ival_min(const Ival& a, const Ival& b);
Ival ival_max(const Ival& a, const Ival& b);
/// Euclidean norm of a vector of enclosures.
Ival norm(const std::vector<Ival>& v);
/// A rational point near the centre of an enclosure (exact doubles of the midpoints).
std::vector<Rational> midpoint(const std::vector<Ival>& v);
/// sup ‖v − z‖ as an enclosure of the distance set.
Ival distance(const std::vector<Ival>& v, const std::vector<Rational>& z);

}  // namespace flowcert::surfaces
