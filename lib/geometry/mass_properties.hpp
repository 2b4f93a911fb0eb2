// ridgedem/geometry/mass_properties.hpp — exact volume, centroid and inertia of a convex polyhedron.
// Divergence theorem via a tetrahedral fan about an interior reference point; each tetrahedron's volume,
// first and second moments are integrated in closed form (e.g. Tonon 2004, J. Math. Stat. 1, 8–11), so the
// results are exact up to round-off. Unit density; multiply by the density for mass quantities.
#pragma once
#include "core/types.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

struct MassProperties {
  double volume = 0.0;                    ///< [m^3]
  Vec3 centroid = Vec3::Zero();           ///< [m]
  Mat3 inertia = Mat3::Zero();            ///< inertia tensor about the centroid per unit density [m^5]
  Vec3 principal_moments = Vec3::Zero();  ///< ascending eigenvalues of `inertia` [m^5]
  Mat3 principal_axes = Mat3::Identity(); ///< columns are the principal axes (right-handed, det = +1)
};

MassProperties mass_properties(const ConvexPolyhedron& p);

/// Volume only (cheaper).
double volume(const ConvexPolyhedron& p);

/// The body-frame form used by the particle state: the polyhedron moved so its centroid is at the origin
/// and its principal axes are the coordinate axes, plus the pose that maps it back to where it was.
struct PrincipalForm {
  ConvexPolyhedron body;  ///< shape in its principal frame
  Pose pose;              ///< world = pose.x + R(pose.q) * body
  MassProperties mass;    ///< of the body shape (centroid 0, diagonal inertia)
};
PrincipalForm principal_form(const ConvexPolyhedron& world_shape);

}  // namespace ridgedem::geometry
