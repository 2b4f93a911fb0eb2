// Rung `beam` — the stable explicit time step of a damped bonded pair, predicted vs measured.
//
// Claim: for central differences with the damping force evaluated at the lagged velocity v^{n-1/2} (standard
// explicit DEM, MODEL.md §6), a mode of frequency omega and damping ratio zeta is stable iff
//   dt <= (2/omega)(sqrt(1 + zeta^2) - zeta)
// (from the characteristic polynomial z^2 + (W^2 + 2 zeta W - 2) z + (1 - 2 zeta W), W = omega dt: Jury's
// condition p(-1) >= 0 gives W^2 + 4 zeta W <= 4; Belytschko & Hughes 1983). BeamSet::stability evaluates each
// beam's four mode groups with their own zeta_k = beta omega_k / 2 and returns the most restrictive. For a
// two-particle system the modes decouple exactly (stiffness-proportional damping), so the prediction must equal
// the limit measured by bisection on dt with a small leapfrog (translation + rotation) written here.
// Stability test per dt: 6000 steps from a random perturbation of all 12 DOFs (amplitude 1e-9 L0, linear regime);
// unstable if the strain energy grows by 1e4. Bisection to 1e-4 relative; asserted agreement 1e-2 (near the limit
// growth per step is ~ 3 (dt/dt_c - 1), so 6000 steps resolve ~1e-3).
// Also asserted: the damped limit is well below 2/omega (damping matters), and the undamped case gives 2/omega; the
// spectral estimate of the whole system (the default, MODEL.md §6.2) is safe and within 17 % of the measured limit.
#include <catch2/catch.hpp>
#include <limits>

#include "beam_fixtures.hpp"
#include "common/tolerance.hpp"
#include "integrate/stable_step.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {

ParticleState make_pair(double L0, double b, double h, std::vector<bonds::Beam>& beams) {
  Chain c = straight_chain(1, L0, b, h, test_material(), 900.0, false, Vec3::UnitX(), Quat::Identity(), Vec3::Zero(),
                           false);
  // Unequal particles: the second is heavier and has a different inertia.
  c.s.mass[1] *= 2.5;
  c.s.inertia[1] *= 1.7;
  beams = c.beams;
  return c.s;
}

/// Runs the leapfrog; returns the final / initial strain energy ratio (inf if non-finite).
double growth(bonds::BeamSet& set, ParticleState s, double dt, int steps, std::uint64_t seed) {
  Rng rng(seed);
  const double amp = 1e-9 * set.beam(0).L0;
  for (int a = 0; a < 2; ++a) {
    s.x[a] += amp * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    s.q[a] = rotation_vector(1e-9 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))) * s.q[a];
    s.v[a].setZero();
    s.omega[a].setZero();
  }
  auto energy = [&](const ParticleState& st) {
    const auto& bm = set.beam(0);
    return bonds::strain_energy(bm, bonds::beam_kinematics(bm, st.x[0], st.q[0], st.x[1], st.q[1]));
  };
  const double e0 = energy(s);
  ForceContext ctx;
  ctx.dt = dt;
  for (int n = 0; n < steps; ++n) {
    for (int a = 0; a < 2; ++a) {
      s.force[a].setZero();
      s.torque[a].setZero();
    }
    set.accumulate(ctx, s);  // forces at x^n with the lagged velocities v^{n-1/2}
    for (int a = 0; a < 2; ++a) {
      s.v[a] += dt * s.force[a] / s.mass[a];
      const Mat3 R = s.q[a].toRotationMatrix();
      const Mat3 Iinv = R * s.inertia[a].cwiseInverse().asDiagonal() * R.transpose();
      s.omega[a] += dt * (Iinv * s.torque[a]);
      s.x[a] += dt * s.v[a];
      s.q[a] = (rotation_vector(dt * s.omega[a]) * s.q[a]).normalized();
    }
    const double e = energy(s);
    if (!std::isfinite(e)) return std::numeric_limits<double>::infinity();
    if (e > 1e8 * e0) return e / e0;
  }
  return energy(s) / e0;
}

double measured_limit(bonds::BeamSet& set, const ParticleState& s, double guess) {
  double lo = 0.5 * guess, hi = 1.5 * guess;
  for (int it = 0; it < 14; ++it) {
    const double mid = 0.5 * (lo + hi);
    (growth(set, s, mid, 6000, 42) > 1e4 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("damped stable step of a bonded pair: prediction equals measurement", "[beam][stability]") {
  // The two-particle mode formula (bonds::beam_modes + damped_step_limit) is exact for a pair and must equal the
  // measured limit to 1 % (bisection resolution). BeamSet::stability returns the smaller of it and a lattice bound
  // (max over particles of the summed mass-scaled beam eigenvalues, see beam_set.cpp), which must be safe
  // (<= measured) and, for a pair, not far below it (>= 0.7 × measured: the bound uses the smallest principal
  // inertia for every rotation and the axial-group damping, measured 0.84 for the stubby pair).
  for (double L0 : {0.15, 0.06}) {  // slender-ish (axial limits) and stubby (bending-shear may limit)
    std::vector<bonds::Beam> beams;
    const ParticleState s = make_pair(L0, 0.12, 0.1, beams);
    bonds::BeamSet set(beams, s);  // stiffness_proportional, zeta = 0.75
    double dt_pred = std::numeric_limits<double>::infinity(), zeta_lim = 0.0, omega_lim = 0.0;
    for (const auto& m : bonds::beam_modes(set.beam(0), s)) {
      const double dt = bonds::damped_step_limit(m.omega, m.zeta);
      if (dt < dt_pred) {
        dt_pred = dt;
        zeta_lim = m.zeta;
        omega_lim = m.omega;
      }
    }
    const StabilityHint hint = set.stability(s);
    const double dt_set = bonds::damped_step_limit(hint.omega, hint.zeta);
    INFO("L0 = " << L0 << " pair limit " << dt_pred << " (omega " << omega_lim << ", zeta " << zeta_lim
                 << "); BeamSet: " << hint.where << " -> " << dt_set);
    CHECK(zeta_lim > 0.5);
    CHECK(dt_pred < 0.8 * 2.0 / omega_lim);  // damping matters for the limit
    const double dt_meas = measured_limit(set, s, dt_pred);
    INFO("predicted " << dt_pred << " measured " << dt_meas);
    CHECK(dt_meas == Approx(dt_pred).epsilon(1e-2));
    CHECK(dt_set <= dt_meas);
    CHECK(dt_set >= 0.7 * dt_meas);
    // The spectral estimate in force by default (integrate/spectral_step.hpp: Lanczos on the pair's 12 dofs, damping
    // ratio of the top mode) is 0.85 x the linear limit: safe, and within 0.85 x (1 - 1 % bisection resolution -
    // 1 % for the Rayleigh-quotient damping ratio) of the measured limit.
    const ForceTerm* terms[] = {&set};
    const integrate::StableStep sp = integrate::estimate_stable_step(s, terms);
    INFO("spectral estimate " << sp.dt_crit << " (" << sp.where << ")");
    CHECK(sp.dt_crit <= dt_meas);
    CHECK(sp.dt_crit >= 0.83 * dt_meas);
    // Explicit check on both sides.
    CHECK(growth(set, s, 0.97 * dt_pred, 6000, 7) < 1.0);
    CHECK(growth(set, s, 1.03 * dt_pred, 6000, 7) > 1e4);
  }
}

TEST_CASE("undamped pair: the limit is 2/omega_max", "[beam][stability]") {
  std::vector<bonds::Beam> beams;
  const ParticleState s = make_pair(0.15, 0.12, 0.1, beams);
  bonds::BeamSetOptions o;
  o.damping = "none";
  bonds::BeamSet set(beams, s, o);
  const StabilityHint hint = set.stability(s);
  CHECK(hint.zeta == 0.0);
  const double dt_pred = 2.0 / hint.omega;
  const double dt_meas = measured_limit(set, s, dt_pred);
  CHECK(dt_meas == Approx(dt_pred).epsilon(1e-2));
}

TEST_CASE("stiffness-proportional damping gives the axial pair mode exactly zeta", "[beam][stability]") {
  std::vector<bonds::Beam> beams;
  const ParticleState s = make_pair(0.15, 0.12, 0.1, beams);
  bonds::BeamSetOptions o;
  o.damping_params = {{"zeta", 0.6}};
  bonds::BeamSet set(beams, s, o);
  const auto modes = bonds::beam_modes(set.beam(0), s);
  CHECK(modes[0].zeta == Approx(0.6).epsilon(kRoundoff));
  const double m_red = s.mass[0] * s.mass[1] / (s.mass[0] + s.mass[1]);
  CHECK(modes[0].omega == Approx(std::sqrt(set.beam(0).k_ax / m_red)).epsilon(kRoundoff));
  bonds::BeamSetOptions om;
  om.damping = "modal";
  bonds::BeamSet modal(beams, s, om);
  for (const auto& m : bonds::beam_modes(modal.beam(0), s)) CHECK(m.zeta == Approx(0.75).epsilon(kRoundoff));
}
