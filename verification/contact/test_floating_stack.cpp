// needs: overlap integrate
// Rung `contact` — a stack of floating blocks comes to rest and stays there (contact + buoyancy + drag), and
// the twist mode of stacked congruent faces under load.
//
// Claim 1: three 1 m x 1 m x 0.2 m ice blocks (rho_i = 930 kg/m^3) stacked in still water (rho_w = 1000) and
// released with 2 mm gaps between them settle to the hydrostatic equilibrium of the whole stack: Archimedes
// gives the submerged volume 3 rho_i V_b / rho_w, i.e. the stack's bottom at z_b = -3 (rho_i/rho_w) 0.2 m =
// -0.558 m (the contact overlaps, ~1e-4 m, shift it by < 0.5 mm). Contact damping zeta_c = 0.3 kills the
// relative bouncing within ~0.1 s; the common heave (period ~1.5 s) is damped by the quadratic drag only, so
// after 20 s (tolerances from the drag decay A(t) ~ A0/(1 + t/13 s), A0 ~ 6 mm, with a factor 2 margin):
// |z_b - z_b,eq| < 3 mm, relative vertical speed of neighbours < 1e-4 m/s (they move as one), horizontal
// drift < 0.1 mm and rotation < 1e-6 rad over the last 5 s (a friction/contact-torque error shows as creep),
// kinetic energy < 2 % of its peak. Run with the "centroid" lever (see claim 2 for "exact").
// Claim 2 (a property of the volume potential, found by this rung): with the energy-exact torque, two
// congruent aligned faces pressed by a load P have NEGATIVE twist stiffness. At fixed P the potential energy
// is Pi(phi) = -P^2 A_ref / (2 k_V A(phi)^2) (minimised over the depth), and the overlap area A(phi) of two
// squares twisted by phi is largest at phi = 0, so phi = 0 is a maximum of -Pi... i.e. Pi decreases with
// |phi|: the twist grows. The single-point tangential spring at x_c gives no twisting resistance. The
// centroid lever exerts no twisting moment (phi stays put). Asserted: a 1e-4 rad twist of the middle block
// grows >= 10x in 3 s with "exact", and changes < 1 % with "centroid".
#include <catch2/catch.hpp>
#include <cstdio>

#include "contact_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
constexpr double kH = 0.2, kZbEq = -3 * 0.93 * kH;

integrate::Simulation make_stack(const std::string& torque, double twist, contact::ContactModel** cm) {
  integrate::System sys;
  sys.environment.gravity = Vec3(0, 0, -9.81);
  sys.environment.water.enabled = true;
  for (int k = 0; k < 3; ++k) {
    const Quat q(Eigen::AngleAxisd(k == 1 ? twist : 0.0, Vec3::UnitZ()));
    add_body(sys, posed_box(Vec3(0.5, 0.5, 0.5 * kH), Vec3(0, 0, kZbEq + (k + 0.5) * kH + 0.002 * k), q), 930.0,
             Motion::free);
  }
  contact::ContactParams p;
  p.k_v = 1e7;
  p.a_ref = 1.0;
  p.damping_ratio = 0.3;
  p.friction = 0.6;
  p.skin = 0.005;
  p.torque = torque;
  *cm = add_contact(sys, p);
  return integrate::Simulation(std::move(sys), sim_params(1e-3));
}

double yaw(const Quat& q) { return 2.0 * std::atan2(q.z(), q.w()); }
}  // namespace

TEST_CASE("a stack of floating blocks comes to rest and stays there", "[contact][buoyancy]") {
  contact::ContactModel* cm = nullptr;
  auto sim = make_stack("centroid", 0.0, &cm);
  double ke_peak = 0;
  std::vector<Vec3> x15;
  std::vector<Quat> q15;
  while (sim.time() < 20.0 - 1e-9) {
    sim.step();
    ke_peak = std::max(ke_peak, sim.ledger().kinetic);
    if (std::abs(sim.time() - 15.0) < 0.5e-3) {
      x15 = sim.system().state.x;
      q15 = sim.system().state.q;
    }
  }
  const auto& s = sim.system().state;
  const double zb = s.x[0].z() - 0.5 * kH;
  double drift = 0, rot = 0, vrel = 0;
  for (int k = 0; k < 3; ++k) {
    drift = std::max(drift, (s.x[k] - x15[k]).head<2>().norm());
    rot = std::max(rot, 2 * (s.q[k] * q15[k].conjugate()).vec().norm());
    if (k > 0) vrel = std::max(vrel, std::abs(sim.velocity(k).z() - sim.velocity(k - 1).z()));
  }
  const double ke = sim.ledger().kinetic;
  std::printf("contact floating stack: z_b = %.5f m (equilibrium %.5f), rel. speed %.2e m/s, drift %.2e m, "
              "rotation %.2e rad, KE %.3e J (peak %.3e J)\n", zb, kZbEq, vrel, drift, rot, ke, ke_peak);
  CHECK(std::abs(zb - kZbEq) < 3e-3);
  CHECK(vrel < 1e-4);
  CHECK(drift < 1e-4);
  CHECK(rot < 1e-6);
  CHECK(ke < 0.02 * ke_peak);
  CHECK(cm->carrying_contacts() == 2);
}

TEST_CASE("exact torque: congruent stacked faces under load are unstable in twist", "[contact][buoyancy]") {
  double growth[2];
  int idx = 0;
  for (const char* torque : {"exact", "centroid"}) {
    contact::ContactModel* cm = nullptr;
    auto sim = make_stack(torque, 1e-4, &cm);
    const std::vector<Quat> q0 = sim.system().state.q;  // body frames of a square block are not unique:
    while (sim.time() < 3.0 - 1e-9) sim.step();          // measure the yaw relative to the start
    const auto& s = sim.system().state;
    auto dyaw = [&](int k) { return yaw(s.q[k] * q0[k].conjugate()); };
    growth[idx++] = std::abs(1e-4 + dyaw(1) - 0.5 * (dyaw(0) + dyaw(2))) / 1e-4;
  }
  std::printf("contact twist of stacked faces after 3 s: x%.3g (exact torque), x%.4f (centroid lever)\n",
              growth[0], growth[1]);
  CHECK(growth[0] > 10.0);
  CHECK(std::abs(growth[1] - 1.0) < 0.01);
}
