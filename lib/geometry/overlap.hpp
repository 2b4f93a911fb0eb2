// ridgedem/geometry/overlap.hpp — intersection of two posed convex polyhedra (the contact narrow phase).
//
// I = A ∩ B. Returns V = vol(I), its centroid, and the contact area vector S = ∂V/∂x_A (sum of the area
// vectors of the faces of I lying on ∂A; MODEL.md §4.2). S points from A into B; B's is −S.
// Also the rotational derivatives needed for the energy-exact elastic torque (MODEL.md §4.3):
//   ∂V/∂θ_A (about a point p_A) = moment_a + (centroid − p_A) × S,
//   ∂V/∂θ_B (about p_B)        = moment_b + (centroid − p_B) × (−S),
// with moment_a = Σ_{faces f of I on ∂A} A_f (c_f − centroid) × n_f (and moment_b likewise for ∂B).
// Faces of A and B that are coplanar with the same outward normal (floe neighbours' tops and bottoms) lie on
// both boundaries: their area is split half to each body, which keeps V(A,B) = V(B,A), S(A,B) = −S(B,A) and
// equals the central difference of V there.
// Robust for coplanar and touching faces, vertex-on-face, edge-on-edge, identical bodies, containment and
// overlaps down to 1e-12 of a particle volume: never NaN, never throws in the per-step path. Allocation-free.
#pragma once
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

struct Overlap {
  double volume = 0.0;             ///< [m^3]; 0 when separated or touching
  Vec3 centroid = Vec3::Zero();    ///< [m]
  Vec3 area_vector = Vec3::Zero(); ///< S = ∂V/∂x_A [m^2]
  Vec3 moment_a = Vec3::Zero();    ///< [m^3], see header comment
  Vec3 moment_b = Vec3::Zero();    ///< [m^3]
};

/// Per-pair temporal-coherence hint (kept in the contact history, so restarts continue bit for bit): the last
/// separating plane, tested first next time, and the plane of B that was clipped first (the deepest cut when it
/// was chosen), clipped first again while it still cuts. Default-initialised = no hint.
struct OverlapHint {
  std::int16_t separating_face = -1;  ///< face index (A: 0 .. nA−1, B: nA ..) that separated last time, or −1
  std::int8_t first_cut = -1;         ///< B face clipped first last time, or −1
};

/// Computes the overlap of world-posed polyhedra a and b. Returns true if V > 0; otherwise `out` is all zero
/// (separated or touching pairs have V = 0 and S = 0). A vertex within 32 ulps × (pair size + coordinate
/// magnitude) of a plane counts as lying on it, so overlaps thinner than that (~1e-14 of the size near the
/// origin) are reported as touching. With a hint, the stored separating face is tested first and the stored first
/// cut is clipped first; the hint is updated on every call. The hint changes only the order of the clipping
/// planes, hence the result's round-off (to ~1e-15 relative), never whether the pair overlaps.
bool overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, Overlap& out, OverlapHint* hint = nullptr);

/// The same with the bodies' AABBs given, as the contact model keeps them per step (box_a = a.aabb() and
/// box_b = b.aabb() exactly; then the result is bit for bit that of the call above).
bool overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Aabb& box_a, const Aabb& box_b,
             Overlap& out, OverlapHint* hint = nullptr);

}  // namespace ridgedem::geometry
