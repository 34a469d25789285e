#include "flowcert/proofs/surfaces/surface.h"

#include "flowcert/io/input_error.h"
#include "flowcert/proofs/surfaces/ellipsoid.h"
#include "flowcert/proofs/surfaces/segment_offset.h"
#include "flowcert/proofs/surfaces/torus.h"
#include "flowcert/proofs/surfaces/torus_in_sphere.h"

#include <mpfr.h>

#include <map>

namespace flowcert::surfaces {

namespace {

struct Fr {
  mpfr_t v;
  explicit Fr(mpfr_prec_t p) { mpfr_init2(v, p); }
  ~Fr() { mpfr_clear(v); }
  Fr(const Fr&) = delete;
  Fr& operator=(const Fr&) = delete;
};

// r = [op(left a, left b), op(right a, right b)]: min/max are monotone in both arguments.
Ival combine_endpoints(const Ival& a, const Ival& b, bool take_min) {
  const mpfr_prec_t p = std::max(mpfi_get_prec(a.get()), mpfi_get_prec(b.get()));
  Fr al(p), ar(p), bl(p), br(p), l(p), r(p);
  mpfi_get_left(al.v, a.get());
  mpfi_get_right(ar.v, a.get());
  mpfi_get_left(bl.v, b.get());
  mpfi_get_right(br.v, b.get());
  if (take_min) {
    mpfr_min(l.v, al.v, bl.v, MPFR_RNDD);
    mpfr_min(r.v, ar.v, br.v, MPFR_RNDU);
  } else {
    mpfr_max(l.v, al.v, bl.v, MPFR_RNDD);
    mpfr_max(r.v, ar.v, br.v, MPFR_RNDU);
  }
  Ival out;
  certified::IvalAccess::clear_exact(out);
  mpfi_set_prec(out.get(), p);
  mpfi_interv_fr(out.get(), l.v, r.v);
  return out;
}

}  // namespace

double lower_double(const Ival& x) {
  Fr e(mpfi_get_prec(x.get()));
  mpfi_get_left(e.v, x.get());
  return mpfr_get_d(e.v, MPFR_RNDD);
}
double upper_double(const Ival& x) {
  Fr e(mpfi_get_prec(x.get()));
  mpfi_get_right(e.v, x.get());
  return mpfr_get_d(e.v, MPFR_RNDU);
}
Ival ival(double value) {
  // Exact when the precision holds a double's 53 bits; otherwise rounded outward by MPFI.
  Ival r;
  certified::IvalAccess::clear_exact(r);
  mpfi_set_d(r.get(), value);
  return r;
}

Ival ival(double lo, double hi) {
  if (lo == hi) return ival(lo);
  Ival r;
  certified::IvalAccess::clear_exact(r);
  mpfi_interv_d(r.get(), lo, hi);
  return r;
}

Ival ival_min(const Ival& a, const Ival& b) {
  if (a.exact() && b.exact()) return Ival(std::min(*a.exact(), *b.exact()));
  return combine_endpoints(a, b, true);
}
Ival ival_max(const Ival& a, const Ival& b) {
  if (a.exact() && b.exact()) return Ival(std::max(*a.exact(), *b.exact()));
  return combine_endpoints(a, b, false);
}

Ival norm(const std::vector<Ival>& v) {
  Ival s;
  for (const Ival& c : v) s = s + sqr(c);
  return sqrt(s);
}

std::vector<Rational> midpoint(const std::vector<Ival>& v) {
  std::vector<Rational> z;
  for (const Ival& c : v) {
    if (c.exact()) {
      z.push_back(*c.exact());
      continue;
    }
    Fr e(53);
    mpfi_mid(e.v, c.get());
    z.emplace_back(mpfr_get_d(e.v, MPFR_RNDN));
  }
  return z;
}

Ival distance(const std::vector<Ival>& v, const std::vector<Rational>& z) {
  Ival s;
  for (std::size_t i = 0; i < v.size(); ++i) s = s + sqr(v[i] - Ival(z[i]));
  return sqrt(s);
}

// ---- generic Surface members -------------------------------------------------------------------

std::vector<Ival> Surface::point(const ParamBox& box) const {
  std::vector<Ival> u;
  for (int i = 0; i < parameter_dimension(); ++i)
    u.push_back(ival(box.lo[i], box.hi[i]));
  return point(box.patch, u);
}

CGAL::Oriented_side Surface::side(const std::vector<Rational>& x) const {
  // Filtered: F over an outward-rounded enclosure of x first (points on long flow lines have
  // rationals of thousands of digits, where the exact polynomial is costly); exact only when the
  // enclosure holds 0.
  std::vector<Ad> enclosure;
  for (const Rational& c : x) {
    const Ival e(c);  // keeps c exactly; its MPFR endpoints are short
    enclosure.emplace_back(Ival(e.enclosure_lower(), e.enclosure_upper()));
  }
  try {
    const Ival f = implicit_ad(enclosure).value;
    if (f.is_bounded() && sgn(f.upper()) < 0) return CGAL::ON_NEGATIVE_SIDE;
    if (f.is_bounded() && sgn(f.lower()) > 0) return CGAL::ON_POSITIVE_SIDE;
  } catch (const certified::IntervalDomainError&) {
    // an enclosure the interval evaluation cannot handle: decide exactly
  }
  const int s = sgn(implicit(x));
  return s < 0 ? CGAL::ON_NEGATIVE_SIDE : (s > 0 ? CGAL::ON_POSITIVE_SIDE : CGAL::ON_ORIENTED_BOUNDARY);
}

std::vector<Ival> Surface::normal(const ParamBox& box) const {
  const std::vector<Ival> y = point(box);
  const std::size_t n = y.size();
  std::vector<Ad> x;
  for (std::size_t i = 0; i < n; ++i) x.push_back(Ad::variable(y[i], i, n));
  const Ad F = implicit_ad(x);
  if (!F.has_gradient) throw certified::IntervalDomainError("implicit gradient not enclosed");
  std::vector<Ival> g(n);
  for (std::size_t i = 0; i < n; ++i) g[i] = i < F.gradient.size() ? F.gradient[i] : Ival(0);
  const Ival len = norm(g);
  for (Ival& c : g) c = c / len;
  return g;
}

Ival Surface::area_element(const ParamBox& box) const {
  const int k = parameter_dimension();
  std::vector<Ad> u;
  for (int i = 0; i < k; ++i)
    u.push_back(Ad::variable(ival(box.lo[i], box.hi[i]),
                             static_cast<std::size_t>(i), static_cast<std::size_t>(k)));
  const std::vector<Ad> X = point_ad(box.patch, u);
  auto partial = [&](std::size_t axis, std::size_t var) {
    return var < X[axis].gradient.size() ? X[axis].gradient[var] : Ival(0);
  };
  if (k == 1) return sqrt(sqr(partial(0, 0)) + sqr(partial(1, 0)));
  // ‖X_u × X_v‖
  const Ival cx = partial(1, 0) * partial(2, 1) - partial(2, 0) * partial(1, 1);
  const Ival cy = partial(2, 0) * partial(0, 1) - partial(0, 0) * partial(2, 1);
  const Ival cz = partial(0, 0) * partial(1, 1) - partial(1, 0) * partial(0, 1);
  return sqrt(sqr(cx) + sqr(cy) + sqr(cz));
}

Ival Surface::feature_size_at(const std::vector<Ival>& y) const {
  const std::vector<Rational> z = midpoint(y);
  const Ival fz = medial_distance(z);
  const Rational r = distance(y, z).upper();
  return Ival(std::max<Rational>(Rational(0), fz.lower() - r), fz.upper() + r);
}

Ival Surface::feature_size_over(const ParamBox& box) const {
  const ParamBox centre{box.patch, {box.centre()[0], box.centre()[1]},
                        {box.centre()[0], box.centre()[1]}};
  const std::array<double, 3> c = point_double(box.patch, centre.lo.data());
  std::vector<Rational> z;
  for (int i = 0; i < dimension(); ++i) z.emplace_back(c[static_cast<std::size_t>(i)]);
  const Ival fz = medial_distance(z);
  const Rational r = distance(point(box), z).upper();
  return Ival(std::max<Rational>(Rational(0), fz.lower() - r), fz.upper() + r);
}

double Surface::feature_size_double(int patch, const double* u) const {
  const std::array<double, 3> c = point_double(patch, u);
  std::vector<Rational> z;
  for (int i = 0; i < dimension(); ++i) z.emplace_back(c[static_cast<std::size_t>(i)]);
  const Ival fz = medial_distance(z);
  return 0.5 * lower_double(fz) + 0.5 * upper_double(fz);
}

// ---- specs ---------------------------------------------------------------------------------------

std::optional<std::vector<Rational>> Surface::exact_point_near(int, const double*) const { return std::nullopt; }

std::optional<CGAL::Sign> Surface::medial_sphere_side(const std::vector<Rational>&, const std::vector<Rational>&) const {
  return std::nullopt;
}

std::optional<CGAL::Sign> Surface::medial_radius_excess(const std::vector<Rational>&) const { return std::nullopt; }

std::string known_surfaces() {
  return "torus:R=,r= (R > r > 0); circle:r=; sphere:r=; ellipse:a=,b= (a > b > 0); "
         "spheroid:a=,c= (a ≠ c, axes a,a,c); ellipsoid:a=,b=,c= (a > b > c > 0); "
         "stadium:a=,r= (a, r > 0); capsule:a=,r= (a, r > 0); "
         "torus-in-sphere:R=,r=,Rs= (R > r > 0, Rs > R + r)";
}

std::unique_ptr<Surface> make_surface(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  std::map<std::string, Rational> params;
  if (colon != std::string::npos) {
    std::string rest = spec.substr(colon + 1);
    std::size_t start = 0;
    while (start <= rest.size()) {
      const std::size_t comma = rest.find(',', start);
      const std::string item =
          rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("surface '" + spec + "': expected key=value, got '" + item + "'");
      Rational value;
      std::string error;
      if (!parse_exact_rational(item.substr(eq + 1), value, error))
        throw InputError("surface '" + spec + "': " + item.substr(0, eq) + ": " + error);
      if (!params.emplace(item.substr(0, eq), value).second)
        throw InputError("surface '" + spec + "': parameter " + item.substr(0, eq) + " given twice");
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  auto take = [&](const std::vector<std::string>& keys) {
    std::vector<Rational> values;
    for (const std::string& k : keys) {
      auto it = params.find(k);
      if (it == params.end())
        throw InputError("surface '" + spec + "': missing parameter " + k + " (" + name + " takes " +
                         [&] { std::string s; for (auto& q : keys) s += (s.empty() ? "" : ",") + q; return s; }() + ")");
      values.push_back(it->second);
      params.erase(it);
    }
    if (!params.empty())
      throw InputError("surface '" + spec + "': unknown parameter " + params.begin()->first +
                       " for " + name);
    for (const Rational& v : values)
      if (sgn(v) <= 0) throw InputError("surface '" + spec + "': parameters must be positive");
    return values;
  };
  if (name == "torus") {
    auto v = take({"R", "r"});
    if (v[1] >= v[0]) throw InputError("surface '" + spec + "': torus needs R > r");
    return std::make_unique<Torus>(v[0], v[1]);
  }
  if (name == "stadium" || name == "capsule") {
    auto v = take({"a", "r"});
    return std::make_unique<SegmentOffset>(name == "stadium" ? 2 : 3, v[0], v[1]);
  }
  if (name == "torus-in-sphere") {
    auto v = take({"R", "r", "Rs"});
    if (v[1] >= v[0]) throw InputError("surface '" + spec + "': torus-in-sphere needs R > r");
    if (v[2] <= v[0] + v[1])
      throw InputError("surface '" + spec + "': torus-in-sphere needs Rs > R + r (the sphere must enclose the torus)");
    return std::make_unique<TorusInSphere>(v[0], v[1], v[2]);
  }
  auto canonical = [&](const std::vector<std::string>& keys, const std::vector<Rational>& v) {
    std::string s = name + ":";
    for (std::size_t i = 0; i < keys.size(); ++i)
      s += (i ? "," : "") + keys[i] + "=" + to_exact_string(v[i]);
    return s;
  };
  auto ellipsoid = [&](const std::vector<std::string>& keys, const std::vector<Rational>& v,
                       std::vector<Rational> axes) {
    return std::make_unique<Ellipsoid>(name, canonical(keys, v), std::move(axes));
  };
  if (name == "circle") {
    auto v = take({"r"});
    return ellipsoid({"r"}, v, {v[0], v[0]});
  }
  if (name == "sphere") {
    auto v = take({"r"});
    return ellipsoid({"r"}, v, {v[0], v[0], v[0]});
  }
  if (name == "ellipse") {
    auto v = take({"a", "b"});
    if (v[0] <= v[1]) throw InputError("surface '" + spec + "': ellipse needs a > b (circle:r= for a = b)");
    return ellipsoid({"a", "b"}, v, {v[0], v[1]});
  }
  if (name == "spheroid") {
    auto v = take({"a", "c"});
    if (v[0] == v[1]) throw InputError("surface '" + spec + "': spheroid needs a != c (sphere:r= for a = c)");
    return ellipsoid({"a", "c"}, v, {v[0], v[0], v[1]});
  }
  if (name == "ellipsoid") {
    auto v = take({"a", "b", "c"});
    if (!(v[0] > v[1] && v[1] > v[2]))
      throw InputError("surface '" + spec + "': ellipsoid needs a > b > c (spheroid:a=,c= for two equal axes)");
    return ellipsoid({"a", "b", "c"}, v, {v[0], v[1], v[2]});
  }
  throw InputError("unknown surface '" + name + "' (known: " + known_surfaces() + ")");
}

}  // namespace flowcert::surfaces
