// Rung `beam` (floe level) — mid-step beam damping (run.damping_velocity = "midpoint", lib/MODEL.md §6.5).
//
// Claims, on the 17-cell tessellated floe of test_floe_stable_step.cpp (7.5 m x 4.5 m, dbar = 1.5 m, h = 1 m,
// E = 1 GPa, the centre cell fixed, stiffness-proportional damping zeta = 0.75 on each beam's axial pair mode, so
// the lattice's top mode has zeta ~ 1.1):
//  (1) Stability. Central differences with the damping at the lagged velocity are stable up to
//      (2/omega)(sqrt(1 + zeta^2) - zeta) (0.38 x 2/omega here); with the damping at the average of the two
//      half-step velocities the characteristic polynomial of a mode is (1 + a) z^2 + (W^2 - 2) z + (1 - a),
//      W = omega dt, a = zeta W, whose roots stay in the unit disc iff W <= 2 whatever zeta (Jury: p(-1) = 4 - W^2).
//      So the run-measured limit with mid-step damping must be 2/omega_max of the undamped lattice (omega_max from
//      the dense linearisation, integrate::measure_stable_step): within [0.93, 1.02] x 2/omega_max with the default
//      single conjugate-gradient iteration and with three. 0.93: one iteration leaves the top mode a residual lag
//      (the CG error factor on the spectrum [1, 1 + a_max] is (sqrt(k) - 1)/(sqrt(k) + 1) ~ 0.25 per iteration,
//      k = 1 + a_max ~ 2.8), which may cost a few % of the limit; 1.02: above 2/omega the top mode grows, so a
//      larger "limit" would mean the test cannot see growth. The lagged run's limit must equal its damped formula
//      within 3 % (the dense damped limit), which shows the gain (> 2.4x) is the damping's.
//  (2) The estimate with mid-step damping (the linearisation then carries no beam damping) is safe and tight
//      against (1): 0.8 <= estimate / measured <= 1, as for the lagged damping (test_floe_stable_step.cpp).
//  (3) Order. The damping at the lagged velocity is first order in dt; at the mid-step velocity the scheme is second
//      order: the observed order from three successive halvings of dt (reference-free: differences of successive
//      solutions at t = T) must be >= 1.8 for "midpoint" (three CG iterations: the converged scheme) and <= 1.3 for
//      "lagged" (the lagged damping's first-order error dominates at these steps).
//  (4) The energy ledger closes: with mid-step damping the correction's work is booked as beam damping
//      (Simulation::ledger); |closure| at T shrinks by >= 3x per halving of dt (second order: 4x; 3 allows the
//      O(dt^3) terms at the coarsest step) and is < 2e-3 at the finest; without the booking it stays at 2-5 %.
//  (5) Restart: a Simulation rebuilt from checkpoint() and the beams' history continues bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "floe/floe_fixtures.hpp"
#include "integrate/simulation.hpp"
#include "integrate/spectral_step.hpp"

using namespace ridgedem;
using namespace ridgedem::verify::floe;

namespace {

integrate::System lattice(bool midpoint, double amp = 1e-4) {
  bonds::BeamMaterial mat;
  mat.E = 1.0e9;
  mat.nu = 0.3;
  Patch p = make_patch(7.5, 4.5, 1.0, 1.5, 1, mat, -0.5);
  integrate::System sys = std::move(p.sys);
  sys.state.motion[p.centre] = Motion::fixed;
  sys.environment.gravity = Vec3::Zero();
  sys.environment.water.enabled = false;
  bonds::BeamSetOptions o;
  o.midpoint_damping = midpoint;
  sys.terms.push_back(std::make_unique<bonds::BeamSet>(p.floe.beams, sys.state, o));
  Rng rng(101);
  for (std::size_t i = 0; i < sys.state.size(); ++i) {
    sys.state.v[i] = amp * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    sys.state.omega[i] = amp * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  return sys;
}

integrate::SimulationParams params(double dt, int iterations, bool half_step = true) {
  integrate::SimulationParams p;
  p.dt = dt;
  p.allow_unstable = true;
  p.initial_velocity_half_step = half_step;
  p.guard.enabled = false;
  p.damping_iterations = iterations;
  return p;
}

double amplitude(const ParticleState& s) {
  double a = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) a = std::max({a, s.v[i].norm(), s.omega[i].norm()});
  return a;
}

bool grows(bool midpoint, int iterations, double dt) {
  integrate::System sys = lattice(midpoint);
  const double a0 = amplitude(sys.state);
  integrate::Simulation sim(std::move(sys), params(dt, iterations));
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    const double a = amplitude(sim.system().state);
    if (!std::isfinite(a) || a > 1e3 * a0) return true;
  }
  return false;
}

double measured_limit(bool midpoint, int iterations, double lo, double hi) {
  REQUIRE_FALSE(grows(midpoint, iterations, lo));
  REQUIRE(grows(midpoint, iterations, hi));
  for (int it = 0; it < 12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (grows(midpoint, iterations, mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Positions of the free cells after `steps` steps of dt (whole-step initial velocities).
std::vector<Vec3> positions(bool midpoint, double dt, int steps, double* closure = nullptr) {
  integrate::System sys = lattice(midpoint);
  integrate::Simulation sim(std::move(sys), params(dt, 3, false));
  const EnergyLedger e0 = sim.ledger();
  const LedgerStart start = LedgerStart::of(e0);
  for (int k = 0; k < steps; ++k) sim.step();
  if (closure) *closure = ledger_closure(start, sim.ledger());
  return sim.system().state.x;
}

double max_diff(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

}  // namespace

TEST_CASE("mid-step damping: the damped lattice is stable up to 2/omega; the estimate is safe", "[beam][floe]") {
  // Undamped top frequency of the lattice (dense linearisation) and the lagged scheme's damped limit.
  integrate::System s0 = lattice(false);
  auto* beams = dynamic_cast<bonds::BeamSet*>(s0.terms[0].get());
  ForceContext ctx;
  const auto dense = integrate::measure_stable_step(
      s0.state, [&](ParticleState& s) { beams->accumulate(ctx, s); }, 1e-7, 1e-7, 1e-2);
  const double two_over_omega = 2.0 / dense.omega_max;
  const double lagged = measured_limit(false, 1, 0.1 * two_over_omega, 1.5 * two_over_omega);
  std::printf("lattice: 2/omega_max %.4e s; lagged: dense damped limit %.4e s, run-measured %.4e s (%.3f x 2/omega)\n",
              two_over_omega, dense.dt_crit, lagged, lagged / two_over_omega);
  CHECK(std::abs(lagged / dense.dt_crit - 1.0) < 0.03);
  for (int iterations : {1, 3}) {
    const double mid = measured_limit(true, iterations, 0.5 * two_over_omega, 1.3 * two_over_omega);
    integrate::System s1 = lattice(true);
    integrate::Simulation probe(std::move(s1), params(1e-9, iterations));
    const double est = probe.stable_step().dt_crit;
    std::printf("midpoint, %d CG iteration(s): run-measured %.4e s = %.3f x 2/omega = %.2f x lagged; estimate %.4e s "
                "(%.3f x measured; %s)\n",
                iterations, mid, mid / two_over_omega, mid / lagged, est, est / mid, probe.stable_step().where.c_str());
    CHECK(mid >= 0.93 * two_over_omega);  // (1)
    CHECK(mid <= 1.02 * two_over_omega);
    CHECK(mid >= 2.4 * lagged);
    CHECK(est <= mid);  // (2)
    CHECK(est >= 0.8 * mid);
    CHECK(probe.stable_step().zeta == 0.0);  // the beams' damping left out of the linearisation
  }
}

TEST_CASE("mid-step damping is second order, the lagged one first; the ledger closes", "[beam][floe]") {
  integrate::System s0 = lattice(true);
  integrate::Simulation probe(std::move(s0), params(1e-9, 3));
  const double dt0 = 0.4 * probe.stable_step().dt_crit;  // the lagged scheme is stable here too (0.38 x 2/omega)
  const int steps0 = 100;
  for (bool midpoint : {false, true}) {
    std::vector<std::vector<Vec3>> x;
    std::vector<double> closure;
    for (int k = 0; k < 4; ++k) {
      double c = 0.0;
      x.push_back(positions(midpoint, dt0 / (1 << k), steps0 << k, &c));
      closure.push_back(c);
    }
    const double d0 = max_diff(x[0], x[1]), d1 = max_diff(x[1], x[2]), d2 = max_diff(x[2], x[3]);
    const double p1 = std::log2(d0 / d1), p2 = std::log2(d1 / d2);
    std::printf("%s: successive differences %.3e %.3e %.3e m, observed orders %.2f %.2f; ledger closure %.2e %.2e "
                "%.2e %.2e\n",
                midpoint ? "midpoint" : "lagged", d0, d1, d2, p1, p2, closure[0], closure[1], closure[2], closure[3]);
    if (midpoint) {
      CHECK(p1 >= 1.8);  // (3)
      CHECK(p2 >= 1.8);
      for (int k = 0; k + 1 < 4; ++k) CHECK(std::abs(closure[k]) >= 3.0 * std::abs(closure[k + 1]));  // (4)
      CHECK(std::abs(closure[3]) < 2e-3);
    } else {
      CHECK(p2 <= 1.3);
    }
  }
}

TEST_CASE("mid-step damping: a restart from checkpoint() continues bit for bit", "[beam][floe]") {
  integrate::System s0 = lattice(true);
  integrate::Simulation sim(std::move(s0), params(5e-5, 1, false));
  for (int k = 0; k < 50; ++k) sim.step();
  const integrate::SimulationCheckpoint cp = sim.checkpoint();
  const ParticleState saved = sim.system().state;
  const std::vector<std::uint8_t> hist = sim.system().terms[0]->save_history();
  CHECK(cp.midpoint_damping != 0.0);
  for (int k = 0; k < 50; ++k) sim.step();

  integrate::System s1 = lattice(true);
  s1.state = saved;
  s1.terms[0]->restore_history(hist);
  s1.terms[0]->restored(s1.state);
  integrate::Simulation again(std::move(s1), params(5e-5, 1, false), cp);
  for (int k = 0; k < 50; ++k) again.step();
  const ParticleState& a = sim.system().state;
  const ParticleState& b = again.system().state;
  bool same = true;
  for (std::size_t i = 0; i < a.size(); ++i)
    same = same && a.x[i] == b.x[i] && a.q[i].coeffs() == b.q[i].coeffs() && a.v[i] == b.v[i] &&
           a.force[i] == b.force[i] && a.torque[i] == b.torque[i];
  CHECK(same);
  CHECK(sim.ledger().beam_damping == again.ledger().beam_damping);
}
