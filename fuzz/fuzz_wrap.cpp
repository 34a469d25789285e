// Wrap (thesis Ch. 6: original, Fig. 6.2, and modified, Fig. 6.5) as `flowcert wrap` runs it
// (apps/complex_run.h), on small degenerate unweighted site sets in R² (≤ 9 sites) or R³ (≤ 7),
// with or without the simulated minimum at infinity (a few sphere points), chosen by the first
// byte with the output format. On any input, aborts unless:
//  - the command returns, or refuses with InputError (modified Wrap's outer set undecided) —
//    never another exception, never a crash;
//  - every vertex of the mesh is a point of P (the sphere points are never written);
//  - without the simulated sphere, every simplex of the mesh is a simplex of Del P (I is a
//    subcomplex of the Delaunay complex; in R³ the mesh is I's boundary triangles);
//  - the Betti numbers reported for the mesh are those of the mesh returned, and it reads back
//    through FlowCert's reader, written as .json, .off or .ply, with them (complex_round_trip.h).
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/apps/complex_run.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/point_io.h"
#include "fuzz/complex_round_trip.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"

#include <iostream>
#include <map>

using namespace flowcert;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const std::uint8_t choice = in.byte();
  const int n = choice & 1 ? 3 : 2;
  app::WrapRunOptions options;
  options.original = choice & 2;
  options.simulate_infinity = choice & 4;
  const std::uint8_t format = static_cast<std::uint8_t>(choice >> 3);
  options.sphere_points = static_cast<std::size_t>(n == 2 ? in.in_range(4, 24) : in.in_range(4, 40));
  const PointSet sites = fuzz::decode_sites(in, n, n == 2 ? 9 : 7, /*weighted=*/false);
  if (sites.size() < static_cast<std::size_t>(n + 1) || affine_rank(sites) < n) return 0;

  checks::SampleOptions sample_options = app::construction_options();
  sample_options.threads = 1;
  app::ComplexRun run;
  try {
    auto sample = app::make_sample("fuzz", sites, nullptr, sample_options);
    const fuzz::QuietErrors quiet;
    run = app::wrap_sample(*sample, "fuzz", options);
  } catch (const InputError& error) {
    FUZZ_CHECK(std::string(error.what()).find("fuzz") != std::string::npos, "a refusal names its input");
    return 0;
  }
  const topology::SimplicialComplex& mesh = run.complex;
  std::map<ExactPoint, SiteId> site_at;
  for (std::uint32_t i = 0; i < sites.size(); ++i) site_at.emplace(sites.exact_point(SiteId(i)), SiteId(i));
  const DelaunayComplex delaunay(sites);
  for (int d = 0; d <= mesh.dimension(); ++d)
    for (std::size_t i = 0; i < mesh.count(d); ++i) {
      std::vector<SiteId> members;
      for (topology::VertexId v : mesh.simplex(d, i)) {
        const auto it = site_at.find(mesh.position(v));
        if (it == site_at.end()) std::cerr << "fuzz_wrap: a mesh vertex is no site\n" << fuzz::describe(sites);
        FUZZ_CHECK(it != site_at.end(), "every vertex of Wrap's mesh is a point of P");
        members.push_back(it->second);
      }
      if (options.simulate_infinity) continue;
      std::sort(members.begin(), members.end());
      const bool delaunay_simplex = d == 0 || delaunay.link(members).has_value();
      if (!delaunay_simplex) std::cerr << "fuzz_wrap: a " << d << "-simplex of the mesh is not in Del P\n" << fuzz::describe(sites);
      FUZZ_CHECK(delaunay_simplex, "without the simulated sphere, Wrap's mesh is a subcomplex of Del P");
    }
  const topology::TopologySummary topology = topology::summarize(mesh, {2});
  const std::vector<int> reported = run.summary.at("output_mesh").at("betti").at("Z/2").get<std::vector<int>>();
  if (reported != topology.betti_over(2)) std::cerr << "fuzz_wrap: reported " << run.summary.dump() << "\n" << fuzz::describe(sites);
  FUZZ_CHECK(reported == topology.betti_over(2), "the reported Betti numbers are those of the mesh returned");
  fuzz::check_round_trip(mesh, format, "Wrap's mesh", fuzz::describe(sites));
  return 0;
}
