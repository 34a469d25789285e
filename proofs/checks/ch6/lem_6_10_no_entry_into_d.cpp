// Lemma 6.10 (thesis.txt lines 7825-7964): "Let P1 be an ε-sample of a surface Σ1 in R³ for
// ε ≤ 0.03. Let D be as defined in Lemma 6.8. Then no flow line of φ_Q1 starting from a simplex in
// Del P1 ∖ D enters the interior of |D|."
//
// Measured exactly and combinatorially on the sample itself (P1 = P) with WrapFlow's precedence
// (≺ follows flow lines of h_Q: a flow line through rel int τ enters rel int σ next iff τ ≺ σ).
// D is built for λ = ε (the value Lemma 6.9 fixes and the proof works with) and for λ = 1/4: a
// cell is in D iff its circumcentre is in S*_λ (certified, `in_outer_reduced_shape`). A simplex
// is in D iff it is a face of a D cell; its relative interior lies in the interior of |D| iff every
// cell containing it is in D and it is not on the hull of P (hull simplices bound conv P; ω, the
// outside of conv P, is not taken as a simplex of Del P1 ∖ D: in Del P1 that region is covered by
// cells reaching the sphere). The flow lines from Del P1 ∖ D reach (reflexively, transitively) the
// simplices `reachable` from the non-D simplices; each interior simplex of |D| reached is a
// violation. A cell whose membership the enclosures leave open is counted out of D as a source and
// out of D for the interior (a violation found is then certain) and makes the verdict at most
// inconclusive. `tamper_lemma_6_10_cells` lets tests doctor D (a constructed counterexample).
#include "flowcert/proofs/checks/wrap_common.h"
#include "flowcert/proofs/checks/testing/doctors.h"

namespace flowcert::checks {

namespace {
std::function<void(const WrapFlow&, std::vector<std::optional<bool>>&)>& cells_doctor() {
  static std::function<void(const WrapFlow&, std::vector<std::optional<bool>>&)> d;
  return d;
}
}  // namespace

void testing::tamper_lemma_6_10_cells(std::function<void(const WrapFlow& flow, std::vector<std::optional<bool>>& in_d)> doctor) {
  cells_doctor() = std::move(doctor);
}

static Verdict run_lemma_6_10(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  push_wrap_hypotheses(v, sample, Rational(3, 100), "0.03");
  v.quantity = "interior simplices of |D| reached by ≺ from simplices not in D (must be 0)";
  v.bound = 0;
  InstanceTally tally(Bound::AtMost);
  // Below the hypotheses only small samples are measured (tests, the quick suite's coarse torus):
  // the work is costly and the verdict is decided.
  if (beyond_measuring_budget(v, sample, 5000)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const WrapFlow flow(sample.kernel(), sample.complex());
  push_flow_hypotheses(v, flow);
  const int n = flow.dimension();
  const Kernel& kernel = sample.kernel();
  // Ground truth of every circumcentre, once.
  std::vector<GroundTruth> centre(flow.size());
  for (std::uint32_t i = flow.first(n); i < flow.size(); ++i)
    centre[i] = sample.truth_at(kernel.weighted_circumcenter(flow.simplex(WrapSimplexId(i))));
  const Rational e = sample.epsilon_rational();
  nlohmann::json per_lambda = nlohmann::json::object();
  for (const auto& entry : std::vector<std::pair<std::string, Rational>>{{"eps", e}, {"1/4", Rational(1, 4)}}) {
    // not a structured binding: the witness lambdas capture them (C++17 forbids that)
    const std::string& name = entry.first;
    const Rational& lambda = entry.second;
    std::vector<std::optional<bool>> in_d(flow.size());
    for (std::uint32_t i = flow.first(n); i < flow.size(); ++i) in_d[i] = in_outer_reduced_shape(centre[i], Ival(lambda));
    if (cells_doctor()) cells_doctor()(flow, in_d);
    // Per simplex: incident cells, and those certainly in D / possibly in D.
    std::vector<std::uint32_t> incident(flow.size(), 0), certain(flow.size(), 0), possible(flow.size(), 0);
    std::size_t undecided_cells = 0, d_cells = 0;
    for (std::uint32_t i = flow.first(n); i < flow.size(); ++i) {
      const Simplex& cell = flow.simplex(WrapSimplexId(i));
      const bool sure = in_d[i] && *in_d[i], maybe = !in_d[i] || *in_d[i];
      if (!in_d[i]) {
        ++undecided_cells;
        tally.record(relative_distance(centre[i]), Ival(lambda), [&, i] {
          return nlohmann::json{{"lambda", name}, {"undecided_cell", site_list(flow.simplex(WrapSimplexId(i)))}};
        });
      }
      if (sure) ++d_cells;
      for (unsigned mask = 1; mask < (1u << cell.size()); ++mask) {
        std::vector<SiteId> f;
        for (int j = 0; j < cell.size(); ++j)
          if (mask & (1u << j)) f.push_back(cell[j]);
        const std::uint32_t id = flow.find(Simplex(f))->value();
        ++incident[id];
        if (sure) ++certain[id];
        if (maybe) ++possible[id];
      }
    }
    // Sources: simplices certainly not in D, or possibly not (a face of no cell certainly in D).
    std::vector<WrapSimplexId> sources;
    for (std::uint32_t i = 0; i < flow.size(); ++i)
      if (certain[i] == 0) sources.emplace_back(i);
    const std::vector<bool> reached = reachable(flow, sources, false, false);
    std::size_t interior = 0, entered = 0;
    for (std::uint32_t i = 0; i < flow.size(); ++i) {
      const WrapSimplexId id(i);
      if (flow.on_hull(id) || incident[i] == 0 || certain[i] != incident[i]) continue;  // not certainly interior
      ++interior;
      const bool ok = !reached[i];
      if (!ok) ++entered;
      if (ok && i % 101 != 0) continue;  // record the holding ones sparsely: the count is what matters
      tally.record_decided(ok, ok ? 0 : 1, [&, id] {
        nlohmann::json w{{"lambda", name}, {"interior_simplex", site_list(flow.simplex(id))},
                         {"type", to_string(flow.type(id))}};
        // One predecessor chain step back to a source, for the witness.
        for (const WrapSimplexId s : sources)
          if (flow.precedes(s, id)) {
            w["preceded_by_non_D_simplex"] = site_list(flow.simplex(s));
            break;
          }
        return w;
      });
    }
    per_lambda[name] = {{"cells_in_D", d_cells}, {"cells_undecided", undecided_cells},
                        {"interior_simplices", interior}, {"interior_simplices_entered", entered},
                        {"simplices_not_in_D", sources.size()}};
  }
  v.measured["per_lambda"] = per_lambda;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_6_10() {
  Check c;
  c.id = "lem-6.10";
  c.reference = "Lemma 6.10";
  c.lines = "7825-7964";
  c.statement = "Σ1 ⊂ R³, ε ≤ 0.03, D as in Lemma 6.8 ⇒ no flow line of φ_Q1 from a simplex of Del P1 ∖ D enters the "
                "interior of |D|";
  c.measures = "D for λ = ε and λ = 1/4 from certified circumcentre positions; exact ≺-reachability from the simplices "
               "not in D must reach no simplex interior to |D|";
  c.run = [c](SampleContext& s) { return run_lemma_6_10(c, s); };
  return c;
}

}  // namespace flowcert::checks
