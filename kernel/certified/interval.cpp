#include "flowcert/kernel/certified/interval.h"

#include <mpfr.h>

#include <sstream>
#include <utility>

namespace flowcert::certified {

namespace {

thread_local long working_precision = 128;

// A scratch MPFR number at the precision of `x`, so that reading an endpoint is exact.
struct Fr {
  mpfr_t v;
  explicit Fr(mpfr_prec_t p) { mpfr_init2(v, p); }
  ~Fr() { mpfr_clear(v); }
  Fr(const Fr&) = delete;
  Fr& operator=(const Fr&) = delete;
};

Rational endpoint(mpfi_srcptr x, bool left) {
  Fr e(mpfi_get_prec(x));
  if (left)
    mpfi_get_left(e.v, x);
  else
    mpfi_get_right(e.v, x);
  if (!mpfr_number_p(e.v)) throw IntervalDomainError("interval endpoint is not a finite number");
  Rational r;
  mpfr_get_q(r.get_mpq_t(), e.v);
  return r;
}

// Applies an MPFI unary function; the result is inexact (transcendental).
template <class F>
Ival unary(const Ival& x, F f) {
  Ival r;
  f(r.get(), x.get());
  IvalAccess::clear_exact(r);
  if (r.is_nan()) throw IntervalDomainError("interval function returned NaN");
  return r;
}

bool certainly_nonnegative(const Ival& x) {
  return x.exact() ? sgn(*x.exact()) >= 0 : mpfi_is_nonneg(x.get()) != 0;
}

// Integer square root of a non-negative rational when it is a perfect square.
std::optional<Rational> exact_sqrt(const Rational& q) {
  if (sgn(q) < 0) return std::nullopt;
  if (!mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t()))
    return std::nullopt;
  mpz_class n, d;
  mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
  Rational r(n, d);
  r.canonicalize();
  return r;
}

}  // namespace

void Ival::set_precision(long bits) { working_precision = bits; }
long Ival::precision() { return working_precision; }

Ival::Ival() {
  mpfi_init2(value_, working_precision);
  mpfi_set_ui(value_, 0);
  exact_ = Rational(0);
}
Ival::Ival(int value) {
  mpfi_init2(value_, working_precision);
  mpfi_set_si(value_, value);
  exact_ = Rational(value);
}
Ival::Ival(const Rational& value) {
  mpfi_init2(value_, working_precision);
  mpfi_set_q(value_, value.get_mpq_t());
  exact_ = value;
}
Ival::Ival(const Rational& lo, const Rational& hi) {
  if (hi < lo) throw std::invalid_argument("Ival: empty interval");
  mpfi_init2(value_, working_precision);
  mpfi_interv_q(value_, lo.get_mpq_t(), hi.get_mpq_t());
  if (lo == hi) exact_ = lo;
}
Ival::Ival(const Ival& other) : exact_(other.exact_) {
  mpfi_init2(value_, mpfi_get_prec(other.value_));
  mpfi_set(value_, other.value_);
}
Ival::Ival(Ival&& other) noexcept : exact_(std::move(other.exact_)) {
  mpfi_init2(value_, mpfi_get_prec(other.value_));
  mpfi_swap(value_, other.value_);
}
Ival& Ival::operator=(const Ival& other) {
  if (this != &other) {
    mpfi_set_prec(value_, mpfi_get_prec(other.value_));
    mpfi_set(value_, other.value_);
    exact_ = other.exact_;
  }
  return *this;
}
Ival& Ival::operator=(Ival&& other) noexcept {
  mpfi_swap(value_, other.value_);
  exact_ = std::move(other.exact_);
  return *this;
}
Ival::~Ival() { mpfi_clear(value_); }

bool Ival::is_nan() const { return mpfi_nan_p(value_) != 0; }
bool Ival::is_bounded() const { return !is_nan() && mpfi_bounded_p(value_) != 0; }
Rational Ival::lower() const { return exact_ ? *exact_ : endpoint(value_, true); }
Rational Ival::upper() const { return exact_ ? *exact_ : endpoint(value_, false); }
Rational Ival::enclosure_lower() const { return endpoint(value_, true); }
Rational Ival::enclosure_upper() const { return endpoint(value_, false); }
bool Ival::contains(const Rational& q) const {
  return mpfi_is_inside_q(q.get_mpq_t(), value_) != 0;
}

std::string Ival::to_string(int digits) const {
  Fr e(mpfi_get_prec(value_));
  std::ostringstream out;
  char buffer[128];
  mpfi_get_left(e.v, value_);
  mpfr_snprintf(buffer, sizeof buffer, "[%.*RDg, ", digits, e.v);
  out << buffer;
  mpfi_get_right(e.v, value_);
  mpfr_snprintf(buffer, sizeof buffer, "%.*RUg]", digits, e.v);
  out << buffer;
  return out.str();
}

void IvalAccess::set_exact(Ival& x, const Rational& q) {
  mpfi_set_q(x.value_, q.get_mpq_t());
  x.exact_ = q;
}

Ival operator+(const Ival& a, const Ival& b) {
  Ival r;
  if (a.exact_ && b.exact_) {
    IvalAccess::set_exact(r, *a.exact_ + *b.exact_);
    return r;
  }
  mpfi_add(r.value_, a.value_, b.value_);
  r.exact_.reset();
  return r;
}
Ival operator-(const Ival& a, const Ival& b) {
  Ival r;
  if (a.exact_ && b.exact_) {
    IvalAccess::set_exact(r, *a.exact_ - *b.exact_);
    return r;
  }
  mpfi_sub(r.value_, a.value_, b.value_);
  r.exact_.reset();
  return r;
}
Ival operator*(const Ival& a, const Ival& b) {
  Ival r;
  if (a.exact_ && b.exact_) {
    IvalAccess::set_exact(r, *a.exact_ * *b.exact_);
    return r;
  }
  mpfi_mul(r.value_, a.value_, b.value_);
  r.exact_.reset();
  return r;
}
Ival operator/(const Ival& a, const Ival& b) {
  Ival r;
  if (b.exact_ ? sgn(*b.exact_) == 0 : mpfi_has_zero(b.value_) != 0)
    throw IntervalDomainError("division by an interval containing 0");
  if (a.exact_ && b.exact_) {
    IvalAccess::set_exact(r, *a.exact_ / *b.exact_);
    return r;
  }
  mpfi_div(r.value_, a.value_, b.value_);
  r.exact_.reset();
  return r;
}
Ival operator-(const Ival& a) {
  Ival r;
  if (a.exact_) {
    IvalAccess::set_exact(r, -*a.exact_);
    return r;
  }
  mpfi_neg(r.value_, a.value_);
  r.exact_.reset();
  return r;
}

Ival sqr(const Ival& x) {
  Ival r;
  if (x.exact()) {
    IvalAccess::set_exact(r, *x.exact() * *x.exact());
    return r;
  }
  mpfi_sqr(r.get(), x.get());  // sqr, not x*x: [-1,1]^2 = [0,1]
  IvalAccess::clear_exact(r);
  return r;
}

Ival pow(const Ival& x, int n) {
  if (n < 0) throw std::invalid_argument("pow: negative exponent");
  if (n == 0) return Ival(1);
  if (n == 1) return x;
  const Ival half = pow(x, n / 2);
  const Ival even = sqr(half);
  return n % 2 == 0 ? even : even * x;  // x^(2k+1) = (x^k)^2 * x is monotone: no overestimate
}

Ival sqrt(const Ival& x) {
  if (!certainly_nonnegative(x)) throw IntervalDomainError("sqrt of an interval reaching below 0");
  if (x.exact()) {
    if (auto root = exact_sqrt(*x.exact())) return Ival(*root);
  }
  return unary(x, mpfi_sqrt);
}
Ival sin(const Ival& x) { return x.exact() && sgn(*x.exact()) == 0 ? Ival(0) : unary(x, mpfi_sin); }
Ival cos(const Ival& x) { return x.exact() && sgn(*x.exact()) == 0 ? Ival(1) : unary(x, mpfi_cos); }
Ival tan(const Ival& x) { return unary(x, mpfi_tan); }
Ival atan(const Ival& x) { return x.exact() && sgn(*x.exact()) == 0 ? Ival(0) : unary(x, mpfi_atan); }
Ival exp(const Ival& x) { return x.exact() && sgn(*x.exact()) == 0 ? Ival(1) : unary(x, mpfi_exp); }

namespace {
// Containment in [-1, 1], decided on the exact rational endpoints.
void require_unit(const Ival& x, const char* what) {
  if (x.is_nan() || x.lower() < -1 || x.upper() > 1)
    throw IntervalDomainError(std::string(what) + " of an interval leaving [-1, 1]");
}
}  // namespace

Ival asin(const Ival& x) {
  require_unit(x, "asin");
  return x.exact() && sgn(*x.exact()) == 0 ? Ival(0) : unary(x, mpfi_asin);
}
Ival acos(const Ival& x) {
  require_unit(x, "acos");
  return x.exact() && *x.exact() == 1 ? Ival(0) : unary(x, mpfi_acos);
}
Ival log(const Ival& x) {
  if (x.exact() ? sgn(*x.exact()) <= 0 : mpfi_is_strictly_pos(x.get()) == 0)
    throw IntervalDomainError("log of an interval reaching 0 or below");
  return x.exact() && *x.exact() == 1 ? Ival(0) : unary(x, mpfi_log);
}

Ival hull(const Ival& a, const Ival& b) {
  Ival r;
  mpfi_union(r.get(), a.get(), b.get());
  IvalAccess::clear_exact(r);
  if (a.exact() && b.exact() && *a.exact() == *b.exact()) IvalAccess::set_exact(r, *a.exact());
  return r;
}

namespace {
// Lower and upper endpoints of g at a single rational point p, via a point interval.
Ival at_point(const Rational& p, Ival (*g)(const Ival&)) { return g(Ival(p)); }
Ival sinc_point(const Ival& p) { return sgn(*p.exact()) == 0 ? Ival(1) : sin(p) / p; }
Ival asinc_point(const Ival& p) { return sgn(*p.exact()) == 0 ? Ival(1) : asin(p) / p; }
}  // namespace

Ival sinc(const Ival& x) {
  // sin(t)/t is decreasing on [0, pi]: the range over [a, b] is [sinc(b), sinc(a)].
  const Rational lo = x.lower(), hi = x.upper();
  if (sgn(lo) < 0 || hi > 3)  // 3 < pi
    throw IntervalDomainError("sinc argument outside [0, 3]");
  if (lo == hi) return at_point(lo, sinc_point);
  const Ival a = at_point(lo, sinc_point), b = at_point(hi, sinc_point);
  Ival r(b.lower(), a.upper());
  IvalAccess::clear_exact(r);
  return r;
}

Ival asinc(const Ival& y) {
  // asin(t)/t is increasing on [0, 1]: the range over [a, b] is [asinc(a), asinc(b)].
  const Rational lo = y.lower(), hi = y.upper();
  if (sgn(lo) < 0 || hi > 1) throw IntervalDomainError("asinc argument outside [0, 1]");
  if (lo == hi) return at_point(lo, asinc_point);
  const Ival a = at_point(lo, asinc_point), b = at_point(hi, asinc_point);
  Ival r(a.lower(), b.upper());
  IvalAccess::clear_exact(r);
  return r;
}

Ival pi() {
  Ival r;
  mpfi_const_pi(r.get());
  IvalAccess::clear_exact(r);
  return r;
}

Ival degrees(const Rational& d) { return Ival(d) * pi() / Ival(180); }

}  // namespace flowcert::certified
