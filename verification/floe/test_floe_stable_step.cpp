// Rung `beam` (floe level) — the stable time step of a damped tessellated beam lattice.
//
// STATUS: the safety claim below (estimate <= limit) FAILS (estimate/measured = 1.64 and 1.81 for seeds 1, 2):
// the per-beam two-particle estimate of BeamSet::stability is not a bound for the lattice, so a given dt
// between the true limit and the
// estimate is accepted by the Simulation and blows up (the guard then catches it). dt = auto (0.5 x estimate) is
// safe here (0.82 and 0.90 of the limit) but only just: on a 277-cell floe (hidden case "[.large]") the ratio is
// 1.86, i.e. dt_auto = 0.93 of the limit. Reported to the lead; the assertion is kept, not loosened.
//
// Claim: for a small tessellated floe (7.5 m x 4.5 m, dbar = 1.5 m, h = 1 m, E = 1 GPa, 17 cells, the cell
// nearest the centre fixed so that there are no rigid-body modes) with the default beam damping
// (stiffness-proportional, zeta = 0.75 on each beam's two-particle axial mode, MODEL.md §2.4) the Simulation's
// stable-step estimate (integrate/stable_step.hpp: min over beams of the damped two-particle limit
// (2/omega)(sqrt(1+zeta^2) - zeta)) is SAFE, i.e. <= the actual central-difference limit, and not absurdly
// conservative; a step just above the actual limit is caught by the InstabilityGuard as an InstabilityError with
// a finite last good state.
// Reference (independent of the estimate): the actual limit dt_run is measured by bisection on dt of short runs
//   (3000 steps) of the real integrator from a randomly perturbed state (unstable = the perturbation grew by
//   > 1e3 or went non-finite; stable damped runs keep at most the rigid-body part of the perturbation); it is
//   cross-checked against integrate::measure_stable_step (linearised step operator, spectral radius bisection).
// Tolerances: bisection to 2^-14 relative; the run-based and linearised limits agree within 2 % (the run-based
//   test cannot see growth slower than 1e3 over 3000 steps, i.e. |lambda| - 1 < 2.3e-3, which near the limit is
//   a fraction of a percent in dt). "Not absurdly conservative": estimate >= 0.25 x measured (the lattice modes
//   of a particle with ~5 beams are ~sqrt(5/2) faster than a two-particle mode and carry more damping: MODEL.md §6
//   expects ~2x). "Just above": 1.05 x dt_run, where the growth per step is already large; the guard checks
//   every 100 steps.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "floe/floe_fixtures.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::verify::floe;

namespace {

integrate::System lattice(std::uint64_t seed, double L = 7.5, double W = 4.5) {
  bonds::BeamMaterial mat;
  mat.E = 1.0e9;
  mat.nu = 0.3;
  Patch p = make_patch(L, W, 1.0, 1.5, seed, mat, -0.5);
  integrate::System sys = std::move(p.sys);
  sys.state.motion[p.centre] = Motion::fixed;  // removes the rigid-body modes (see header)
  sys.environment.gravity = Vec3::Zero();
  sys.environment.water.enabled = false;
  sys.terms.push_back(std::make_unique<bonds::BeamSet>(p.floe.beams, sys.state, bonds::BeamSetOptions{}));
  Rng rng(seed + 100);
  for (std::size_t i = 0; i < sys.state.size(); ++i) {
    sys.state.v[i] = 1e-4 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    sys.state.omega[i] = 1e-4 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  return sys;
}

double amplitude(const ParticleState& s) {
  double a = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) a = std::max({a, s.v[i].norm(), s.omega[i].norm()});
  return a;
}

integrate::SimulationParams params(double dt, bool guard) {
  integrate::SimulationParams p;
  p.dt = dt;
  p.allow_unstable = true;
  p.initial_velocity_half_step = true;
  p.guard.enabled = guard;
  return p;
}

/// True if a 3000-step run at dt lets the perturbation grow by > 1e3 (or blow up).
bool grows(std::uint64_t seed, double dt, double L = 7.5, double W = 4.5) {
  integrate::System sys = lattice(seed, L, W);
  const double a0 = amplitude(sys.state);
  integrate::Simulation sim(std::move(sys), params(dt, false));
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    const double a = amplitude(sim.system().state);
    if (!std::isfinite(a) || a > 1e3 * a0) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("floe lattice: damped stable-step estimate vs measured limit; guard above it", "[beam][floe]") {
  for (std::uint64_t seed : {1, 2}) {
    integrate::System sys0 = lattice(seed);
    const std::size_t n = sys0.state.size();
    integrate::Simulation probe(std::move(sys0), params(1e-9, false));
    const double est = probe.stable_step().dt_crit;
    // Run-based bisection.
    double lo = 0.1 * est, hi = 4.0 * est;
    REQUIRE_FALSE(grows(seed, lo));
    REQUIRE(grows(seed, hi));
    for (int it = 0; it < 14; ++it) {
      const double mid = 0.5 * (lo + hi);
      (grows(seed, mid) ? hi : lo) = mid;
    }
    const double dt_run = 0.5 * (lo + hi);
    // Linearised cross-check.
    integrate::System sys1 = lattice(seed);
    auto* beams = dynamic_cast<bonds::BeamSet*>(sys1.terms[0].get());
    ForceContext ctx;
    const auto meas = integrate::measure_stable_step(
        sys1.state, [&](ParticleState& s) { beams->accumulate(ctx, s); }, 1e-7, 1e-7, 4.0 * est);
    std::printf("seed %llu: %zu cells; estimate %.4e s (%s, omega %.4g, zeta %.3f); run-measured %.4e s; "
                "linearised %.4e s (omega_max %.4g); estimate/measured = %.3f\n",
                static_cast<unsigned long long>(seed), n, est, probe.stable_step().where.c_str(),
                probe.stable_step().omega, probe.stable_step().zeta, dt_run, meas.dt_crit, meas.omega_max,
                est / dt_run);
    CHECK(std::abs(meas.dt_crit / dt_run - 1.0) < 0.02);
    const double dt_auto = probe.stable_step().dt_crit * integrate::SimulationParams{}.dt_safety;
    std::printf("  dt_auto (%.2f x estimate) / measured = %.3f\n", integrate::SimulationParams{}.dt_safety,
                dt_auto / dt_run);
    CHECK(dt_auto <= dt_run);      // the automatic step is safe
    CHECK(est <= dt_run);          // the estimate itself (the refusal threshold for a given dt) is safe
    CHECK(est >= 0.25 * dt_run);   // not absurdly conservative
    // Just above the measured limit: the guard must throw, with a finite last good state.
    integrate::System sys2 = lattice(seed);
    integrate::Simulation sim(std::move(sys2), params(1.05 * dt_run, true));
    bool caught = false;
    try {
      for (int k = 0; k < 50000; ++k) sim.step();
    } catch (const InstabilityError& e) {
      caught = true;
      std::printf("  guard at 1.05 x measured: %s\n", e.what());
    }
    CHECK(caught);
    REQUIRE(sim.last_good() != nullptr);
    std::string what;
    CHECK(integrate::InstabilityGuard::first_non_finite(sim.last_good()->state, what) == -1);
  }
}

TEST_CASE("larger lattice: estimate vs run-measured limit (documentation)", "[.large]") {
  for (double L : {15.0, 30.0}) {
    const double W = 0.6 * L;
    integrate::System sys0 = lattice(1, L, W);
    const std::size_t n = sys0.state.size();
    integrate::Simulation probe(std::move(sys0), params(1e-9, false));
    const double est = probe.stable_step().dt_crit;
    double lo = 0.1 * est, hi = 4.0 * est;
    for (int it = 0; it < 12; ++it) {
      const double mid = 0.5 * (lo + hi);
      (grows(1, mid, L, W) ? hi : lo) = mid;
    }
    std::printf("%zu cells: estimate/measured = %.3f\n", n, est / (0.5 * (lo + hi)));
  }
}
