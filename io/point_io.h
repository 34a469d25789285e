// Reading point sets: one point per line (whitespace or comma separated, weight as an extra
// last column when weighted, `#` comments; "x y z nx ny nz" lines are points with normals, the
// normals ignored), or OFF files (their vertices).
#pragma once

#include "flowcert/io/input_error.h"
#include "flowcert/kernel/point_set.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace flowcert {

struct PointReadOptions {
  int dimension = 0;  ///< 2 or 3; 0 = take it from the first data line
  bool weighted = false;
  ArithmeticMode mode = ArithmeticMode::DoubleInput;
  bool dedupe = false;  ///< merge duplicate points instead of rejecting them
};

struct PointReadResult {
  PointSet sites;
  std::vector<std::size_t> source_line;  ///< 1-based input line of each site
  std::size_t duplicates_merged = 0;
  std::string format;  ///< "xyz", "xyz+normals" (x y z nx ny nz; normals ignored) or "off"
};

/// The whole content of `path`; throws InputError if it cannot be opened or read.
std::string read_text_file(const std::string& path);

/// Reads `path`; throws InputError on any malformed, non-finite, overflowing or duplicate entry.
PointReadResult read_points(const std::string& path, const PointReadOptions& options);
/// Same, from text already in memory (`name` is used in messages).
PointReadResult parse_points(const std::string& text, const std::string& name,
                             const PointReadOptions& options);

/// Affine dimension of the sites' span (−1 for none), exact.
int affine_rank(const PointSet& sites);

}  // namespace flowcert
