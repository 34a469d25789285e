// The exact rational a decimal printed by FlowCert denotes (tests comparing printed bounds with
// the values they round).
#pragma once

#include "flowcert/kernel/arithmetic.h"

#include <catch2/catch.hpp>

#include <string>

namespace flowcert::testing {

inline Rational exact_value_of(const std::string& text) {
  Rational q;
  std::string error;
  INFO(text);
  REQUIRE(parse_exact_rational(text, q, error));
  return q;
}

}  // namespace flowcert::testing
