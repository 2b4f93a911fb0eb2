// ridgedem/contact/body_travel.cpp — see body_travel.hpp.
#include "contact/body_travel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridgedem::contact {

namespace {
double vertex_radius(const geometry::ConvexPolyhedron& body) {
  double r2 = 0.0;
  for (int v = 0; v < body.num_vertices(); ++v) r2 = std::max(r2, body.vertex(v).squaredNorm());
  return std::sqrt(r2);
}
}  // namespace

bool BodyTravel::update(const ParticleState& s, const geometry::PosedShapes& shapes, const ParticleOwners* owners) {
  const std::size_t n = s.size();
  bool restart = x_.size() != n;
  if (!restart) {
    constexpr double kEps = std::numeric_limits<double>::epsilon();
    // 1.0 where a body's shape index changed (its radius and the certificates of its pairs are void).
    const double changed = max_owned(owners, n, 256, 0.0, [&](std::size_t k) {
      if (s.shape[k] != shape_[k]) return 1.0;
      const Quat dq = s.q[k] * q_[k].conjugate();
      const double d = (s.x[k] - x_[k]).norm() + 2.0 * r_[k] * dq.vec().norm();
      t_[k] += d * (1.0 + 1e-9) + 16.0 * kEps * (r_[k] + t_[k]);
      x_[k] = s.x[k];
      q_[k] = s.q[k];
      return 0.0;
    });
    restart = changed > 0.0;
  }
  if (!restart) return false;
  x_ = s.x;
  q_ = s.q;
  shape_ = s.shape;
  r_.resize(n);
  t_.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) r_[k] = vertex_radius(shapes.body[static_cast<std::size_t>(s.shape[k])]);
  return true;
}

}  // namespace ridgedem::contact
