// ridgedem/contact/apart_certificate.hpp — when a pair found apart may skip its narrow phase (MODEL.md §4.4).
//
// A pair found apart with a separation gap g > 0 (geometry/separation_gap.hpp: a plane with all of i on one side
// and all of j at least g beyond it) cannot touch while the points of i and j together have moved less than g.
// With the bodies' travel bounds T (body_travel.hpp) the record keeps the threshold
//   apart_until = T_i + T_j + g − margin,
// and while T_i + T_j < apart_until the pair is still apart. Skipping it then is exact: the full narrow phase
// would find V = 0 again, evaluate_pair would reset the record it has already reset (pair_force.hpp) and the pair
// exerts nothing. The narrow phase's hint is the one state an apart evaluation can change that matters later
// (its first cut orders the clipping planes, hence the round-off, of the next contact): once first_cut is −1 an
// apart evaluation leaves it at −1, so only such pairs get a certificate, and a skipped run continues bit for bit.
// margin = 1e-7 (size + |coordinates|) of the pair plus 8 ulps of the sum: far above the narrow phase's on-plane
// tolerance (32 ulps of the same scale, geometry/overlap.hpp) and every rounding of g, of the posed vertices and
// of the sum T_i + T_j, so a pair a full test could find touching (within that tolerance) never skips.
#pragma once
#include <cmath>
#include <limits>

#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::contact {

/// The length scale of the pair for the margin: largest box extent plus largest |coordinate| [m].
inline double pair_scale(const geometry::Aabb& a, const geometry::Aabb& b) {
  const double mag = std::max(std::max(a.lo.cwiseAbs().maxCoeff(), a.hi.cwiseAbs().maxCoeff()),
                              std::max(b.lo.cwiseAbs().maxCoeff(), b.hi.cwiseAbs().maxCoeff()));
  return std::max((a.hi - a.lo).maxCoeff(), (b.hi - b.lo).maxCoeff()) + mag;
}

/// ContactRecord::apart_until for a pair found apart now with gap `gap` [m] at travels t_i, t_j [m]; 0 (no
/// certificate: T_i + T_j >= 0 always) when the gap does not exceed the margin or anything is not finite.
inline double apart_until(double t_i, double t_j, double gap, double scale) {
  const double sum = t_i + t_j;
  const double margin = 1e-7 * scale + 8.0 * std::numeric_limits<double>::epsilon() * (sum + gap);
  const double until = sum + (gap - margin);
  return (gap > margin && std::isfinite(until)) ? until : 0.0;
}

}  // namespace ridgedem::contact
