// Shared by the Chapter 6 check tests (test_wrap_surfaces.cpp, test_wrap_chapter6_checks.cpp):
// sample options without the Chapter 3 probes, and running one registry check with a log line.
#pragma once

#include "flowcert/proofs/checks/check.h"

#include <catch2/catch.hpp>

#include <iostream>
#include <string>

namespace flowcert::test {

inline checks::SampleOptions wrap_options() {
  checks::SampleOptions o;
  o.probes = 0;
  o.boundary_probes = 0;
  o.traced_lines = 0;
  o.seed = 3;
  return o;
}

inline checks::Verdict run_wrap_check(const std::string& id, checks::SampleContext& sample) {
  const checks::Check* c = checks::find_check(id);
  REQUIRE(c != nullptr);
  checks::Verdict v = c->run(sample);
  std::cout << "[wrap] " << id << " on " << sample.label() << ": " << to_string(v.status) << " (" << v.detail << ")"
            << (v.worst ? " worst " + std::to_string(*v.worst) : "") << "\n";
  return v;
}

}  // namespace flowcert::test
