// Rung `beam` (floe level) — the stable time step of a damped tessellated beam lattice.
//
// Claim: for a small tessellated floe (7.5 m x 4.5 m, dbar = 1.5 m, h = 1 m, E = 1 GPa, 17 cells, the cell
// nearest the centre fixed so that there are no rigid-body modes) with the default beam damping
// (stiffness-proportional, zeta = 0.75 on each beam's two-particle axial mode, MODEL.md §2.4):
//  (1) the spectral estimate's linear limit (integrate/spectral_step.hpp: Lanczos on the assembled, mass-scaled
//      lattice, damping ratio of the top mode) equals the linear limit of the dense step operator
//      (integrate::measure_stable_step: all 6N dofs, damping exact, spectral radius bisection) within 2 %;
//  (2) the estimate in force (run.stable_step = "spectral": 0.85 x that linear limit) is SAFE (<= the run-measured
//      limit) and TIGHT (>= 0.8 x it: the issue asks for 10-20 %); dt = auto is safe;
//  (3) the lattice bound (run.stable_step = "bound", BeamSet::stability) is safe and not absurdly conservative
//      (>= 0.25 x measured; a particle with ~5 beams has lattice modes ~sqrt(5/2) faster than a two-particle mode);
//  (4) a step just above the measured limit is caught by the InstabilityGuard with a finite last good state.
// Reference (independent of the estimates): the actual limit dt_run is measured by bisection on dt of short runs
//   (3000 steps) of the real integrator from a randomly perturbed state (unstable = the perturbation grew by
//   > 1e3 or went non-finite; stable damped runs keep at most the rigid-body part of the perturbation); it is
//   cross-checked against integrate::measure_stable_step.
// Tolerances: bisection to 2^-14 relative; the run-based and linearised limits agree within 2 % (the run-based
//   test cannot see growth slower than 1e3 over 3000 steps, i.e. |lambda| - 1 < 2.3e-3, which near the limit is
//   a fraction of a percent in dt). (1): 2 %, because the spectral estimate takes the damping ratio of the top
//   undamped mode as a Rayleigh quotient (exact for proportional damping; the per-group betas make it nearly so)
//   and the dense reference is a bisection on a finite-difference linearisation (1e-7 steps). "Just above":
//   1.05 x dt_run, where the growth per step is already large; the guard checks every 100 steps.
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

integrate::SimulationParams params(double dt, bool guard,
                                   integrate::StepEstimate method = integrate::StepEstimate::spectral) {
  integrate::SimulationParams p;
  p.step_estimate = method;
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
    const integrate::StableStep st = probe.stable_step();
    const double est = st.dt_crit;
    REQUIRE(st.method == integrate::StepEstimate::spectral);
    // Run-based bisection.
    double lo = 0.1 * est, hi = 4.0 * est;
    REQUIRE_FALSE(grows(seed, lo));
    REQUIRE(grows(seed, hi));
    for (int it = 0; it < 14; ++it) {
      const double mid = 0.5 * (lo + hi);
      (grows(seed, mid) ? hi : lo) = mid;
    }
    const double dt_run = 0.5 * (lo + hi);
    // Linearised cross-check (dense) and the spectral estimate's own linear limit.
    integrate::System sys1 = lattice(seed);
    auto* beams = dynamic_cast<bonds::BeamSet*>(sys1.terms[0].get());
    ForceContext ctx;
    const auto meas = integrate::measure_stable_step(
        sys1.state, [&](ParticleState& s) { beams->accumulate(ctx, s); }, 1e-7, 1e-7, 4.0 * est);
    Linearisation lin;
    beams->add_linearisation(sys1.state, lin);
    const integrate::SpectralStep sp = integrate::spectral_stable_step(sys1.state, lin);
    std::printf("seed %llu: %zu cells; estimate %.4e s (%s); spectral linear limit %.4e s (omega %.4g, zeta %.3f, "
                "%d Lanczos steps); run-measured %.4e s; dense linearised %.4e s (omega_max %.4g); bound %.4e s; "
                "estimate/measured = %.3f, bound/measured = %.3f\n",
                static_cast<unsigned long long>(seed), n, est, st.where.c_str(), sp.dt_crit, sp.omega, sp.zeta,
                sp.iterations, dt_run, meas.dt_crit, meas.omega_max, st.dt_bound, est / dt_run,
                st.dt_bound / dt_run);
    CHECK(std::abs(meas.dt_crit / dt_run - 1.0) < 0.02);
    CHECK(std::abs(sp.dt_crit / meas.dt_crit - 1.0) < 0.02);                  // (1)
    CHECK(std::abs(sp.omega / meas.omega_max - 1.0) < 1e-3);                  // (1): the Ritz value itself
    const double dt_auto = est * integrate::SimulationParams{}.dt_safety;
    std::printf("  dt_auto (%.2f x estimate) / measured = %.3f\n", integrate::SimulationParams{}.dt_safety,
                dt_auto / dt_run);
    CHECK(dt_auto <= dt_run);      // (2) the automatic step is safe
    CHECK(est <= dt_run);          // (2) the estimate itself (the refusal threshold for a given dt) is safe
    CHECK(est >= 0.8 * dt_run);    // (2) and tight
    integrate::System sys3 = lattice(seed);
    integrate::Simulation bound_probe(std::move(sys3), params(1e-9, false, integrate::StepEstimate::bound));
    CHECK(bound_probe.stable_step().dt_crit == st.dt_bound);  // (3) the same bound either way
    CHECK(st.dt_bound <= dt_run);
    CHECK(st.dt_bound >= 0.25 * dt_run);
    // (4) Just above the measured limit: the guard must throw, with a finite last good state.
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
