// Decodes fuzzer bytes into small site sets biased toward the degenerate configurations that
// break geometry code: small integer lattices, Pythagorean rational points on a common circle
// or sphere, repeated points, points on a common line or plane, magnitudes from 1e-300 to
// 1e300, and copies perturbed by a few ulps (std::nextafter). Every byte string decodes to a
// set (possibly empty); the layout is in degenerate_sites.cpp.
#pragma once

#include "flowcert/kernel/arithmetic.h"

#include "fuzz/byte_reader.h"
#include "flowcert/kernel/point_set.h"

#include <optional>
#include <string>

namespace flowcert::fuzz {

/// The double nearest to `value`: the kernel's one correctly rounded conversion.
using flowcert::nearest_double;

/// num/den in lowest terms (mpq_class(num, den) does not canonicalise, and GMP compares
/// non-canonical rationals wrongly).
Rational fraction(long num, long den);
/// A fraction read from two bytes, numerator first: num in [lo, hi], den in [1, max_den]. (Two
/// reads in one argument list would be unsequenced: gcc and clang would decode differently.)
Rational read_fraction(ByteReader& in, int lo, int hi, int max_den);

/// A site set decoded from `in`: dimension `dimension`, at most `max_sites` sites. The header
/// byte chooses exact-rational or double-input mode and (unless `weighted` fixes it) weights.
/// Sites that repeat an earlier one exactly (coordinates, and weight when weighted) are dropped,
/// as `parse_points` with dedupe would merge them; in double mode a coordinate that overflows
/// drops its site. Same coordinates with different weights are kept (a hidden site).
PointSet decode_sites(ByteReader& in, int dimension, std::size_t max_sites,
                      std::optional<bool> weighted = std::nullopt);

/// One line per site, exact p/q text (for messages when an invariant fails).
std::string describe(const PointSet& sites);

}  // namespace flowcert::fuzz
