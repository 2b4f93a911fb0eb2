// needs: overlap integrate
// Rung `contact` — a block on an incline: Coulomb stick and slip.
//
// Claim (Coulomb friction; MODEL.md §4.3 tangential spring with cap mu f_n): a block resting on a fixed
// incline of angle theta under gravity g sticks when tan theta < mu and otherwise slides with the constant
// acceleration a = g (sin theta - mu cos theta) (rigid-body statics/dynamics, e.g. Meriam & Kraige, Dynamics,
// §3/4). The normal contact is damped (zeta_c = 0.5) so the normal bounce dies within ~0.05 s.
// Stick (theta = 20 deg, mu = 0.5): after 0.6 s the block has moved along the slope by less than 20x the
// static tangential-spring deflection m g sin theta / k_t (the spring oscillates undamped about it; 20x is
// far below the ~0.2 m a slipping block would travel) and by less than 0.1 mm.
// Slip (theta = 35 deg, mu = 0.5): the mean acceleration along the slope between t = 0.2 s and 0.6 s matches
// a to 1 % (the normal force carries the residual bounce and the overlap-centroid lever tilts the block
// slightly; both are < 0.5 % effects at dt = 1e-4 s).
#include <catch2/catch.hpp>
#include <cstdio>

#include "contact_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
struct Track {
  double s_end, v1, v2, t1, t2, static_deflection;
};

Track run_incline(double theta, double mu) {
  integrate::System sys;
  const double g = 9.81;
  sys.environment.gravity = Vec3(0, 0, -g);
  const Quat R(Eigen::AngleAxisd(theta, Vec3::UnitY()));  // downhill s = R e_x, normal n = R e_z
  const Vec3 n = R * Vec3::UnitZ(), sdir = R * Vec3::UnitX();
  const Vec3 h(0.2, 0.2, 0.1);
  // Block of 0.4 x 0.4 x 0.2 m resting on the incline (overlap of 0.01 mm to start in contact).
  const auto b = add_body(sys, posed_box(h, (h.z() - 1e-5) * n, R), 930.0, Motion::free);
  add_body(sys, posed_box(Vec3(3, 1, 0.2), -0.2 * n, R), 930.0, Motion::fixed);
  contact::ContactParams p;
  p.k_v = 1e8;
  p.a_ref = 0.16;
  p.damping_ratio = 0.5;
  p.friction = mu;
  p.tangential_ratio = 0.5;
  p.skin = 0.005;
  add_contact(sys, p);
  integrate::Simulation sim(std::move(sys), sim_params(1e-4));
  const Vec3 x0 = sim.system().state.x[b];
  Track tr{};
  const double m = sim.system().state.mass[b];
  tr.static_deflection = m * g * std::sin(theta) / (0.5 * p.k_v * 0.16 * 0.16 / p.a_ref);
  tr.t1 = 0.2;
  tr.t2 = 0.6;
  while (sim.time() < tr.t2 - 1e-9) {
    sim.step();
    if (std::abs(sim.time() - tr.t1) < 0.5e-4) tr.v1 = sim.velocity(b).dot(sdir);
  }
  tr.v2 = sim.velocity(b).dot(sdir);
  tr.s_end = (sim.system().state.x[b] - x0).dot(sdir);
  return tr;
}
}  // namespace

TEST_CASE("block on an incline sticks below the friction angle", "[contact][friction]") {
  const auto tr = run_incline(20.0 * M_PI / 180, 0.5);
  std::printf("contact incline stick: displacement %.3e m (static spring deflection %.3e m)\n", tr.s_end,
              tr.static_deflection);
  CHECK(std::abs(tr.s_end) < 20 * tr.static_deflection);
  CHECK(std::abs(tr.s_end) < 1e-4);
}

TEST_CASE("block on an incline slides with a = g (sin - mu cos) above it", "[contact][friction]") {
  const double theta = 35.0 * M_PI / 180, mu = 0.5;
  const auto tr = run_incline(theta, mu);
  const double a = (tr.v2 - tr.v1) / (tr.t2 - tr.t1);
  const double a_ref = 9.81 * (std::sin(theta) - mu * std::cos(theta));
  std::printf("contact incline slip: a = %.5f m/s^2, reference %.5f (rel. error %.2e)\n", a, a_ref,
              std::abs(a - a_ref) / a_ref);
  CHECK(std::abs(a - a_ref) < 0.01 * a_ref);
}
