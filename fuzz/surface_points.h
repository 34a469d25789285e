// Points of the built-in analytic surfaces decoded from fuzzer bytes (fuzz_certify,
// fuzz_theorem_check): a patch and two parameters per point, then an optional push off Σ.
#pragma once

#include "flowcert/proofs/surfaces/surface.h"
#include "flowcert/proofs/surfaces/sample_index.h"
#include "fuzz/byte_reader.h"

#include <array>
#include <memory>
#include <vector>

namespace flowcert::fuzz {

/// One of a few fixed surfaces of R² and R³ (built once).
inline const surfaces::Surface& surface_from(std::uint8_t byte, bool plane_only = false) {
  static const std::vector<std::unique_ptr<surfaces::Surface>> made = [] {
    std::vector<std::unique_ptr<surfaces::Surface>> out;
    for (const char* spec : {"circle:r=1", "ellipse:a=2,b=1", "stadium:a=1,r=1/2", "sphere:r=1", "torus:R=2,r=1",
                             "ellipsoid:a=3,b=2,c=1"})
      out.push_back(surfaces::make_surface(spec));
    return out;
  }();
  return *made[byte % (plane_only ? 3 : made.size())];
}

/// X(u) as doubles at parameters decoded from the input (one byte for the patch, one per
/// parameter, spread over the patch's domain); the patch and u when asked for.
inline surfaces::SamplePoint surface_point(const surfaces::Surface& surface, ByteReader& in, int* patch_out = nullptr,
                                           std::array<double, 2>* u_out = nullptr) {
  const std::vector<surfaces::ParamBox> domain = surface.parameter_domain();
  const surfaces::ParamBox& box = domain[in.byte() % domain.size()];
  std::array<double, 2> u{};
  for (std::size_t i = 0; i < 2; ++i) u[i] = box.lo[i] + (in.byte() / 255.0) * (box.hi[i] - box.lo[i]);
  if (patch_out) *patch_out = box.patch;
  if (u_out) *u_out = u;
  return surface.point_double(box.patch, u.data());
}

/// `point` pushed along one axis by a decoded offset: none, a few ulps (1e-15) or hundredths.
/// Returns whether it moved.
inline bool push_off(const surfaces::Surface& surface, ByteReader& in, surfaces::SamplePoint& point) {
  const int offset = in.in_range(-3, 3);
  if (offset == 0) return false;
  const std::size_t axis = in.byte() % static_cast<std::size_t>(surface.dimension());
  const double before = point[axis];
  point[axis] += offset * (in.byte() & 1 ? 1e-2 : 1e-15);
  return point[axis] != before;
}

}  // namespace flowcert::fuzz
