// needs: overlap integrate
// Rung `contact` — restitution against the damping ratio, and the plastic cap, on real polyhedral contacts.
//
// Claim 1 (MODEL.md §4.3): a box hitting a fixed wall face to face (A_c constant, V = A_c delta) with the
// volume_potential law and damping ratio zeta_c rebounds with the restitution of the linearised no-tension
// spring-dashpot, k = k_V A_c^2/A_ref, c = 2 zeta sqrt(m k): e(zeta) from the closed-form ODE integrated by
// RK4 (contact_scene.hpp; error < 1e-8). Tolerance 2 % at omega dt = 0.02: the DEM step is first order in dt
// for the dashpot (test_pair_force measures ~1 %/(omega dt = 0.06)), so 2 % is ~3x the expected error.
// Both laws (k = k_V A_c for volume_linear) are checked: c_n must follow each law's own stiffness.
// Claim 2 (Hopkins 1992; MODEL.md §4.3): with sigma_p > 0 no contact's normal force ever exceeds
// sigma_p A_c (round-off), and without damping the kinetic energy lost in the impact equals the recorded
// plastic work to 1 % (O(dt) booking; test_pair_force shows the order), and the ledger closes the same way.
#include <catch2/catch.hpp>
#include <cstdio>

#include "common/tolerance.hpp"
#include "contact_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
struct Result {
  double e, lost, plastic, viscous, max_ratio;
};

Result wall_impact(const contact::ContactParams& p, double v0, double dt) {
  integrate::System sys;
  sys.environment.gravity = Vec3::Zero();
  // 0.4 x 0.3 x 0.3 box (face 0.09 m^2) towards a fixed wall at x = 0, gap 1 mm.
  const auto b = add_body(sys, posed_box(Vec3(0.2, 0.15, 0.15), Vec3(-0.201, 0.02, -0.01)), 930.0, Motion::free,
                          Vec3(v0, 0, 0));
  add_body(sys, posed_box(Vec3(0.25, 1, 1), Vec3(0.25, 0, 0)), 930.0, Motion::fixed);
  auto* cm = add_contact(sys, p);
  auto sp = sim_params(dt);
  sp.guard.enabled = false;
  integrate::Simulation sim(std::move(sys), sp);
  Result r{0, 0, 0, 0, 0};
  bool touched = false;
  int apart = 0;
  for (int k = 0; k < 1000000 && apart < 3; ++k) {
    sim.step();
    for (const auto& c : cm->history().records())
      if (c.touching && p.plastic_limit > 0) r.max_ratio = std::max(r.max_ratio, c.f_n / (p.plastic_limit * c.area));
    const bool now = cm->stored() > 0.0;
    touched = touched || now;
    apart = (touched && !now) ? apart + 1 : 0;
  }
  REQUIRE(touched);
  const Vec3 v = sim.velocity(b);
  r.e = -v.x() / v0;
  r.lost = 0.5 * sim.system().state.mass[b] * (v0 * v0 - v.squaredNorm());
  r.plastic = cm->dissipated_plastic();
  r.viscous = cm->dissipated_viscous();
  return r;
}

contact::ContactParams params(const std::string& law) {
  contact::ContactParams p;
  p.law = law;
  p.k_v = 1e8;
  p.a_ref = 0.05;  // != A_c = 0.09, so the potential law's stiffness k_V A_c^2/A_ref differs from k_V A_c
  p.skin = 0.002;
  return p;
}
}  // namespace

TEST_CASE("restitution follows the no-tension spring-dashpot closed form", "[contact][restitution]") {
  const double m = 930.0 * 0.4 * 0.3 * 0.3, A = 0.09;
  for (const char* law : {"volume_potential", "volume_linear"}) {
    for (double zeta : {0.1, 0.3, 0.75}) {
      auto p = params(law);
      p.damping_ratio = zeta;
      const double k = std::string(law) == "volume_potential" ? p.k_v * A * A / p.a_ref : p.k_v * A;
      const double omega = std::sqrt(k / m);
      const auto r = wall_impact(p, 0.5, 0.02 / omega);
      const double e_ref = restitution_no_tension(zeta);
      std::printf("contact restitution %-16s zeta %.2f: e = %.4f, closed form %.4f\n", law, zeta, r.e, e_ref);
      CHECK(std::abs(r.e - e_ref) < 0.02 * e_ref);
      CHECK(r.viscous > 0.0);
      CHECK(std::abs(r.viscous - r.lost) < 0.02 * r.lost);  // all the lost energy is booked as viscous
    }
  }
}

TEST_CASE("plastic cap: f_n <= sigma_p A_c, lost energy = plastic work", "[contact][plastic]") {
  for (const char* law : {"volume_potential", "volume_linear"}) {
    auto p = params(law);
    p.plastic_limit = 40e3;  // cap 3.6 kN, far below the elastic peak (~ 0.5 m/s * sqrt(k m) ~ 50 kN)
    const auto r = wall_impact(p, 0.5, 2e-6);
    std::printf("contact plastic %-16s: e = %.4f, lost %.4f J, plastic work %.4f J, max f_n/(sigma_p A_c) = %.15f\n",
                law, r.e, r.lost, r.plastic, r.max_ratio);
    CHECK(r.max_ratio <= 1.0 + kRoundoff);
    CHECK(r.max_ratio >= 1.0 - 1e-9);   // the cap was active
    CHECK(std::abs(r.plastic - r.lost) < 0.01 * r.lost);
    CHECK(r.e < 0.5);                    // most energy went into plastic work
  }
}
