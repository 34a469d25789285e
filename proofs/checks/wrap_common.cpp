#include "proofs/checks/wrap_common.h"

#include <stdexcept>

namespace flowcert::checks {

std::vector<WrapSimplexId> outer_by_ground_truth(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided,
                                                 std::map<std::string, std::size_t>* classes) {
  if (!sample.surface()) throw std::invalid_argument("outer_by_ground_truth: needs a surface");
  std::vector<WrapSimplexId> outer;
  undecided = 0;
  const auto& points = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (classes) (*classes)[to_string(truth[i].kind)] += 1;
    if (truth[i].kind == CriticalClass::Undecided) ++undecided;
    if (truth[i].kind != CriticalClass::OuterMedial) continue;
    const auto id = flow.find(points[i].simplex);
    if (!id || flow.type(*id) != WrapFlowType::Centred)
      throw std::logic_error("wrap: a critical simplex of h_P is not centred for h_Q");
    outer.push_back(*id);
  }
  return outer;
}

namespace {
std::function<void(WrapRun&)>& doctor() {
  static std::function<void(WrapRun&)> d;
  return d;
}
}  // namespace

void tamper_wrap(std::function<void(WrapRun&)> d) { doctor() = std::move(d); }

WrapRun run_modified_wrap(SampleContext& sample) {
  WrapRun run;
  run.flow = std::make_unique<WrapFlow>(sample.kernel(), sample.complex());
  run.outer = outer_by_ground_truth(sample, *run.flow, run.undecided, &run.classes);
  run.result = wrap_modified(*run.flow, run.outer);
  if (doctor()) doctor()(run);
  run.topology = topology::summarize(kept_complex(*run.flow, run.result, sample.points().size()));
  return run;
}

Hypothesis in_space(SampleContext& sample) {
  const int n = sample.points().dimension();
  return {"Σ ⊂ R³ (Sec. 6.4: the guarantees are proven in three dimensions)", "n = 3", "n = " + std::to_string(n),
          n == 3};
}

Ival relative_distance(const GroundTruth& t) { return t.distance / t.feature_size; }

}  // namespace flowcert::checks
