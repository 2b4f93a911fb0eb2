// needs: overlap integrate
// temporary diagnostic (removed before the report)
#include <catch2/catch.hpp>
#include <cstdio>
#include "contact_scene.hpp"
using namespace ridgedem;
using namespace ridgedem::verify;
TEST_CASE("diag") {
  for (const char* torque : {"exact", "centroid"}) {
  integrate::System sys;
  sys.environment.gravity = Vec3(0, 0, -9.81);
  sys.environment.water.enabled = true;
  const double h = 0.2, zb_eq = -3 * 0.93 * h;
  for (int k = 0; k < 3; ++k)
    add_body(sys, posed_box(Vec3(0.5, 0.5, 0.5 * h), Vec3(0, 0, zb_eq + (k + 0.5) * h + 0.002 * k)), 930.0, Motion::free);
  contact::ContactParams p;
  p.k_v = 1e7; p.a_ref = 1.0; p.damping_ratio = 0.3; p.friction = 0.6; p.skin = 0.005; p.torque = torque;
  add_contact(sys, p);
  integrate::Simulation sim(std::move(sys), sim_params(1e-3));
  int next = 0;
  while (sim.time() < 8.0) {
    sim.step();
    if (sim.time() >= next - 1e-9) {
      ++next;
      const auto& s = sim.system().state;
      std::printf("%s t=%.0f", torque, sim.time());
      for (int k = 0; k < 3; ++k) std::printf(" | x %.2e %.2e %.5f q %.2e %.2e %.2e", s.x[k].x(), s.x[k].y(), s.x[k].z(), s.q[k].x(), s.q[k].y(), s.q[k].z());
      std::printf("\n");
    }
  }
  }
}
