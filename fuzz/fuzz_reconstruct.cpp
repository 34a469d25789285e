// Algorithm Reconstruct (thesis Fig. 4.1) and the medial-axis core (Ch. 5) as `flowcert
// reconstruct` and `flowcert core` run them (apps/complex_run.h: Separate, then the selection),
// on small degenerate unweighted site sets in R² (≤ 9 sites) or R³ (≤ 7), chosen by the first
// byte with the command and the output format. On any input, aborts unless:
//  - the command returns, or refuses with InputError (Separate inconclusive, a sample the
//    sampling diagnosis calls noisy, ...) — never another exception, never a crash;
//  - the result has dimension ≤ n − 1 (Σ̃ and the core are curves in R², surfaces in R³);
//  - the Betti numbers the command reports are those of the complex it returns;
//  - the complex, written as the command writes it (.json, .off or .ply), reads back through
//    FlowCert's reader to the same simplices and the same Betti numbers (complex_round_trip.h);
//    so does Reconstruct's cl S̃ in R².
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/apps/complex_run.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/point_io.h"
#include "fuzz/complex_round_trip.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"

#include <iostream>

using namespace flowcert;

namespace {

std::vector<int> reported_betti(const nlohmann::json& summary, bool core) {
  const nlohmann::json& b = core ? summary.at("betti") : summary.at("surface").at("betti");
  return b.get<std::vector<int>>();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const std::uint8_t choice = in.byte();
  const int n = choice & 1 ? 3 : 2;
  const bool core = choice & 2;
  const bool force = choice & 4;
  const std::uint8_t format = static_cast<std::uint8_t>(choice >> 3);
  const PointSet sites = fuzz::decode_sites(in, n, n == 2 ? 9 : 7, /*weighted=*/false);
  if (sites.size() < static_cast<std::size_t>(n + 1) || affine_rank(sites) < n) return 0;

  checks::SampleOptions options = app::construction_options();
  options.threads = 1;
  app::ComplexRun run;
  try {
    auto sample = app::make_sample("fuzz", sites, nullptr, options);
    app::SeparateOptions separate;
    separate.force = force;
    const fuzz::QuietErrors quiet;
    run = core ? app::core_sample(*sample, "fuzz", std::nullopt, separate) : app::reconstruct_sample(*sample, "fuzz", separate);
  } catch (const InputError& error) {
    FUZZ_CHECK(std::string(error.what()).find("fuzz") != std::string::npos, "a refusal names its input");
    return 0;
  }
  const char* what = core ? "the core" : "Σ̃";
  if (run.complex.dimension() > n - 1) std::cerr << "fuzz_reconstruct: " << what << " of dimension " << run.complex.dimension() << "\n" << fuzz::describe(sites);
  FUZZ_CHECK(run.complex.dimension() <= n - 1, "Σ̃ and the core have dimension at most n − 1");
  const topology::TopologySummary topology = topology::summarize(run.complex, {2});
  const std::vector<int> reported = reported_betti(run.summary, core);
  if (reported != topology.betti_over(2)) std::cerr << "fuzz_reconstruct: reported " << run.summary.dump() << "\n" << fuzz::describe(sites);
  FUZZ_CHECK(reported == topology.betti_over(2), "the reported Betti numbers are those of the complex returned");
  fuzz::check_round_trip(run.complex, format, what, fuzz::describe(sites));
  if (n == 2 && !core) {
    FUZZ_CHECK(run.volume.dimension() <= 2, "S̃ is a 2-complex");
    fuzz::check_round_trip(run.volume, static_cast<std::uint8_t>(format + 1), "cl S̃", fuzz::describe(sites));
  }
  return 0;
}
