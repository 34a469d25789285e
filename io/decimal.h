// Decimal text for numbers FlowCert writes (issue [hostile]): coordinates that read back to the
// same double, and certified bounds rounded outward so that a printed bound is still a bound.
#pragma once

#include "flowcert/kernel/arithmetic.h"

#include <string>

namespace flowcert {

/// The shortest decimal that reads back (round to nearest) to exactly `x` ("0.1", "1e-300",
/// "-2.5"); "nan", "inf", "-inf" for non-finite values.
std::string shortest_decimal(double x);

enum class Rounding { Down, Up };

/// The exact value of `q` rounded to `significant` significant decimal digits towards −∞ (Down)
/// or +∞ (Up), in %g style ("0.0804232", "1.5e-07"); exact values print without rounding noise.
std::string rounded_decimal(const Rational& q, int significant, Rounding direction);
/// The same for the exact value of a double (a certified bound stored as a double).
std::string rounded_decimal(double x, int significant, Rounding direction);

/// A certified lower / upper bound for humans: 6 significant digits, rounded outward.
inline std::string lower_bound_text(double x) { return rounded_decimal(x, 6, Rounding::Down); }
inline std::string upper_bound_text(double x) { return rounded_decimal(x, 6, Rounding::Up); }

}  // namespace flowcert
