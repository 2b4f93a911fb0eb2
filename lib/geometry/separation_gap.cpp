// ridgedem/geometry/separation_gap.cpp — see separation_gap.hpp.
#include "geometry/separation_gap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridgedem::geometry {

double support_gap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& n) {
  double hi_a = -std::numeric_limits<double>::infinity(), lo_b = std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.num_vertices(); ++i) hi_a = std::max(hi_a, n.dot(a.vertex(i)));
  for (int i = 0; i < b.num_vertices(); ++i) lo_b = std::min(lo_b, n.dot(b.vertex(i)));
  return lo_b - hi_a;
}

double box_gap(const Aabb& box_a, const Aabb& box_b) {
  const Vec3 g = (box_b.lo - box_a.hi).cwiseMax(box_a.lo - box_b.hi);
  return g.maxCoeff();
}

double separation_gap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Aabb& box_a, const Aabb& box_b,
                      int separating_face) {
  double g = box_gap(box_a, box_b);
  const int nfa = a.num_faces();
  if (separating_face >= 0 && separating_face < nfa) {
    g = std::max(g, support_gap(a, b, a.normal(separating_face)));
  } else if (separating_face >= nfa && separating_face - nfa < b.num_faces()) {
    g = std::max(g, support_gap(a, b, -b.normal(separating_face - nfa)));  // B's outward normal points to A
  }
  const Vec3 d = (box_b.lo + box_b.hi) - (box_a.lo + box_a.hi);
  const double len = d.norm();
  if (len > 0.0 && std::isfinite(len)) g = std::max(g, support_gap(a, b, d / len));
  return g;
}

}  // namespace ridgedem::geometry
