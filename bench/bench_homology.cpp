// bench_homology: topology of a ≥1e6-simplex complex (a fine triangulated torus, and a
// tetrahedralised solid torus), against GUDHI doing the bare minimum in the same process.
//
//   bench_homology [N]    torus grid N×N (default 500: 1.5e6 simplices); solid torus ring of 60N cubes
//
// Measured: FlowCert's closure (SimplicialComplex::from_facets) + summarize() (Euler
// characteristic, components, Betti numbers over Z/2 and Z/3, surface tests). Baseline: GUDHI's
// Simplex_tree built from the same facets (insert_simplex_and_subfaces), and that plus one
// persistent cohomology pass over Z/2. Prints times, ratios and peak memory (getrusage).
#include "bench/bench_filter.h"
#include "flowcert/algorithms/topology/topology_summary.h"

#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace flowcert::topology;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

VertexId id(int v) { return VertexId(static_cast<std::uint32_t>(v)); }

std::vector<std::vector<VertexId>> torus_facets(int n) {
  std::vector<std::vector<VertexId>> facets;
  auto v = [&](int i, int j) { return id((i % n) * n + (j % n)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      facets.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      facets.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
    }
  return facets;
}

// A ring of n unit cubes, 2×2 cross-section vertices, Freudenthal-triangulated (6 tets each).
std::vector<std::vector<VertexId>> solid_torus_facets(int n) {
  std::vector<std::vector<VertexId>> facets;
  auto v = [&](int i, int y, int z) { return id(((i % n) * 2 + y) * 2 + z); };
  for (int i = 0; i < n; ++i) {
    std::array<int, 3> axes{0, 1, 2};
    do {
      std::array<int, 3> c{0, 0, 0};
      std::vector<VertexId> tet{v(i, 0, 0)};
      for (int a : axes) {
        c[static_cast<std::size_t>(a)] = 1;
        tet.push_back(v(i + c[0], c[1], c[2]));
      }
      facets.push_back(tet);
    } while (std::next_permutation(axes.begin(), axes.end()));
  }
  return facets;
}

long peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;  // Linux: kilobytes
}

using Tree = Gudhi::Simplex_tree<Gudhi::Simplex_tree_options_fast_persistence>;

struct Baseline {
  double tree_seconds, cohomology_seconds;
  std::size_t simplices;
  int betti_top;
};

Baseline gudhi_baseline(std::size_t vertex_count, const std::vector<std::vector<VertexId>>& facets) {
  Baseline b{};
  const auto start = Clock::now();
  Tree tree;
  std::vector<int> vertices;
  for (std::size_t v = 0; v < vertex_count; ++v) tree.insert_simplex(std::vector<int>{static_cast<int>(v)}, 0.0f);
  for (const auto& facet : facets) {
    vertices.clear();
    for (VertexId v : facet) vertices.push_back(static_cast<int>(v.value()));
    tree.insert_simplex_and_subfaces(vertices, 0.0f);
  }
  b.tree_seconds = seconds_since(start);
  b.simplices = tree.num_simplices();
  const auto cohomology_start = Clock::now();
  Gudhi::persistent_cohomology::Persistent_cohomology<Tree, Gudhi::persistent_cohomology::Field_Zp> pcoh(tree, true);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology(0);
  b.betti_top = pcoh.betti_number(tree.dimension());
  b.cohomology_seconds = seconds_since(cohomology_start);
  return b;
}

bool run(const std::string& name, std::size_t vertex_count, const std::vector<std::vector<VertexId>>& facets,
         const std::vector<int>& expected_z2, const std::vector<int>& expected_z3) {
  const auto start = Clock::now();
  const SimplicialComplex complex = SimplicialComplex::from_facets(vertex_count, facets);
  const double build_seconds = seconds_since(start);
  const auto summary_start = Clock::now();
  const TopologySummary s = summarize(complex);
  const double summary_seconds = seconds_since(summary_start);
  const double total = build_seconds + summary_seconds;
  const long rss_after_flowcert = peak_rss_mib();
  // Breakdown of summarize(), re-run piece by piece.
  const auto betti_start = Clock::now();
  betti_numbers(complex, {2, 3});
  const double betti_seconds = seconds_since(betti_start);
  double surface_seconds = 0;
  if (complex.dimension() == 2) {
    const auto surface_start = Clock::now();
    surface_topology(complex);
    surface_seconds = seconds_since(surface_start);
  }

  const Baseline b = gudhi_baseline(vertex_count, facets);
  const bool correct = s.betti_over(2) == expected_z2 && s.betti_over(3) == expected_z3 && b.simplices == complex.size();
  std::printf("%s: %zu simplices (f = ", name.c_str(), complex.size());
  for (std::size_t k = 0; k < s.f_vector.size(); ++k) std::printf("%s%zu", k ? ", " : "", s.f_vector[k]);
  std::printf("), chi %lld, Betti Z/2 (", s.euler_characteristic);
  for (std::size_t k = 0; k < s.betti_over(2).size(); ++k) std::printf("%s%d", k ? "," : "", s.betti_over(2)[k]);
  std::printf(")%s\n", correct ? "" : "  ** WRONG **");
  std::printf("  flowcert: build %.2f s + summarize (Z/2, Z/3, surface) %.2f s = %.2f s\n", build_seconds,
              summary_seconds, total);
  std::printf("    of which Betti numbers Z/2 + Z/3 (GUDHI tree + 2 passes) %.2f s, surface tests %.2f s\n",
              betti_seconds, surface_seconds);
  std::printf("  baseline: GUDHI Simplex_tree construction %.2f s; + one Z/2 cohomology pass %.2f s = %.2f s\n",
              b.tree_seconds, b.cohomology_seconds, b.tree_seconds + b.cohomology_seconds);
  std::printf("  ratio: flowcert / tree construction = %.2f;  flowcert / (tree + one cohomology) = %.2f\n",
              total / b.tree_seconds, total / (b.tree_seconds + b.cohomology_seconds));
  std::printf("  peak RSS: %ld MiB after flowcert, %ld MiB after the baseline\n", rss_after_flowcert, peak_rss_mib());
  return correct;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 500;
  if (n < 3) {
    std::fprintf(stderr, "usage: bench_homology [N >= 3]\n");
    return 2;
  }
  bool ok = run("torus " + std::to_string(n) + "x" + std::to_string(n), static_cast<std::size_t>(n) * n,
                torus_facets(n), {1, 2, 1}, {1, 2, 1});
  const int ring = 60 * n;
  ok = run("solid torus, ring of " + std::to_string(ring) + " cubes", static_cast<std::size_t>(4 * ring),
           solid_torus_facets(ring), {1, 1, 0, 0}, {1, 1, 0, 0}) && ok;
  flowcert::bench::print_filter_stats("homology (combinatorial, no geometric signs)", flowcert::FilterStats{});
  return ok ? 0 : 1;
}
