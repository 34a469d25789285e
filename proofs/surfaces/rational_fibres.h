// Exact normal fibres of a surface: rational points y ∈ Σ whose normal direction n(y) is a
// rational vector. Thm 4.19's proof (thesis.txt lines 5607-5613) shows the closest-point map
// ζ: Σ̃ → Σ, x ↦ x̂, is one-to-one and onto; its fibre ζ⁻¹(y) lies on the normal line of Σ at y,
// and with y and n(y) rational that line meets the triangles of Σ̃ in exactly decidable points.
//
// Construction: a rational point (c, s) of the unit circle near the angle α is
//   c = (1 − t²)/(1 + t²), s = 2t/(1 + t²),  t a dyadic rational near tan(α'/2),
// α' the angle reduced to [−π/4, π/4] and the quarter turns applied exactly (so t stays small).
// With two such angles θ, φ:
//   torus:     y = ((R + r cos φ) cos θ, (R + r cos φ) sin θ, r sin φ),
//              n = (cos φ cos θ, cos φ sin θ, sin φ) (unit, since cos² + sin² = 1 exactly);
//   ellipsoid family (sphere, spheroid, ellipsoid with semi-axes a, b, c):
//              u = (cos φ cos θ, cos φ sin θ, sin φ) a rational unit vector, y = (a u₁, b u₂, c u₃),
//              n = (u₁/a, u₂/b, u₃/c) = ∇F(y)/2 (not unit);
//   torus-in-sphere: both parametrisations, the torus's and the sphere Rs·u with n = u.
// The angles run over a deterministic grid (offset from the coordinate planes, so the fibres do
// not all meet the symmetric positions of a sample). Each y satisfies F(y) = 0 exactly.
#pragma once

#include "flowcert/proofs/surfaces/surface.h"

#include <array>
#include <cstddef>
#include <vector>

namespace flowcert::surfaces {

struct ExactFibre {
  std::vector<Rational> y;       ///< a point of Σ, exactly
  std::vector<Rational> normal;  ///< a non-zero normal direction of Σ at y (not necessarily unit)
};

/// About `count` fibres spread over Σ (3D torus, sphere, spheroid, ellipsoid, torus-in-sphere);
/// {} for every other surface (curves, capsule, doctored test surfaces): callers report the
/// fibre measurement as not made, never as holding.
std::vector<ExactFibre> rational_normal_fibres(const Surface& surface, std::size_t count);

/// A rational point (c, s) with c² + s² = 1 exactly, at an angle within about 2⁻¹⁶ of `angle`.
std::array<Rational, 2> rational_unit_circle_point(double angle);

}  // namespace flowcert::surfaces
