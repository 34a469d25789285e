// Certified enclosures of the logarithms that flow times are made of (Lemma 2.6: on a linear
// piece of a flow line, Δt = ½ ln s* for the exact ratio s* = ψ₁/ψ₀ ≥ 1).
#pragma once

#include "flowcert/kernel/arithmetic.h"

namespace flowcert {

/// [lower, upper] ∋ ½ ln s for a rational s > 0 (MPFR with directed rounding, 80 bits, rounded
/// outward to doubles).
void half_log_enclosure(const Rational& s, double& lower, double& upper);

}  // namespace flowcert
