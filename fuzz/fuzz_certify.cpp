// The ε certificate (`flowcert certify`: certify_epsilon, certify_delta; thesis Sec. 1.6,
// ε(P) = max_{x∈Σ} d(x, P)/f(x)) on small samples of the built-in surfaces: 2-12 points at
// parameters decoded from the input, on or (by a decoded offset) near Σ, with a small box budget
// so that an input costs about a millisecond. Whatever the budget, every certified bound is a
// bound, so on any input this aborts unless:
//  - 0 ≤ lower ≤ upper, and upper < ∞ when the branch and bound completed within its budget;
//  - the certified intervals of P and of P in reverse order overlap (ε(P) does not depend on the
//    order), and so do those of P and of P with a point repeated;
//  - adding a point q can only lower ε: lower(P ∪ {q}) ≤ upper(P);
//  - a spot check at a decoded point x = X(u) of Σ (MPFI): d(x, P) ≤ upper(P)·f(x), i.e. the
//    certified lower end of d(x, P) is at most upper(P) times the upper end of f(x);
//  - certify_delta: delta_lower ≥ 0, and 0 when two points coincide; offset_upper ≥ 0, and
//    > 0 when a point was pushed off Σ (decided exactly by the implicit equation).
#include "flowcert/kernel/certified/interval.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/surface.h"
#include "fuzz/byte_reader.h"
#include "fuzz/surface_points.h"
#include "fuzz/fuzz_check.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

using namespace flowcert;
using namespace flowcert::surfaces;

namespace {

CertifyOptions small_budget() {
  CertifyOptions options;
  options.relative_gap = 0.25;
  options.max_boxes = 200;
  return options;
}

void fail(const char* what, const Surface& surface, const std::vector<SamplePoint>& points) {
  std::cerr << "fuzz_certify: " << what << " on " << surface.spec() << ", " << points.size() << " points:\n";
  std::cerr.precision(17);
  for (const SamplePoint& p : points) std::cerr << "  " << p[0] << " " << p[1] << " " << p[2] << "\n";
}

#define CERTIFY_CHECK(condition, surface, points, what) \
  do {                                                  \
    if (!(condition)) fail(what, surface, points);      \
    FUZZ_CHECK(condition, what);                        \
  } while (false)

bool overlap(const EpsilonBounds& a, const EpsilonBounds& b) { return a.lower <= b.upper && b.lower <= a.upper; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const Surface& surface = fuzz::surface_from(in.byte());
  const int count = in.in_range(2, 12);
  std::vector<SamplePoint> points;
  bool pushed_off = false;
  for (int k = 0; k < count; ++k) {
    SamplePoint p = fuzz::surface_point(surface, in);
    if (fuzz::push_off(surface, in, p)) {
      // moved, but along Σ on a flat side (the stadium) it stays on Σ: decided exactly
      std::vector<Rational> x;
      for (int i = 0; i < surface.dimension(); ++i) x.emplace_back(p[static_cast<std::size_t>(i)]);
      pushed_off = pushed_off || surface.implicit(x) != 0;
    }
    points.push_back(p);
  }
  const EpsilonBounds e = certify_epsilon(surface, points, small_budget());
  if (!(e.lower >= 0 && e.lower <= e.upper && (std::isfinite(e.upper) || !e.complete)))
    std::cerr << "fuzz_certify: lower " << e.lower << ", upper " << e.upper << ", boxes " << e.boxes << (e.complete ? "" : " (budget out)") << "\n";
  CERTIFY_CHECK(e.lower >= 0 && e.lower <= e.upper && (std::isfinite(e.upper) || !e.complete), surface, points,
                "0 ≤ lower ≤ upper, finite unless the box budget ran out");

  std::vector<SamplePoint> reversed(points.rbegin(), points.rend());
  CERTIFY_CHECK(overlap(e, certify_epsilon(surface, reversed, small_budget())), surface, points,
                "ε(P) does not depend on the order of P: the certified intervals overlap");
  std::vector<SamplePoint> repeated = points;
  repeated.push_back(points[in.byte() % points.size()]);
  CERTIFY_CHECK(overlap(e, certify_epsilon(surface, repeated, small_budget())), surface, points,
                "a repeated point does not change ε(P): the certified intervals overlap");
  std::vector<SamplePoint> more = points;
  more.push_back(fuzz::surface_point(surface, in));
  const EpsilonBounds with_more = certify_epsilon(surface, more, small_budget());
  CERTIFY_CHECK(with_more.lower <= e.upper, surface, points, "adding a point cannot raise ε: lower(P ∪ {q}) ≤ upper(P)");

  // A spot check: x = X(u) at decoded parameters, d(x, P) ≤ ε(P)·f(x) ≤ upper·f(x).
  {
    int patch = 0;
    std::array<double, 2> u{};
    fuzz::surface_point(surface, in, &patch, &u);
    const std::vector<Ival> x = surface.point(patch, {Ival(Rational(u[0])), Ival(Rational(u[1]))});
    const Ival f = surface.feature_size_over(ParamBox{patch, u, u});
    std::optional<Rational> nearest;  // min over p of the certified lower end of ‖x − p‖
    for (const SamplePoint& p : points) {
      Ival squared;
      for (int i = 0; i < surface.dimension(); ++i) {
        const Ival d = x[static_cast<std::size_t>(i)] - Ival(Rational(p[static_cast<std::size_t>(i)]));
        squared = squared + d * d;
      }
      const Rational distance = sqrt(squared).lower();
      if (!nearest || distance < *nearest) nearest = distance;
    }
    if (std::isfinite(e.upper))
      CERTIFY_CHECK(*nearest <= Rational(e.upper) * f.upper(), surface, points, "d(x, P) ≤ upper·f(x) at every x on Σ");
  }

  const SampleBounds d = certify_delta(surface, repeated);
  CERTIFY_CHECK(d.delta_lower == 0 && d.duplicates >= 1, surface, repeated, "a repeated point: δ(P) = 0, a duplicate counted");
  const SampleBounds s = certify_delta(surface, points);
  CERTIFY_CHECK(s.delta_lower >= 0 && s.offset_upper >= 0, surface, points, "δ lower ≥ 0, offset upper ≥ 0");
  if (pushed_off) CERTIFY_CHECK(s.offset_upper > 0, surface, points, "a point off Σ has a positive certified offset");
  return 0;
}
