// verification/contact/contact_scene.hpp — small helpers shared by the contact rung's dynamic tests:
// bodies from world-posed polyhedra, a System + ContactModel + Simulation in a few lines, and the closed-form
// restitution of the no-tension linear spring-dashpot (RK4 at 2e5 steps per period, event by interpolation).
#pragma once
#include <cmath>
#include <memory>

#include "contact/contact_model.hpp"
#include "geometry/mass_properties.hpp"
#include "integrate/simulation.hpp"

namespace ridgedem::verify {

/// Adds a body whose world shape is `shape` (density rho [kg/m^3]); returns its id.
inline std::int32_t add_body(integrate::System& sys, const geometry::ConvexPolyhedron& shape, double rho,
                             Motion motion, const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero()) {
  const auto pf = geometry::principal_form(shape);
  const std::int32_t sid = sys.add_shape(pf.body);
  const std::int32_t id =
      sys.state.add(pf.pose.x, pf.pose.q, rho * pf.mass.volume, rho * pf.mass.principal_moments, sid, motion);
  sys.state.v[id] = v;
  sys.state.omega[id] = w;
  return id;
}

/// Box with half extents `h`, rotated by q and centred at c.
inline geometry::ConvexPolyhedron posed_box(const Vec3& h, const Vec3& c, const Quat& q = Quat::Identity()) {
  return geometry::ConvexPolyhedron::box(h).transformed(Pose{c, q});
}

/// Adds a ContactModel on sys's shapes; returns a non-owning pointer (the System owns it).
inline contact::ContactModel* add_contact(integrate::System& sys, const contact::ContactParams& p) {
  auto m = std::make_unique<contact::ContactModel>(*sys.shapes, p);
  auto* raw = m.get();
  sys.terms.push_back(std::move(m));
  return raw;
}

inline integrate::SimulationParams sim_params(double dt) {
  integrate::SimulationParams sp;
  sp.dt = dt;
  sp.rotation_iterations = 3;
  return sp;
}

/// Restitution coefficient of m x'' = -k x - c x' (while k x + c x' > 0), c = 2 zeta sqrt(k m), x(0) = 0:
/// -x'(t_s)/x'(0) at the first t_s > 0 with k x + c x' = 0. Depends on zeta only.
inline double restitution_no_tension(double zeta) {
  const double c = 2.0 * zeta;
  auto acc = [&](double x, double v) { return -x - c * v; };
  double x = 0.0, v = 1.0;
  const double h = 2.0 * M_PI / 2.0e5;
  for (int it = 0; it < 10000000; ++it) {
    const double f0 = x + c * v;
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double f1 = xn + c * vn;
    if (it > 0 && f1 <= 0.0) {
      const double s = f0 / (f0 - f1);
      return -(v + s * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return std::nan("");
}

}  // namespace ridgedem::verify
