// ridgedem/geometry/exact_shift.hpp — a local origin whose subtraction from nearby coordinates is exact.
//
// Internal helper of plane_clip.cpp and overlap.cpp. Working relative to a point near the bodies avoids the
// cancellation of world coordinates far from the origin; rounding that point to a coarse binary grid makes the
// shift itself exact: with 2^e >= mag, the grid spacing g = 2^(e−20) is a multiple of the ulp of every
// coordinate of magnitude <= mag, so x − o is a multiple of ulp(x) no larger than |x|, hence representable.
// The rounding uses the add-and-subtract trick ((p + C) − C with C = 1.5·2^52·g rounds p to a multiple of g in
// round-to-nearest), valid since |p| <= mag << 2^51 g. Cheap: no library calls.
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/types.hpp"

namespace ridgedem::geometry::detail {

/// A grid point near `p` (|p| <= mag, mag = the largest coordinate magnitude involved) such that x − o is exact
/// for every coordinate x with |x| <= mag. Returns the origin for mag = 0 or non-finite / subnormal mag.
inline Vec3 exact_shift_origin(const Vec3& p, double mag) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(mag);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);  // floor(log2 mag) + 1023 for normal mag
  if (!(mag > 0.0) || biased > 2000 || biased < 64) return Vec3::Zero();
  // g = 2^(floor(log2 mag) + 1 − 20);  C = 1.5 · 2^52 · g
  const double C = std::bit_cast<double>(static_cast<std::uint64_t>(biased + 1 - 20 + 52) << 52) * 1.5;
  Vec3 o;
  for (int i = 0; i < 3; ++i) {
    const double t = p[i] + C;  // IEEE semantics (no -ffast-math): (p + C) − C is not folded to p
    o[i] = t - C;
  }
  return o;
}

}  // namespace ridgedem::geometry::detail
