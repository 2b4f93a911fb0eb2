// Rung `buoyancy` — dynamic stability: a tall narrow block capsizes, a flat one rights itself.
//
// Claim: with buoyancy and drag, a free floating box whose metacentric height is negative upright
// (GM = d/2 + B²/(12 d) − h/2 < 0; here B = 0.4 h: GM = −0.021 m) capsizes from a 2° heel and comes to rest on
// its side (where GM = +0.21 m), while a flat box (B = 3 h: GM = +0.77 m) released at 20° returns upright.
// References: the metacentric criterion (as in test_righting.cpp) for which attitude is stable; the dynamics only
// decide that the stable attitude is reached. Tolerance: over the last 10 s of 120 s the tilt stays within 3° of
// the stable attitude. Quadratic drag (face-integrated, hydro/drag.hpp) decays the roll only like 1/t, so some
// residual roll remains (see the WARN output); it would fail by O(1) if the buoyancy torque had the wrong sign
// or rotation were not damped (no damping: the flat box keeps rolling ±20°).
#include <catch2/catch.hpp>
#include <cmath>

#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::integrate;

namespace {

constexpr double kRhoW = 1000.0, kRhoI = 930.0;

struct Outcome {
  double tilt_min = 1e9, tilt_max = -1e9;  ///< over the last 10 s: angle body z axis – vertical [rad]
  Vec3 omega = Vec3::Zero();               ///< final angular velocity [rad/s]
};

/// Runs a box L x B x H heeled by theta0 about x for t_end and records its attitude over the last 10 s.
Outcome roll(double L, double B, double H, double theta0, double t_end) {
  System sys;
  sys.environment.water.enabled = true;
  sys.environment.water.rho_w = kRhoW;
  sys.environment.water.drag_coefficient = 1.0;
  const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3(L / 2, B / 2, H / 2)));
  const double m = kRhoI * L * B * H;
  const Vec3 I = m / 12 * Vec3(B * B + H * H, L * L + H * H, L * L + B * B);
  const double d = kRhoI / kRhoW * H;
  sys.state.add(Vec3(0, 0, H / 2 - d), Quat(Eigen::AngleAxisd(theta0, Vec3::UnitX())), m, I, shape, Motion::free);
  SimulationParams p;
  p.dt = 0.005;
  Simulation sim(std::move(sys), p);
  Outcome o;
  while (sim.time() < t_end) {
    sim.step();
    if (sim.time() < t_end - 10.0) continue;
    const Vec3 up = sim.system().state.q[0] * Vec3::UnitZ();
    const double tilt = std::acos(std::min(1.0, std::abs(up.z())));
    o.tilt_min = std::min(o.tilt_min, tilt);
    o.tilt_max = std::max(o.tilt_max, tilt);
  }
  o.omega = sim.angular_velocity(0);
  return o;
}

}  // namespace

TEST_CASE("a tall narrow block capsizes onto its side", "[buoyancy][capsize]") {
  const double H = 1.0, B = 0.4, d = kRhoI / kRhoW * H;
  REQUIRE(d / 2 + B * B / (12 * d) - H / 2 < 0);  // unstable upright
  const Outcome o = roll(2.0, B, H, 2.0 * M_PI / 180, 120.0);
  WARN("tilt over the last 10 s: " << o.tilt_min * 180 / M_PI << " .. " << o.tilt_max * 180 / M_PI
                                   << " deg; final omega " << o.omega.transpose());
  REQUIRE(o.tilt_min > M_PI / 2 - 3.0 * M_PI / 180);
}

TEST_CASE("a flat block rights itself", "[buoyancy][capsize]") {
  const double H = 1.0, B = 3.0, d = kRhoI / kRhoW * H;
  REQUIRE(d / 2 + B * B / (12 * d) - H / 2 > 0.5);
  const Outcome o = roll(2.0, B, H, 20.0 * M_PI / 180, 120.0);
  WARN("tilt over the last 10 s: " << o.tilt_min * 180 / M_PI << " .. " << o.tilt_max * 180 / M_PI
                                   << " deg; final omega " << o.omega.transpose());
  REQUIRE(o.tilt_max < 3.0 * M_PI / 180);
}
