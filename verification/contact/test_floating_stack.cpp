// needs: overlap integrate
// Rung `contact` — a stack of floating blocks comes to rest and stays there (contact + buoyancy + drag).
//
// Claim: three 1 m x 1 m x 0.2 m ice blocks (rho_i = 930 kg/m^3) stacked in still water (rho_w = 1000) and
// released with 2 mm gaps between them settle to the hydrostatic equilibrium of the whole stack: Archimedes
// for the stack gives the submerged volume 3 rho_i V_b / rho_w, i.e. the bottom of the stack at
// z_b = -3 (rho_i/rho_w) 0.2 m = -0.558 m (the contact overlaps, ~1e-4 m, shift it by less than 0.5 mm).
// Contact damping zeta_c = 0.3 kills the relative bouncing within ~0.1 s; the common heave (period ~1.5 s) is
// damped by the quadratic drag only, so after 30 s we assert (tolerances from the drag decay estimate
// A(t) ~ A0 / (1 + t/13 s), A0 ~ 6 mm, with a factor 2 margin): |z_b - z_b,eq| < 2 mm, relative vertical speed
// between neighbours < 1e-4 m/s (they move as one), no horizontal drift > 0.1 mm or tilt > 1e-3 rad over the
// last 10 s (a friction/contact-torque error shows as creep), and the kinetic energy < 1 % of its peak.
#include <catch2/catch.hpp>
#include <cstdio>

#include "contact_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

TEST_CASE("a stack of floating blocks comes to rest and stays there", "[contact][buoyancy]") {
  integrate::System sys;
  sys.environment.gravity = Vec3(0, 0, -9.81);
  sys.environment.water.enabled = true;
  const double h = 0.2, zb_eq = -3 * 0.93 * h;
  for (int k = 0; k < 3; ++k)
    add_body(sys, posed_box(Vec3(0.5, 0.5, 0.5 * h), Vec3(0, 0, zb_eq + (k + 0.5) * h + 0.002 * k)), 930.0,
             Motion::free);
  contact::ContactParams p;
  p.k_v = 1e7;
  p.a_ref = 1.0;
  p.damping_ratio = 0.3;
  p.friction = 0.6;
  p.skin = 0.005;
  auto* cm = add_contact(sys, p);
  integrate::Simulation sim(std::move(sys), sim_params(1e-3));
  double ke_peak = 0;
  std::vector<Vec3> x20;
  std::vector<Quat> q20;
  while (sim.time() < 30.0 - 1e-9) {
    sim.step();
    ke_peak = std::max(ke_peak, sim.ledger().kinetic);
    if (std::abs(sim.time() - 20.0) < 0.5e-3) {
      x20 = sim.system().state.x;
      q20 = sim.system().state.q;
    }
  }
  const auto& s = sim.system().state;
  const double zb = s.x[0].z() - 0.5 * h;
  double drift = 0, tilt = 0, vrel = 0;
  for (int k = 0; k < 3; ++k) {
    drift = std::max(drift, (s.x[k] - x20[k]).head<2>().norm());
    tilt = std::max(tilt, 2 * (s.q[k] * q20[k].conjugate()).vec().norm());
    if (k > 0) vrel = std::max(vrel, std::abs(sim.velocity(k).z() - sim.velocity(k - 1).z()));
  }
  const double ke = sim.ledger().kinetic;
  std::printf("contact floating stack: z_b = %.5f m (equilibrium %.5f), rel. speed %.2e m/s, drift %.2e m, "
              "tilt %.2e rad, KE %.3e J (peak %.3e J), contacts %zu\n",
              zb, zb_eq, vrel, drift, tilt, ke, ke_peak, cm->carrying_contacts());
  CHECK(std::abs(zb - zb_eq) < 2e-3);
  CHECK(vrel < 1e-4);
  CHECK(drift < 1e-4);
  CHECK(tilt < 1e-3);
  CHECK(ke < 0.01 * ke_peak);
  CHECK(cm->carrying_contacts() == 2);
}
