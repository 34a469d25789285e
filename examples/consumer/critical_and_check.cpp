// FlowCert as a library: the exact critical points of a point file, then one theorem check
// (Theorem 3.3, the separation theorem) on a certified sample of an ellipse.
//   critical_and_check POINTS [EPS]
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/io/point_io.h"
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <iostream>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  using namespace flowcert;
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: critical_and_check POINTS [EPS]\n";
    return 2;
  }
  try {
    const PointReadResult input = read_points(argv[1], PointReadOptions{});
    const CriticalAnalysis analysis = find_critical_points(input.sites);
    std::cout << input.sites.size() << " points in R^" << analysis.dimension << ", critical points by index:";
    for (std::uint64_t count : analysis.critical_counts) std::cout << ' ' << count;
    std::cout << " (Euler sum " << analysis.euler_sum() << ", "
              << (analysis.general_position() ? "general position" : "degenerate") << ")\n";

    const double eps = argc == 3 ? std::stod(argv[2]) : 0.2;
    const checks::Check* separation = checks::find_check("thm-3.3");
    if (!separation) throw std::logic_error("thm-3.3 is not registered");
    std::shared_ptr<const surfaces::Surface> ellipse = surfaces::make_surface("ellipse:a=2,b=1");
    auto sample = checks::SampleContext::sample_surface(ellipse, eps, 0, checks::SampleOptions{});
    const checks::Verdict verdict = separation->run(*sample);
    std::cout << verdict.id << " on " << verdict.sample << ": " << checks::to_string(verdict.status) << '\n';
    return verdict.status == checks::Status::Violated ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
}
