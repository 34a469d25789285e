// A theorem check of the registry (proofs/checks/, `flowcert check`), chosen by the input, on a
// tiny sample of a built-in surface: 4-9 points of a curve of R² at decoded parameters, on or
// pushed off it, with few probes, so that the checks' whole pipeline (Separate, the flow complex,
// Reconstruct, the ground truth, the verdict) runs in about a millisecond. On any input, aborts
// unless:
//  - the check returns a verdict (or refuses the sample with InputError), never another
//    exception, never a crash;
//  - the verdict names the check; holds needs every hypothesis met; hypothesis-unmet needs an
//    unmet premise; degenerate an unmet general-position hypothesis; violated needs every
//    hypothesis met and a witness; holds carries no witness;
//  - measured and bound values are finite; a holding verdict has margin ≥ 0 (the margin is
//    certified and rounded down, proofs/checks/verdict.h);
//  - the verdict's JSON reads back (verdict_from_json, as `flowcert merge` and `report` read
//    it) to the same JSON.
#include "flowcert/io/point_io.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/checks/sample_context.h"
#include "flowcert/proofs/checks/suite.h"
#include "flowcert/proofs/checks/verdict_from_json.h"
#include "fuzz/fuzz_check.h"
#include "fuzz/surface_points.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <set>

using namespace flowcert;

namespace {

struct NoDelete {
  void operator()(const surfaces::Surface*) const {}
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const std::vector<checks::Check>& registry = checks::registry();
  const checks::Check& check = registry[(static_cast<std::size_t>(in.byte()) << 8 | in.byte()) % registry.size()];
  const surfaces::Surface& surface = fuzz::surface_from(in.byte(), /*plane_only=*/true);
  const int count = in.in_range(4, 9);
  PointSet points(2, false, ArithmeticMode::DoubleInput);
  std::set<std::array<double, 3>> seen;
  for (int k = 0; k < count; ++k) {
    surfaces::SamplePoint p = fuzz::surface_point(surface, in);
    fuzz::push_off(surface, in, p);
    if (seen.insert(p).second) points.add_double({p[0], p[1]}, 0.0);
  }
  if (points.size() < 3 || affine_rank(points) < 2) return 0;

  checks::SampleOptions options;
  options.probes = 12;
  options.boundary_probes = 6;
  options.traced_lines = 2;
  options.threads = 1;
  options.seed = in.byte();
  std::vector<checks::Verdict> verdicts;
  try {
    auto sample = checks::SampleContext::from_points("fuzz", points, std::shared_ptr<const surfaces::Surface>(&surface, NoDelete()), options);
    verdicts = checks::run_checks(*sample, {&check});
  } catch (const InputError&) {
    return 0;
  }
  for (const checks::Verdict& v : verdicts) {
    const nlohmann::json j = checks::to_json(v);
    const auto complain = [&](bool ok, const char* what) {
      if (!ok) std::cerr << "fuzz_theorem_check: " << what << "\n" << j.dump(1) << "\n";
      FUZZ_CHECK(ok, what);
    };
    complain(v.id == check.id || v.id.rfind(check.id, 0) == 0, "the verdict names its check");
    bool premise_unmet = false, general_position_unmet = false;
    for (const checks::Hypothesis& h : v.hypotheses)
      if (!h.met) (h.kind == checks::HypothesisKind::Premise ? premise_unmet : general_position_unmet) = true;
    if (v.status == checks::Status::Holds) {
      complain(v.hypotheses_met(), "holds: every hypothesis met");
      complain(v.witness.is_null(), "holds: no witness");
    }
    if (v.status == checks::Status::HypothesisUnmet) complain(premise_unmet, "hypothesis-unmet: a premise is unmet");
    if (v.status == checks::Status::Degenerate) complain(general_position_unmet, "degenerate: a general-position hypothesis unmet");
    if (v.status == checks::Status::Violated) {
      complain(v.hypotheses_met(), "violated: only within the hypotheses");
      complain(!v.witness.is_null(), "violated: a witness");
    }
    if (v.worst) complain(std::isfinite(*v.worst), "a finite measured value");
    if (v.bound) complain(std::isfinite(*v.bound), "a finite bound");
    // (violated may come from a secondary family of instances while the headline margin is
    // positive: lem-3.1's critical points with µ = ∞ beside its probe angles)
    if (const std::optional<double> margin = v.margin())
      if (v.status == checks::Status::Holds) complain(*margin >= 0, "holds: margin ≥ 0");
    nlohmann::json back;
    try {
      back = checks::to_json(checks::verdict_from_json(j, "fuzz"));
    } catch (const InputError& error) {
      std::cerr << "fuzz_theorem_check: " << error.what() << "\n";
      complain(false, "a verdict's JSON reads back");
    }
    complain(back == j, "a verdict's JSON reads back to the same JSON");
  }
  return 0;
}
