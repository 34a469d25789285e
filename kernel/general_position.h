// The thesis's general-position assumptions, by name. A degeneracy report names the one it
// violates; documents print its thesis number ("1.3", "2.2", "2.17").
#pragma once

#include <string>

namespace flowcert {

enum class Assumption {
  VoronoiGeneralPosition,         ///< Assumption 1.3: every Voronoi face has the expected dimension
  CriticalGeneralPosition,        ///< Assumption 2.2: a critical point lies in rel int of its simplex and face
  StableManifoldGeneralPosition,  ///< Assumption 2.17: stable manifolds meet Voronoi faces transversally
  /// No assumption: a computation stopped at its work limit, so its result is incomplete (an event
  /// reported beside the degeneracies, printed "limit").
  WorkLimitReached,
};

/// The thesis number: "1.3", "2.2" or "2.17" ("limit" for WorkLimitReached).
inline std::string to_string(Assumption assumption) {
  switch (assumption) {
    case Assumption::VoronoiGeneralPosition: return "1.3";
    case Assumption::CriticalGeneralPosition: return "2.2";
    case Assumption::StableManifoldGeneralPosition: return "2.17";
    case Assumption::WorkLimitReached: return "limit";
  }
  return "?";
}

}  // namespace flowcert
