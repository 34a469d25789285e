// flowcert unstable on 3D files: Outflow's unstable manifolds (algorithms/manifolds/unstable_manifold_3.h).
#pragma once

#include "flowcert/kernel/point_set.h"

#include <string>

namespace flowcert::app {

/// Writes Um(c) for the chosen critical points of unweighted sites in R³ to `out` (.json exact,
/// .ply / .off meshes with unbounded pieces clipped for display, '-' JSON on stdout). Throws
/// InputError on bad usage.
int run_unstable_3(const PointSet& sites, const std::string& file, const std::string& out, long critical_id, int index);

}  // namespace flowcert::app
