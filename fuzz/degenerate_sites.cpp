#include "fuzz/degenerate_sites.h"

#include <mpfr.h>

#include <cmath>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace flowcert::fuzz {

Rational fraction(long num, long den) {
  Rational q(num, den);
  q.canonicalize();
  return q;
}

Rational read_fraction(ByteReader& in, int lo, int hi, int max_den) {
  const int num = in.in_range(lo, hi);
  const int den = in.in_range(1, max_den);
  return fraction(num, den);
}

namespace {

Rational power_of(unsigned base, long exponent) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), base, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  return exponent >= 0 ? Rational(p) : Rational(mpz_class(1), p);
}

// 10^e, e in [-300, 300], from one byte.
Rational decimal_magnitude(ByteReader& in) { return power_of(10, static_cast<long>(in.byte()) * 600 / 255 - 300); }

using Coordinates = std::vector<Rational>;

}  // namespace

// Layout: header byte  bit 0 exact mode, bit 1 weighted, bits 2-3 scale class, bits 4-5 offset
// class; then the scale/offset parameter bytes, the site count, and per site an operation byte
// (+ its parameters, + a weight byte when weighted). Coordinates are built exactly, as
// offset + scale·(lattice or circle point); double mode then rounds each to the nearest double.
PointSet decode_sites(ByteReader& in, int dimension, std::size_t max_sites, std::optional<bool> weighted) {
  const std::uint8_t header = in.byte();
  const bool exact = header & 1;
  const bool with_weights = weighted ? *weighted : (header & 2) != 0;
  PointSet sites(dimension, with_weights, exact ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput);

  Rational scale = 1;
  switch ((header >> 2) & 3) {
    case 0: break;
    case 1: scale = decimal_magnitude(in); break;                           // 1e-300 .. 1e300
    case 2: scale = power_of(2, (static_cast<long>(in.byte()) - 128) * 8); break;  // 2^±1024
    case 3: scale = fraction(1, in.in_range(1, 255)); break;               // non-dyadic
  }
  Coordinates offset(static_cast<std::size_t>(dimension), Rational(0));
  switch ((header >> 4) & 3) {
    case 0: break;
    case 1: for (Rational& c : offset) c = in.in_range(-8, 8); break;
    case 2: for (Rational& c : offset) c = power_of(2, 52) * in.in_range(-2, 2); break;  // cancellation
    case 3:
      for (Rational& c : offset) {
        const Rational magnitude = decimal_magnitude(in);
        c = magnitude * in.in_range(-2, 2);
      }
      break;
  }
  const int radius = in.in_range(1, 5);
  const std::size_t count = 1 + in.byte() % max_sites;

  std::vector<Coordinates> points;
  std::vector<Rational> weights;
  auto place = [&](const Coordinates& unit) {  // offset + scale·unit
    Coordinates x(unit.size());
    for (std::size_t a = 0; a < unit.size(); ++a) x[a] = offset[a] + scale * unit[a];
    return x;
  };
  auto earlier = [&]() -> const Coordinates& { return points[in.byte() % points.size()]; };
  auto lattice = [&] {
    Coordinates p(static_cast<std::size_t>(dimension));
    for (Rational& c : p) c = in.in_range(-3, 3);
    return p;
  };

  for (std::size_t attempt = 0; attempt < count && !in.exhausted(); ++attempt) {
    const int op = points.empty() ? in.byte() % 3 : in.byte() % 8;
    Coordinates x;
    switch (op) {
      case 0:
      case 1: x = place(lattice()); break;
      case 2: {  // Pythagorean rational point on the circle / sphere of radius `radius` about 0
        Coordinates p(static_cast<std::size_t>(dimension));
        const Rational u = read_fraction(in, -8, 8, 8);
        if (dimension == 2) {
          const Rational d = 1 + u * u;
          p[0] = (1 - u * u) / d;
          p[1] = 2 * u / d;
        } else {  // inverse stereographic projection of (u, v)
          const Rational v = read_fraction(in, -8, 8, 8);
          const Rational d = 1 + u * u + v * v;
          p[0] = 2 * u / d;
          p[1] = 2 * v / d;
          p[2] = (u * u + v * v - 1) / d;
        }
        for (Rational& c : p) c *= radius;
        x = place(p);
        break;
      }
      case 3: x = earlier(); break;  // repeat (kept only with a different weight)
      case 4: {  // a few ulps away from an earlier point, per coordinate
        x = earlier();
        for (Rational& c : x) {
          const int steps = in.in_range(-2, 2);
          double d = nearest_double(c);
          for (int s = 0; s < (steps < 0 ? -steps : steps); ++s)
            d = std::nextafter(d, steps < 0 ? -HUGE_VAL : HUGE_VAL);
          if (std::isfinite(d)) c = Rational(d);
        }
        break;
      }
      case 5: {  // on the line through two earlier points: p + t(q − p)
        const Coordinates p = earlier(), q = earlier();
        static const Rational kT[] = {Rational(-1), Rational(1, 2), Rational(2), Rational(3), Rational(1, 3),
                                      Rational(-2)};
        const Rational& t = kT[in.byte() % 6];
        x = p;
        for (std::size_t a = 0; a < x.size(); ++a) x[a] += t * (q[a] - p[a]);
        break;
      }
      case 6: {  // on the plane of three earlier points (in 2D: a reflection through a point)
        const Coordinates p = earlier(), q = earlier(), r = earlier();
        const Rational s = read_fraction(in, -2, 2, 2), t = read_fraction(in, -2, 2, 2);
        x = p;
        for (std::size_t a = 0; a < x.size(); ++a)
          x[a] += dimension == 2 ? Rational(2 * (q[a] - p[a])) : Rational(s * (q[a] - p[a]) + t * (r[a] - p[a]));
        break;
      }
      case 7: {  // a lattice point at a very different magnitude
        const Rational m = decimal_magnitude(in);
        x = lattice();
        for (Rational& c : x) c *= m * scale;
        for (std::size_t a = 0; a < x.size(); ++a) x[a] += offset[a];
        break;
      }
    }
    Rational w = 0;
    if (with_weights) {
      const std::uint8_t wb = in.byte();
      switch (wb % 4) {
        case 0: break;
        case 1: w = Rational(in.in_range(-3, 5)) * scale * scale; break;
        case 2: if (!weights.empty()) w = weights[in.byte() % weights.size()]; break;
        case 3: w = Rational(radius * radius) * scale * scale; break;
      }
    }
    if (!exact) {  // the analysed numbers are the doubles nearest to the constructed ones
      bool finite = true;
      for (Rational& c : x) {
        const double d = nearest_double(c);
        finite = finite && std::isfinite(d);
        if (finite) c = Rational(d);
      }
      const double dw = nearest_double(w);
      if (!finite || !std::isfinite(dw)) continue;
      w = Rational(dw);
    }
    points.push_back(x);
    weights.push_back(w);
  }

  std::set<std::pair<Coordinates, Rational>> seen;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!seen.emplace(points[i], with_weights ? weights[i] : Rational(0)).second) continue;
    if (exact) {
      sites.add_exact(points[i], weights[i]);
    } else {
      std::vector<double> d;
      for (const Rational& c : points[i]) d.push_back(c.get_d());  // exact: c is a double
      sites.add_double(d, weights[i].get_d());
    }
  }
  return sites;
}

std::string describe(const PointSet& sites) {
  std::ostringstream out;
  out << sites.size() << " sites, dimension " << sites.dimension() << ", " << to_string(sites.mode())
      << (sites.weighted() ? ", weighted" : "") << "\n";
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    out << "  " << i << ":";
    for (int a = 0; a < sites.dimension(); ++a) out << " " << to_exact_string(sites.exact(SiteId(i), a));
    if (sites.weighted()) out << "  w=" << to_exact_string(sites.exact_weight(SiteId(i)));
    out << "\n";
  }
  return out.str();
}

}  // namespace flowcert::fuzz
