// Rung `buoyancy` — the drag hold (water.drag_interval = k, MODEL.md §5): the drag evaluated every k steps and held
// in between.
//
// Claims and references:
//  1. The steady state is untouched: at terminal velocity v_t = sqrt(2 m' g / (rho_w C_d A)) the held force is the
//     evaluated one, so a fully submerged cube sinking (rho = 1500) or rising (rho = 500) settles to v_t for every k
//     (tolerance 1e-9 relative after ~15 time constants, as rung test_drag).
//  2. The hold is first order in its lag: the largest departure of the transient from the every-step run (k = 1)
//     grows as (k − 1) Δt; observed order from k − 1 = 4, 8, 16 in [0.85, 1.15] (the zero-order hold's error is
//     linear in the hold length; the test fails at order 0 or 2, i.e. for a hold that does nothing or a force
//     that is interpolated instead of held).
//  3. The ledger still closes: the held force is booked against each step's displacement like any drag force;
//     |stored + dissipated − E_0| / dissipated below 2e-6 for k = 17 at Δt = 2 ms (measured 3.9e-8 sinking and
//     3.5e-7 rising, the same for k = 5, 9, 17: the booking's own O(Δt²) error, not the hold's; >= 5x margin). A held force
//     left unbooked would leave ~(1 − 1/k) of the dissipation out, order 1.
//  4. A restart from a checkpoint taken inside a hold (step n with n mod k != 0) continues bit for bit: the phase
//     is the global step count and the held force is the drag history the checkpoint carries.
//  5. The key refuses k < 1 by name.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "core/error.hpp"
#include "hydro/drag.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::integrate;

namespace {

constexpr double kRho = 1000.0, kCd = 1.0, kG = 9.81, kA = 1.0;

System cube(double rho, int interval) {
  System sys;
  sys.environment.water.enabled = true;
  sys.environment.water.rho_w = kRho;
  sys.environment.water.drag_coefficient = kCd;
  sys.environment.water.drag_interval = interval;
  const double m = rho * kA * kA * kA;
  const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3::Constant(kA / 2)));
  sys.state.add(Vec3(0, 0, -300), Quat::Identity(), m, Vec3::Ones() * m * kA * kA / 6, shape, Motion::free);
  return sys;
}

struct Run {
  std::vector<double> v;  ///< v_z at every step
  double balance = 0.0, steady = 0.0;
};

Run run(double rho, int interval, double dt, double t_end, double vt) {
  SimulationParams p;
  p.dt = dt;
  Simulation sim(cube(rho, interval), p);
  const double E0 = sim.ledger().stored();
  Run r;
  while (sim.time() < t_end - 0.5 * dt) {
    sim.step();
    r.v.push_back(sim.velocity(0).z());
  }
  const auto L = sim.ledger();
  r.balance = std::abs(L.stored() + L.dissipated() - E0) / L.dissipated();
  r.steady = std::abs(std::abs(sim.velocity(0).z()) - vt) / vt;
  REQUIRE(sim.system().state.x[0].z() + kA / 2 < 0.0);  // still fully submerged
  return r;
}

}  // namespace

TEST_CASE("the drag hold keeps the terminal velocity, is first order in its lag and closes the ledger",
          "[buoyancy][drag]") {
  for (double rho : {1500.0, 500.0}) {
    const double V = kA * kA * kA, m = rho * V, mp = std::abs(rho - kRho) * V;
    const double vt = std::sqrt(2 * mp * kG / (kRho * kCd * kA * kA));
    const double tau = vt / (mp * kG / m);
    const double dt = 0.002;
    const Run every = run(rho, 1, dt, 15 * tau, vt);
    std::vector<double> dev;
    for (int k : {5, 9, 17}) {
      const Run held = run(rho, k, dt, 15 * tau, vt);
      double d = 0.0;
      for (std::size_t n = 0; n < held.v.size(); ++n) d = std::max(d, std::abs(held.v[n] - every.v[n]));
      dev.push_back(d);
      WARN("rho = " << rho << " k = " << k << ": largest departure from k = 1 " << d << " m/s (v_t = " << vt
                    << "), steady " << held.steady << ", energy balance " << held.balance);
      REQUIRE(held.steady < 1e-9);
      if (k == 17) REQUIRE(held.balance < 2e-6);
    }
    REQUIRE(dev[0] > 0.0);
    // The lag halves from k − 1 = 16 to 8 to 4: the departure halves with it.
    REQUIRE(verify::observed_order(dev[2], dev[1]) == Approx(1.0).margin(0.15));
    REQUIRE(verify::observed_order(dev[1], dev[0]) == Approx(1.0).margin(0.15));
  }
}

TEST_CASE("a restart inside a drag hold continues bit for bit", "[buoyancy][drag][restart]") {
  SimulationParams p;
  p.dt = 2e-3;
  const int k = 7;
  Simulation ref(cube(1500.0, k), p);
  for (int n = 0; n < 10 * k + 3; ++n) ref.step();
  REQUIRE(ref.step_index() % k != 0);
  const SimulationCheckpoint cp = ref.checkpoint();
  const ParticleState saved = ref.system().state;
  for (int n = 0; n < 100; ++n) ref.step();

  System sys = cube(1500.0, k);
  sys.state = saved;
  Simulation again(std::move(sys), p, cp);
  for (int n = 0; n < 100; ++n) again.step();
  REQUIRE(again.system().state.x[0] == ref.system().state.x[0]);
  REQUIRE(again.system().state.v[0] == ref.system().state.v[0]);
  REQUIRE(again.system().state.force[0] == ref.system().state.force[0]);
  REQUIRE(again.ledger().drag == ref.ledger().drag);
}

TEST_CASE("water.drag_interval below 1 is refused by name", "[buoyancy][drag][input]") {
  SimulationParams p;
  p.dt = 1e-3;
  try {
    Simulation sim(cube(1500.0, 0), p);
    FAIL("no error for water.drag_interval = 0");
  } catch (const InputError& e) {
    REQUIRE(std::string(e.what()).find("water.drag_interval") != std::string::npos);
  }
}
