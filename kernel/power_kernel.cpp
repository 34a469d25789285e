#include "flowcert/kernel/power_kernel.h"

#include "flowcert/kernel/error_bounded_double.h"

#include <CGAL/Gmpq.h>

#include <array>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace flowcert {

bool GeneralizedGradient::critical() const {
  for (const Rational& c : vector)
    if (c != 0) return false;
  return true;
}

namespace {

constexpr int kMax = kMaxDimension;

// Reads site data as FT: Interval for the filter, Rational for the exact stage.
struct IntervalReader {
  const PointSet& sites;
  Interval coordinate(SiteId s, int axis) const { return sites.interval(s, axis); }
  Interval weight(SiteId s) const { return sites.interval_weight(s); }
};
struct BoundedReader {
  const PointSet& sites;
  // Double-input coordinates are exact doubles; exact-rational ones were rounded (≤ 2 ulp).
  int input_depth() const { return sites.mode() == ArithmeticMode::DoubleInput ? 0 : 2; }
  ErrorBoundedDouble coordinate(SiteId s, int axis) const {
    return ErrorBoundedDouble(sites.approx(s, axis), input_depth());
  }
  ErrorBoundedDouble weight(SiteId s) const { return ErrorBoundedDouble(sites.approx_weight(s), input_depth()); }
};
struct ExactReader {
  const PointSet& sites;
  Rational coordinate(SiteId s, int axis) const { return sites.exact(s, axis); }
  Rational weight(SiteId s) const { return sites.exact_weight(s); }
};

template <class FT>
FT from_rational(const Rational& value);
template <>
Interval from_rational<Interval>(const Rational& value) {
  const auto range = CGAL::to_interval(CGAL::Gmpq(value.get_mpq_t()));
  return Interval(range.first, range.second);
}
template <>
ErrorBoundedDouble from_rational<ErrorBoundedDouble>(const Rational& value) {
  return ErrorBoundedDouble(value.get_d(), 2);  // mpq_get_d truncates: ≤ 1 ulp
}
template <>
Rational from_rational<Rational>(const Rational& value) {
  return value;
}

template <class FT>
using Matrix = std::array<std::array<FT, kMax>, kMax>;

// det of the leading k×k block, k ≤ 3 written out (cofactor expansion generalises to dD).
template <class FT>
FT determinant(const Matrix<FT>& m, int k) {
  switch (k) {
    case 0: return FT(1);
    case 1: return m[0][0];
    case 2: return m[0][0] * m[1][1] - m[0][1] * m[1][0];
    case 3:
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
             m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    default: throw std::logic_error("determinant: k > kMaxDimension");
  }
}

// The Gram system of σ: u_j, G, and Cramer numerators N_j of G λ = rhs, with D = det G.
template <class FT>
struct GramSystem {
  int k = 0, n = 0;
  std::array<std::array<FT, kMax>, kMax> u;  // u[j][axis]
  Matrix<FT> gram;
  FT det;
  std::array<FT, kMax> numerators;

  template <class Reader>
  void set_edges(const Reader& read, const Simplex& sigma, int dimension) {
    k = sigma.dimension();
    n = dimension;
    for (int j = 0; j < k; ++j)
      for (int a = 0; a < n; ++a)
        u[j][a] = read.coordinate(sigma[j + 1], a) - read.coordinate(sigma[0], a);
    for (int i = 0; i < k; ++i)
      for (int j = i; j < k; ++j) {
        FT dot(0);
        for (int a = 0; a < n; ++a) dot += u[i][a] * u[j][a];
        gram[i][j] = gram[j][i] = dot;
      }
    det = determinant(gram, k);
  }

  void solve(const std::array<FT, kMax>& rhs) {
    for (int j = 0; j < k; ++j) {
      Matrix<FT> replaced = gram;
      for (int i = 0; i < k; ++i) replaced[i][j] = rhs[i];
      numerators[j] = determinant(replaced, k);
    }
  }

  // rhs = 2b, b_j = ½(‖u_j‖² + w_0 − w_j): the weighted circumcenter system.
  template <class Reader>
  void solve_circumcenter(const Reader& read, const Simplex& sigma) {
    std::array<FT, kMax> rhs;
    const FT w0 = read.weight(sigma[0]);
    for (int j = 0; j < k; ++j) rhs[j] = gram[j][j] + w0 - read.weight(sigma[j + 1]);
    solve(rhs);
  }

  // rhs_j = ⟨x − p̃_0, u_j⟩: the orthogonal projection of x onto aff σ.
  template <class Reader, class PointFT>
  void solve_projection(const Reader& read, const Simplex& sigma, const std::vector<PointFT>& x) {
    std::array<FT, kMax> rhs;
    for (int j = 0; j < k; ++j) {
      FT dot(0);
      for (int a = 0; a < n; ++a) dot += (from_rational<FT>(x[a]) - read.coordinate(sigma[0], a)) * u[j][a];
      rhs[j] = dot;
    }
    solve(rhs);
  }

  // Barycentric numerators (common positive denominator scale·D): β_0 = scale·D − Σ N_j.
  std::array<FT, kMax + 1> barycentric_numerators(int scale) const {
    std::array<FT, kMax + 1> beta;
    FT rest = det * FT(scale);
    for (int j = 0; j < k; ++j) {
      beta[j + 1] = numerators[j];
      rest -= numerators[j];
    }
    beta[0] = rest;
    return beta;
  }
};

// Sign of an interval, or nullopt when it straddles zero.
std::optional<CGAL::Sign> certain_sign(const Interval& value) {
  if (value.inf() > 0) return CGAL::POSITIVE;
  if (value.sup() < 0) return CGAL::NEGATIVE;
  if (value.inf() == 0 && value.sup() == 0) return CGAL::ZERO;
  return std::nullopt;
}
CGAL::Sign exact_sign(const Rational& value) { return sign_of(value); }

// Runs `evaluate` in three stages: error-bounded doubles (when the input magnitudes allow),
// intervals, exact rationals. `evaluate(reader, sign_of_value)` returns the result, or nullopt
// when sign_of_value could not decide a sign it needed.
template <class Result, class Evaluate>
Result filtered(const PointSet& sites, Evaluation evaluation, FilterStats& stats,
                Evaluate&& evaluate, bool semi_static = true) {
  if (evaluation == Evaluation::Filtered) {
    ++stats.evaluations;
    if (semi_static && sites.moderate_magnitudes()) {
      std::optional<Result> fast = evaluate.template operator()<ErrorBoundedDouble>(
          BoundedReader{sites}, [](const ErrorBoundedDouble& v) { return certain_sign(v); });
      if (fast) return *fast;
    }
    ++stats.semi_static_misses;
    {
      RoundingGuard rounding;
      std::optional<Result> interval =
          evaluate.template operator()<Interval>(IntervalReader{sites}, [](const Interval& v) { return certain_sign(v); });
      if (interval) return *interval;
    }
    ++stats.failures;
  }
  std::optional<Result> exact = evaluate.template operator()<Rational>(
      ExactReader{sites},
      [](const Rational& v) { return std::optional<CGAL::Sign>(exact_sign(v)); });
  if (!exact) throw std::logic_error("exact evaluation left a sign undecided");
  return *exact;
}

}  // namespace

Kernel::Kernel(const PointSet& sites, Evaluation evaluation)
    : sites_(sites),
      evaluation_(evaluation),
      plain_doubles_(evaluation == Evaluation::Filtered && sites.mode() == ArithmeticMode::DoubleInput &&
                     sites.moderate_magnitudes()) {}

namespace {

struct FlatTest {
  const Simplex& sigma;
  int n;
  template <class FT, class Reader, class SignOf>
  std::optional<bool> operator()(const Reader& read, SignOf sign_of_value) const {
    GramSystem<FT> system;
    system.set_edges(read, sigma, n);
    const auto s = sign_of_value(system.det);
    if (!s) return std::nullopt;
    return *s == CGAL::ZERO;
  }
};

template <bool Projection>
struct BarycentricTest {
  const Simplex& sigma;
  int n;
  const ExactPoint* x;  // Projection only
  template <class FT, class Reader, class SignOf>
  std::optional<BarycentricSigns> operator()(const Reader& read, SignOf sign_of_value) const {
    GramSystem<FT> system;
    system.set_edges(read, sigma, n);
    const auto det_sign = sign_of_value(system.det);
    if (!det_sign) return std::nullopt;
    if (*det_sign != CGAL::POSITIVE) throw std::invalid_argument("barycentric signs of a flat simplex");
    int scale = 1;
    if constexpr (Projection) {
      system.solve_projection(read, sigma, *x);
    } else {
      system.solve_circumcenter(read, sigma);
      scale = 2;
    }
    const auto beta = system.barycentric_numerators(scale);
    BarycentricSigns result;
    result.size = sigma.size();
    for (int i = 0; i < result.size; ++i) {
      const auto s = sign_of_value(beta[i]);
      if (!s) return std::nullopt;
      result.signs[i] = *s;
    }
    return result;
  }
};

// Unweighted tetrahedron in R³, straight-line: with a, b, c = p̃₁ − p̃₀, p̃₂ − p̃₀, p̃₃ − p̃₀,
// X = b×c, Y = c×a, Z = a×b, D = a·X and N = ‖a‖²X + ‖b‖²Y + ‖c‖²Z, the circumcenter is
// p̃₀ + N/(2D) and its barycentric coordinates are (2D² − N·(X+Y+Z), N·X, N·Y, N·Z) / 2D².
// Same signs as the Gram form, about half the operations.
struct TetrahedronCircumcenterTest {
  const Simplex& sigma;
  template <class FT, class Reader, class SignOf>
  std::optional<BarycentricSigns> operator()(const Reader& read, SignOf sign_of_value) const {
    std::array<std::array<FT, 3>, 3> e;
    for (int j = 0; j < 3; ++j)
      for (int axis = 0; axis < 3; ++axis)
        e[j][axis] = read.coordinate(sigma[j + 1], axis) - read.coordinate(sigma[0], axis);
    auto cross = [](const std::array<FT, 3>& u, const std::array<FT, 3>& v) -> std::array<FT, 3> {
      return std::array<FT, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    };
    auto dot = [](const std::array<FT, 3>& u, const std::array<FT, 3>& v) -> FT {  // FT, not a gmpxx expression template
      return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    };
    const std::array<std::array<FT, 3>, 3> normal{cross(e[1], e[2]), cross(e[2], e[0]), cross(e[0], e[1])};
    const FT volume = dot(e[0], normal[0]);
    const auto volume_sign = sign_of_value(volume);
    if (!volume_sign) return std::nullopt;
    if (*volume_sign == CGAL::ZERO) throw std::invalid_argument("barycentric signs of a flat simplex");
    std::array<FT, 3> n;
    const FT a2 = dot(e[0], e[0]), b2 = dot(e[1], e[1]), c2 = dot(e[2], e[2]);
    for (int axis = 0; axis < 3; ++axis) n[axis] = a2 * normal[0][axis] + b2 * normal[1][axis] + c2 * normal[2][axis];
    std::array<FT, 4> beta;
    beta[1] = dot(n, normal[0]);
    beta[2] = dot(n, normal[1]);
    beta[3] = dot(n, normal[2]);
    beta[0] = FT(2) * volume * volume - (beta[1] + beta[2] + beta[3]);
    BarycentricSigns result;
    result.size = 4;
    for (int i = 0; i < 4; ++i) {
      const auto s = sign_of_value(beta[i]);
      if (!s) return std::nullopt;
      result.signs[i] = *s;
    }
    return result;
  }
};

struct OrthogonalSphereTest {
  const Simplex& sigma;
  SiteId p;
  int n;
  template <class FT, class Reader, class SignOf>
  std::optional<CGAL::Bounded_side> operator()(const Reader& read, SignOf sign_of_value) const {
    GramSystem<FT> system;
    system.set_edges(read, sigma, n);
    const auto det_sign = sign_of_value(system.det);
    if (!det_sign) return std::nullopt;
    if (*det_sign != CGAL::POSITIVE) throw std::invalid_argument("orthogonal sphere of a flat simplex");
    system.solve_circumcenter(read, sigma);
    std::array<FT, kMax> v;
    FT v_norm2(0);
    for (int a = 0; a < n; ++a) {
      v[a] = read.coordinate(p, a) - read.coordinate(sigma[0], a);
      v_norm2 += v[a] * v[a];
    }
    FT s = system.det * (v_norm2 - read.weight(p) + read.weight(sigma[0]));
    for (int i = 0; i < system.k; ++i) {
      FT dot(0);
      for (int a = 0; a < n; ++a) dot += system.u[i][a] * v[a];
      s -= system.numerators[i] * dot;
    }
    const auto sign = sign_of_value(s);
    if (!sign) return std::nullopt;
    return *sign == CGAL::NEGATIVE ? CGAL::ON_BOUNDED_SIDE
                                   : (*sign == CGAL::ZERO ? CGAL::ON_BOUNDARY : CGAL::ON_UNBOUNDED_SIDE);
  }
};

}  // namespace

namespace {

struct AngleTest {
  SiteId a, apex, b;
  int n;
  template <class FT, class Reader, class SignOf>
  std::optional<CGAL::Sign> operator()(const Reader& read, SignOf sign_of_value) const {
    FT dot(0);
    for (int axis = 0; axis < n; ++axis)
      dot += (read.coordinate(a, axis) - read.coordinate(apex, axis)) *
             (read.coordinate(b, axis) - read.coordinate(apex, axis));
    return sign_of_value(dot);
  }
};

}  // namespace

CGAL::Sign Kernel::angle_sign_staged(SiteId a, SiteId apex, SiteId b) const {
  return filtered<CGAL::Sign>(sites_, evaluation_, stats_, AngleTest{a, apex, b, sites_.dimension()});
}

bool Kernel::is_flat(const Simplex& sigma) const {
  if (sigma.dimension() > sites_.dimension()) return true;
  return filtered<bool>(sites_, evaluation_, stats_, FlatTest{sigma, sites_.dimension()});
}

BarycentricSigns Kernel::circumcenter_barycentric_signs(const Simplex& sigma) const {
  if (!sites_.weighted() && sites_.dimension() == 3 && sigma.dimension() == 3)
    return filtered<BarycentricSigns>(sites_, evaluation_, stats_, TetrahedronCircumcenterTest{sigma});
  return filtered<BarycentricSigns>(sites_, evaluation_, stats_,
                                    BarycentricTest<false>{sigma, sites_.dimension(), nullptr});
}

BarycentricSigns Kernel::barycentric_signs(const Simplex& sigma, const ExactPoint& x) const {
  if (static_cast<int>(x.size()) != sites_.dimension())
    throw std::invalid_argument("barycentric_signs: point of the wrong dimension");
  // The point is exact; the interval stage encloses it.
  return filtered<BarycentricSigns>(sites_, evaluation_, stats_,
                                    BarycentricTest<true>{sigma, sites_.dimension(), &x}, false);
}

CGAL::Bounded_side Kernel::side_of_orthogonal_sphere(const Simplex& sigma, SiteId p) const {
  return filtered<CGAL::Bounded_side>(sites_, evaluation_, stats_,
                                      OrthogonalSphereTest{sigma, p, sites_.dimension()});
}

namespace {

// Exact barycentric coordinates of z(σ) (circumcenter) or of the projection of x onto aff σ.
std::vector<Rational> exact_barycentric(const PointSet& sites, const Simplex& sigma,
                                        const ExactPoint* x) {
  GramSystem<Rational> system;
  ExactReader read{sites};
  system.set_edges(read, sigma, sites.dimension());
  if (system.det == 0) throw std::invalid_argument("construction on a flat simplex");
  int scale = 1;
  if (x) {
    system.solve_projection(read, sigma, *x);
  } else {
    system.solve_circumcenter(read, sigma);
    scale = 2;
  }
  const auto beta = system.barycentric_numerators(scale);
  std::vector<Rational> lambda(static_cast<std::size_t>(sigma.size()));
  const Rational denominator = system.det * scale;
  for (int i = 0; i < sigma.size(); ++i) lambda[i] = beta[i] / denominator;
  return lambda;
}

ExactPoint combine(const PointSet& sites, const Simplex& sigma, const std::vector<Rational>& lambda) {
  ExactPoint point(static_cast<std::size_t>(sites.dimension()), Rational(0));
  for (int i = 0; i < sigma.size(); ++i)
    for (int a = 0; a < sites.dimension(); ++a) point[a] += lambda[i] * sites.exact(sigma[i], a);
  return point;
}

// The unweighted circumcenter in closed form on integers, for edges, triangles and tetrahedra
// in R³ and edges and triangles in R². The vertices are written p̃_i = unit·P_i with P_i ∈ Zⁿ
// (double input: unit = 2^e, the smallest exponent of their coordinates, and no gcd at all;
// exact-rational input: unit = 1/L, L the lcm of their denominators). With U_j = P_{j+1} − P_0
// the circumcenter is z = unit·(P_0·E + M)/E where, for a = U_0, b = U_1, c = U_2,
//   edge          M = a,                                   E = 2
//   triangle, R²  M = (‖a‖²b_y − ‖b‖²a_y, ‖b‖²a_x − ‖a‖²b_x), E = 2(a_x b_y − a_y b_x)
//   triangle, R³  M = (‖a‖²b − ‖b‖²a) × (a × b),           E = 2‖a × b‖²
//   tetrahedron   M = ‖a‖² b×c + ‖b‖² c×a + ‖c‖² a×b,       E = 2⟨a, b×c⟩
// (M/E is homogeneous of degree one, so the unit factors out). One gcd per coordinate instead of
// one per operation of the Gram form. False when not applicable.
bool integer_circumcenter(const PointSet& sites, const Simplex& sigma, ExactPoint& z) {
  const int n = sites.dimension(), k = sigma.dimension();
  if (sites.weighted() || k < 1 || k > n || (n != 2 && n != 3)) return false;
  using Integer = mpz_class;
  std::array<std::array<Integer, 3>, 4> P;  // P[i][axis], zero beyond n
  Integer unit_numerator(1), unit_denominator(1);
  if (sites.mode() == ArithmeticMode::DoubleInput) {
    // each coordinate is m·2^e exactly, m the 53-bit integer frexp gives
    std::array<std::array<long, 3>, 4> exponent{};
    long smallest = std::numeric_limits<long>::max();
    for (int i = 0; i <= k; ++i)
      for (int a = 0; a < n; ++a) {
        int e = 0;
        const double mantissa = std::ldexp(std::frexp(sites.approx(sigma[i], a), &e), 53);
        P[i][a] = Integer(mantissa);
        exponent[i][a] = mantissa == 0 ? std::numeric_limits<long>::max() : e - 53L;
        smallest = std::min(smallest, exponent[i][a]);
      }
    if (smallest == std::numeric_limits<long>::max()) smallest = 0;  // all zero: flat anyway
    for (int i = 0; i <= k; ++i)
      for (int a = 0; a < n; ++a)
        if (sgn(P[i][a]) != 0)
          mpz_mul_2exp(P[i][a].get_mpz_t(), P[i][a].get_mpz_t(), static_cast<mp_bitcnt_t>(exponent[i][a] - smallest));
    if (smallest >= 0)
      mpz_mul_2exp(unit_numerator.get_mpz_t(), unit_numerator.get_mpz_t(), static_cast<mp_bitcnt_t>(smallest));
    else
      mpz_mul_2exp(unit_denominator.get_mpz_t(), unit_denominator.get_mpz_t(), static_cast<mp_bitcnt_t>(-smallest));
  } else {
    for (int i = 0; i <= k; ++i)
      for (int a = 0; a < n; ++a)
        mpz_lcm(unit_denominator.get_mpz_t(), unit_denominator.get_mpz_t(), sites.exact(sigma[i], a).get_den_mpz_t());
    for (int i = 0; i <= k; ++i)
      for (int a = 0; a < n; ++a) {
        const Rational& c = sites.exact(sigma[i], a);
        P[i][a] = c.get_num() * (unit_denominator / c.get_den());
      }
  }
  std::array<std::array<Integer, 3>, 3> U;
  for (int j = 0; j < k; ++j)
    for (int a = 0; a < 3; ++a) U[j][a] = a < n ? Integer(P[j + 1][a] - P[0][a]) : Integer(0);
  const auto dot = [](const std::array<Integer, 3>& x, const std::array<Integer, 3>& y) -> Integer {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  const auto cross = [](const std::array<Integer, 3>& x, const std::array<Integer, 3>& y) {
    return std::array<Integer, 3>{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
  };
  std::array<Integer, 3> M;
  Integer E;
  const std::array<Integer, 3>& a = U[0];
  if (k == 1) {
    M = a;
    E = 2;
  } else if (k == 2) {
    const std::array<Integer, 3>& b = U[1];
    const Integer a2 = dot(a, a), b2 = dot(b, b);
    if (n == 2) {
      M = {a2 * b[1] - b2 * a[1], b2 * a[0] - a2 * b[0], Integer(0)};
      E = 2 * (a[0] * b[1] - a[1] * b[0]);
    } else {
      std::array<Integer, 3> w;
      for (int i = 0; i < 3; ++i) w[i] = a2 * b[i] - b2 * a[i];
      const std::array<Integer, 3> c = cross(a, b);
      M = cross(w, c);
      E = 2 * dot(c, c);
    }
  } else {
    const std::array<Integer, 3>&b = U[1], &c = U[2];
    const std::array<Integer, 3> x = cross(b, c), y = cross(c, a), w = cross(a, b);
    const Integer a2 = dot(a, a), b2 = dot(b, b), c2 = dot(c, c);
    for (int i = 0; i < 3; ++i) M[i] = a2 * x[i] + b2 * y[i] + c2 * w[i];
    E = 2 * dot(a, x);
  }
  if (sgn(E) == 0) throw std::invalid_argument("construction on a flat simplex");
  const Integer denominator = E * unit_denominator;
  z.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    z[i] = Rational((P[0][i] * E + M[i]) * unit_numerator, denominator);
    z[i].canonicalize();
  }
  return true;
}

}  // namespace

namespace {

// A per-thread memo of the unweighted circumcenters of double-input sites. Such a circumcenter
// is a function of the sites' coordinates alone (the doubles are the exact values), so the memo
// is keyed by them and is valid across kernels and point sets. Flow lines merge along Voronoi
// faces and pass the same Voronoi vertices and drivers again: on the 20k torus bench
// (bench_flow), 8 219 distinct piece ends among 49 820 pieces. Bounded: emptied when full.
// The eager-exact reference (Evaluation::ExactOnly) never reads it.
struct CircumcenterKey {
  std::array<double, 12> coordinates{};  // up to 4 sites × 3 axes, in the simplex's vertex order
  int count = 0;
  int dimension = 0;  // a planar and a spatial simplex can share coordinates (z = 0), not circumcenters
  bool operator==(const CircumcenterKey& o) const {
    return count == o.count && dimension == o.dimension && coordinates == o.coordinates;
  }
};
struct CircumcenterKeyHash {
  std::size_t operator()(const CircumcenterKey& k) const {
    std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint64_t>(k.count * 8 + k.dimension);
    for (double c : k.coordinates) {
      std::uint64_t bits = 0;  // −0 == +0: equal keys hash alike
      if (c != 0) std::memcpy(&bits, &c, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};
constexpr std::size_t kCircumcenterMemoEntries = 1 << 15;  // about 20 MB per thread

std::unordered_map<CircumcenterKey, ExactPoint, CircumcenterKeyHash>& circumcenter_memo() {
  thread_local std::unordered_map<CircumcenterKey, ExactPoint, CircumcenterKeyHash> memo;
  return memo;
}

}  // namespace

ExactPoint Kernel::weighted_circumcenter(const Simplex& sigma) const {
  ExactPoint z;
  if (evaluation_ != Evaluation::Filtered) return combine(sites_, sigma, exact_barycentric(sites_, sigma, nullptr));
  const int n = sites_.dimension();
  const bool memo = sites_.mode() == ArithmeticMode::DoubleInput && !sites_.weighted() && sigma.size() <= 4 && n <= 3;
  CircumcenterKey key;
  if (memo) {
    key.count = sigma.size();
    key.dimension = n;
    for (int i = 0; i < sigma.size(); ++i)
      for (int a = 0; a < n; ++a) key.coordinates[static_cast<std::size_t>(i * 3 + a)] = sites_.approx(sigma[i], a);
    const auto it = circumcenter_memo().find(key);
    if (it != circumcenter_memo().end()) return it->second;
  }
  if (!integer_circumcenter(sites_, sigma, z)) z = combine(sites_, sigma, exact_barycentric(sites_, sigma, nullptr));
  if (memo) {
    auto& cache = circumcenter_memo();
    if (cache.size() >= kCircumcenterMemoEntries) cache.clear();
    cache.emplace(key, z);
  }
  return z;
}

Rational Kernel::power(SiteId q, const ExactPoint& x) const {
  Rational value = -sites_.exact_weight(q);
  for (int a = 0; a < sites_.dimension(); ++a) {
    const Rational d = x[a] - sites_.exact(q, a);
    value += d * d;
  }
  return value;
}

Rational Kernel::circumcenter_power(const Simplex& sigma) const {
  return power(sigma[0], weighted_circumcenter(sigma));
}

namespace {

// Unweighted squared circumradius R² = numerator / denominator (denominator > 0 for a non-flat
// simplex) in closed form, with u_j = p̃_j − p̃_0:
//   edge         R² = ‖u₁‖² / 4
//   triangle     R² = ‖u₁‖² ‖u₂‖² ‖u₁ − u₂‖² / 4‖u₁ × u₂‖²     (R²: 4·area² = (u₁ × u₂)²)
//   tetrahedron  R² = ‖N‖² / 4D²,  D = u₁·(u₂×u₃),  N = ‖u₁‖² u₂×u₃ + ‖u₂‖² u₃×u₁ + ‖u₃‖² u₁×u₂
// (the tetrahedron's circumcentre is p̃₀ + N/2D). On a sliver these lose ~u/sin of the flatness
// where the Gram form (D = det G is the squared volume) loses its square: the intervals stay
// narrow enough that the exact stage is rare. Returns false outside these cases.
template <class FT, class Reader>
bool closed_form_squared_radius(const Reader& read, const Simplex& sigma, int n, FT& numerator, FT& denominator) {
  const int k = sigma.dimension();
  if (k < 1 || k > n || n > 3 || (k == 3 && n != 3)) return false;
  std::array<std::array<FT, 3>, 3> u;
  for (int j = 0; j < k; ++j)
    for (int a = 0; a < 3; ++a)
      u[j][a] = a < n ? FT(read.coordinate(sigma[j + 1], a) - read.coordinate(sigma[0], a)) : FT(0);
  auto dot = [](const std::array<FT, 3>& x, const std::array<FT, 3>& y) -> FT {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  auto cross = [](const std::array<FT, 3>& x, const std::array<FT, 3>& y) -> std::array<FT, 3> {
    return std::array<FT, 3>{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
  };
  if (k == 1) {
    numerator = dot(u[0], u[0]);
    denominator = FT(4);
    return true;
  }
  if (k == 2) {
    std::array<FT, 3> d;
    for (int a = 0; a < 3; ++a) d[a] = u[0][a] - u[1][a];
    const std::array<FT, 3> c = cross(u[0], u[1]);
    numerator = dot(u[0], u[0]) * dot(u[1], u[1]) * dot(d, d);
    denominator = FT(4) * dot(c, c);
    return true;
  }
  const std::array<FT, 3> x = cross(u[1], u[2]), y = cross(u[2], u[0]), z = cross(u[0], u[1]);
  const FT volume = dot(u[0], x);
  const FT a2 = dot(u[0], u[0]), b2 = dot(u[1], u[1]), c2 = dot(u[2], u[2]);
  std::array<FT, 3> N;
  for (int a = 0; a < 3; ++a) N[a] = a2 * x[a] + b2 * y[a] + c2 * z[a];
  numerator = dot(N, N);
  denominator = FT(4) * volume * volume;
  return true;
}

}  // namespace

Interval Kernel::circumcenter_power_interval(const Simplex& sigma) const {
  RoundingGuard rounding;
  const IntervalReader read{sites_};
  const Interval w0 = read.weight(sigma[0]);
  if (sigma.dimension() == 0) return -w0;
  Interval numerator, denominator;
  if (!sites_.weighted() && closed_form_squared_radius(read, sigma, sites_.dimension(), numerator, denominator))
    return denominator.inf() > 0 ? numerator / denominator : Interval::largest();
  GramSystem<Interval> system;
  system.set_edges(read, sigma, sites_.dimension());
  std::array<Interval, kMax> rhs;
  for (int j = 0; j < system.k; ++j) rhs[j] = system.gram[j][j] + w0 - read.weight(sigma[j + 1]);
  system.solve(rhs);
  if (!(system.det.inf() > 0)) return Interval::largest();  // D not certified positive: no bound
  Interval sum(0);
  for (int j = 0; j < system.k; ++j) sum += system.numerators[j] * rhs[j];
  return sum / (Interval(4) * system.det) - w0;
}

CGAL::Comparison_result Kernel::compare_circumcenter_power(const Simplex& a, const Interval& a_power,
                                                           const Simplex& b, const Interval& b_power,
                                                           bool* exact_used) const {
  if (exact_used) *exact_used = false;
  if (evaluation_ == Evaluation::Filtered) {
    if (a_power.sup() < b_power.inf()) return CGAL::SMALLER;
    if (a_power.inf() > b_power.sup()) return CGAL::LARGER;
  }
  if (exact_used) *exact_used = true;
  int c = 0;
  const ExactReader read{sites_};
  Rational na, da, nb, db;
  if (!sites_.weighted() && closed_form_squared_radius(read, a, sites_.dimension(), na, da) &&
      closed_form_squared_radius(read, b, sites_.dimension(), nb, db)) {
    if (sgn(da) <= 0 || sgn(db) <= 0) throw std::invalid_argument("compare_circumcenter_power: a flat simplex");
    c = cmp(na * db, nb * da);  // no division: R²(a) − R²(b) has the sign of na·db − nb·da
  } else {
    c = cmp(circumcenter_power(a), circumcenter_power(b));
  }
  return c < 0 ? CGAL::SMALLER : (c > 0 ? CGAL::LARGER : CGAL::EQUAL);
}

namespace {

// The closest point of conv A lies in rel int of an affinely independent T ⊂ A: the first T, by
// increasing size and then subset mask, for which `optimal_point(T)` gives a point (nullopt:
// not this T). Both closest-point searches below share this order, so they report one face.
template <class OptimalPoint>
Driver first_optimal_face(const Kernel& kernel, const std::vector<SiteId>& sites, const char* what,
                          OptimalPoint&& optimal_point) {
  const std::size_t m = sites.size();
  if (m == 0) throw std::invalid_argument(std::string(what) + ": empty set");
  if (m > 16) throw std::invalid_argument(std::string(what) + ": more than 16 sites");
  const int n = kernel.sites().dimension();
  for (int size = 1; size <= std::min<int>(static_cast<int>(m), n + 1); ++size) {
    for (std::uint32_t mask = 1; mask < (1u << m); ++mask) {
      if (__builtin_popcount(mask) != size) continue;
      std::vector<SiteId> members;
      for (std::size_t i = 0; i < m; ++i)
        if (mask & (1u << i)) members.push_back(sites[i]);
      const Simplex tau(members);
      if (size > 1 && kernel.is_flat(tau)) continue;
      if (std::optional<ExactPoint> y = optimal_point(tau)) return Driver{tau, std::move(*y)};
    }
  }
  throw std::logic_error(std::string(what) + ": no face satisfies the optimality conditions");
}

}  // namespace

Driver Kernel::closest_point_of_hull(const std::vector<SiteId>& hull_sites,
                                     const ExactPoint& x) const {
  const int n = sites_.dimension();
  // y, the projection of x onto aff T, is the closest point iff it lies in rel int T and
  // ⟨x − y, s − y⟩ ≤ 0 for every other site s (KKT).
  return first_optimal_face(*this, hull_sites, "closest_point_of_hull", [&](const Simplex& tau) -> std::optional<ExactPoint> {
    const std::vector<Rational> lambda = exact_barycentric(sites_, tau, &x);
    for (const Rational& l : lambda)
      if (l <= 0) return std::nullopt;
    ExactPoint y = combine(sites_, tau, lambda);
    for (SiteId s : hull_sites) {
      if (tau.contains(s)) continue;
      Rational dot(0);
      for (int a = 0; a < n; ++a) dot += (x[a] - y[a]) * (sites_.exact(s, a) - y[a]);
      if (dot > 0) return std::nullopt;
    }
    return y;
  });
}

Driver Kernel::driver_of_voronoi_face(const std::vector<SiteId>& equidistant) const {
  // the same conditions for any x on the face, as site predicates (power_kernel.h)
  return first_optimal_face(*this, equidistant, "driver_of_voronoi_face", [&](const Simplex& tau) -> std::optional<ExactPoint> {
    if (!circumcenter_barycentric_signs(tau).all_positive()) return std::nullopt;
    for (SiteId s : equidistant)
      if (!tau.contains(s) && side_of_orthogonal_sphere(tau, s) == CGAL::ON_UNBOUNDED_SIDE) return std::nullopt;
    return tau.size() == 1 ? sites_.exact_point(tau[0]) : weighted_circumcenter(tau);
  });
}

Driver Kernel::driver_given_closest_sites(const std::vector<SiteId>& closest_sites, const ExactPoint& x) const {
  return evaluation_ == Evaluation::Filtered ? driver_of_voronoi_face(closest_sites) : closest_point_of_hull(closest_sites, x);
}

std::vector<SiteId> Kernel::sites_staying_on_flow(const Simplex& driver_face,
                                                  const std::vector<SiteId>& equidistant) const {
  std::vector<SiteId> staying;
  for (SiteId s : equidistant)
    if (driver_face.contains(s) || side_of_orthogonal_sphere(driver_face, s) == CGAL::ON_BOUNDARY)
      staying.push_back(s);
  std::sort(staying.begin(), staying.end());
  return staying;
}

Driver Kernel::driver(const Simplex& sigma) const {
  // d(σ) is the closest point of σ to z(σ) (Prop. 2.1 and DESIGN.md).
  return closest_point_of_hull(sigma.vertices(), weighted_circumcenter(sigma));
}

GeneralizedGradient Kernel::generalized_gradient(const ExactPoint& x) const {
  const int n = sites_.dimension();
  if (static_cast<int>(x.size()) != n)
    throw std::invalid_argument("generalized_gradient: point of the wrong dimension");
  if (sites_.empty()) throw std::invalid_argument("generalized_gradient: no sites");
  // Filter: interval powers; only sites whose lower bound reaches the smallest upper bound can
  // be minimisers; those are compared exactly.
  std::vector<SiteId> candidates;
  {
    RoundingGuard rounding;
    std::vector<Interval> x_interval;
    for (const Rational& c : x) x_interval.push_back(from_rational<Interval>(c));
    std::vector<Interval> powers(sites_.size());
    double best_upper = std::numeric_limits<double>::infinity();
    for (std::uint32_t i = 0; i < sites_.size(); ++i) {
      Interval value = -sites_.interval_weight(SiteId(i));
      for (int a = 0; a < n; ++a) {
        const Interval d = x_interval[a] - sites_.interval(SiteId(i), a);
        value += d * d;
      }
      powers[i] = value;
      best_upper = std::min(best_upper, value.sup());
    }
    for (std::uint32_t i = 0; i < sites_.size(); ++i)
      if (!(powers[i].inf() > best_upper)) candidates.push_back(SiteId(i));
  }
  stats_.evaluations += 1;
  if (candidates.size() > 1) stats_.failures += 1;
  GeneralizedGradient result;
  bool first = true;
  for (SiteId q : candidates) {
    const Rational value = power(q, x);
    if (first || value < result.h) {
      result.h = value;
      result.closest_sites.assign(1, q);
      first = false;
    } else if (value == result.h) {
      result.closest_sites.push_back(q);
    }
  }
  const int count = static_cast<int>(result.closest_sites.size());
  result.affinely_independent =
      count <= n + 1 && (count == 1 || !is_flat(Simplex(result.closest_sites)));
  result.voronoi_face_dimension = n + 1 - count;
  const Driver d = driver_given_closest_sites(result.closest_sites, x);
  result.driver_face = d.face;
  result.driver = d.point;
  result.vector.resize(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) result.vector[a] = 2 * (x[a] - d.point[a]);
  return result;
}

}  // namespace flowcert
