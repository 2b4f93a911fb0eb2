// ridgedem/geometry/right_prism.hpp — recognise a right prism from a polyhedron's own vertices and faces, and
// give its base polygon in the prism's frame with area and second moments (for closed forms on prisms, e.g. the
// buoyancy of flat ice, MODEL.md §5). Nothing is trusted from how the shape was built: a shape is a right prism
// if it has two faces with opposite normals (base and top), every vertex lies on one of them, the top's
// vertices are the base's moved along the axis (within rel_tol × diameter), and every other face is parallel
// to the axis. A sheared (oblique) prism, a frustum or a 3D Voronoi cell is not one. Set-up only (allocates
// nothing per step; the detection is O(F² + V²)).
#pragma once
#include <array>
#include <optional>

#include "core/types.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

struct RightPrism {
  static constexpr int kMaxBase = ConvexPolyhedron::kMaxVertices / 2;
  Vec3 axis = Vec3::UnitZ();  ///< unit, from the base face towards the top face
  Vec3 e1 = Vec3::UnitX();    ///< unit, ⟂ axis; (e1, e2, axis) is right-handed
  Vec3 e2 = Vec3::UnitY();
  Vec3 centre = Vec3::Zero(); ///< the prism's centroid: base area centroid moved half the length along the axis [m]
  double length = 0.0;        ///< L, distance between base and top planes [m]
  double area = 0.0;          ///< A, base polygon area [m^2]
  double j11 = 0.0, j12 = 0.0, j22 = 0.0;  ///< ∫ u² dA, ∫ u v dA, ∫ v² dA over the base about its centroid [m^4]
  double radius = 0.0;        ///< max |w_k| over the base vertices [m]
  int m = 0;                  ///< number of base vertices
  std::array<Vec2, kMaxBase> base{};  ///< w_k = (u, v) of the base vertices, counter-clockwise about the axis,
                                      ///< relative to the base centroid [m]
};

/// The right-prism form of `p`, or nullopt if `p` is not a right prism within rel_tol (relative to its diameter
/// for positions; absolute for unit normals).
std::optional<RightPrism> right_prism(const ConvexPolyhedron& p, double rel_tol = 1e-10);

}  // namespace ridgedem::geometry
