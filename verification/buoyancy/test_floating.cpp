// Rung `buoyancy` — a floating box: equilibrium draft, settling with drag, heave period, stable-step estimate.
//
// Claims and references (Archimedes; small heave of a wall-sided body, e.g. Newman 1977, Marine
// Hydrodynamics, §6.16, without added mass, which the model omits — MODEL.md §5):
//  1. A box of height h and density rho_i floats at draft d = (rho_i / rho_w) h: started exactly there at rest,
//     it does not move (force balance to round-off, kAccumulated).
//  2. Released a0 = 5 cm too high (less than the 7 cm freeboard: wall-sided throughout) with drag (C_d = 1) it
//     settles at d. Only the bottom face advances (moving down), so the drag c|v|v, c = ½ rho_w C_d A, acts on
//     half of each cycle; first-order averaging (Krylov–Bogoliubov) gives a(t) = a0 / (1 + K a0 t) with
//     K = (2/(3π)) (c/m) ω and a mean offset (c/m) a²/4 above d. Asserted: every peak within 3 % of a(t)
//     (averaging error O(c a/(m ω)) ≈ 1 %; measured 0.7 %), the last cycle's mean within 1e-4 m of
//     d + (c/m) a²/4 (measured 5e-5), and the ledger closes: |kinetic + U_g + U_b + drag − E0| below
//     (ω dt)² · ½ k a0², the size of the O(dt²) whole-step kinetic-energy oscillation (measured 0.2 of it).
//  3. Small heave without drag: T = 2π sqrt(m / (rho_w g A_wp)). For a wall-sided box the heave force is exactly
//     linear, so the measured period (upward zero crossings, linear interpolation, whose error is O(dt³) at a
//     zero of a sinusoid) carries only the leapfrog phase error: T_h/T − 1 ≈ (ω dt)²/24. Asserted: observed
//     order in [1.9, 2.1] on asymptotic pairs (ω dt ≤ 0.07) and |T_h − T| below 2 (ω dt)²/24 · T.
//  4. The stable-step estimate of the buoyancy term (heave ω² = rho_w g A_wp / m) equals the limit measured on
//     the linearised step operator of gravity + buoyancy (heave dominates roll and pitch for this 2 x 2 x 1 box:
//     roll ω² = g GM / r² = 7.6 s⁻² < 10.5 s⁻²) to 1e-6 (finite differences of an exactly linear force).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::integrate;

namespace {

constexpr double kRhoW = 1000.0, kRhoI = 930.0, kG = 9.81;
const Vec3 kHalf(1.0, 1.0, 0.5);  // 2 x 2 x 1 m box

System floating_box(double z_offset, double cd) {
  System sys;
  sys.environment.water.enabled = true;
  sys.environment.water.rho_w = kRhoW;
  sys.environment.water.drag_coefficient = cd;
  const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(kHalf));
  const Vec3 full = 2 * kHalf;
  const double m = kRhoI * full.prod();
  const Vec3 I = m / 12 * Vec3(full.y() * full.y() + full.z() * full.z(), full.x() * full.x() + full.z() * full.z(),
                               full.x() * full.x() + full.y() * full.y());
  const double draft = kRhoI / kRhoW * full.z();
  sys.state.add(Vec3(0, 0, kHalf.z() - draft + z_offset), Quat::Identity(), m, I, shape, Motion::free);
  return sys;
}

double z_eq() { return kHalf.z() - kRhoI / kRhoW * 2 * kHalf.z(); }

}  // namespace

TEST_CASE("a box floats at draft rho_i/rho_w h and settles there with drag", "[buoyancy][floating]") {
  {
    SimulationParams p;
    p.dt = 0.01;
    Simulation sim(floating_box(0.0, 1.0), p);
    const auto& s = sim.system().state;
    REQUIRE(s.force[0].norm() <= verify::kAccumulated * s.mass[0] * kG);
    REQUIRE(s.torque[0].norm() <= verify::kAccumulated * s.mass[0] * kG);
    for (int i = 0; i < 100; ++i) sim.step();
    REQUIRE(std::abs(s.x[0].z() - z_eq()) <= 1e-12);
  }
  SimulationParams p;
  p.dt = 0.01;
  const double a0 = 0.05;
  Simulation sim(floating_box(a0, 1.0), p);
  const double m = sim.system().state.mass[0];
  const double A = 4 * kHalf.x() * kHalf.y();
  const double omega = std::sqrt(kRhoW * kG * A / m);
  const double c_m = 0.5 * kRhoW * 1.0 * A / m;
  const double K = 2.0 / (3.0 * M_PI) * c_m * omega;
  const double E0 = sim.ledger().stored();
  double zm2 = 0, zm1 = sim.system().state.x[0].z() - z_eq(), worst = 0.0, last_peak = a0;
  int peaks = 0;
  while (sim.time() < 60.0) {
    sim.step();
    const double z = sim.system().state.x[0].z() - z_eq();
    if (zm1 > zm2 && zm1 >= z && sim.step_index() > 2) {  // a peak at the previous step
      const double t = sim.time() - p.dt;
      const double a_ref = a0 / (1 + K * a0 * t);
      worst = std::max(worst, std::abs(zm1 - (c_m * a_ref * a_ref / 4) - a_ref) / a_ref);
      last_peak = zm1;
      ++peaks;
    }
    zm2 = zm1;
    zm1 = z;
  }
  // Mean over the last full period.
  const double T = 2 * M_PI / omega;
  double mean = 0.0;
  int count = 0;
  while (count * p.dt < T) {
    sim.step();
    mean += sim.system().state.x[0].z() - z_eq();
    ++count;
  }
  mean /= count;
  const auto L = sim.ledger();
  const double balance = std::abs(L.stored() + L.dissipated() - E0);
  WARN(peaks << " peaks, worst deviation from a0/(1 + K a0 t): " << worst << "; last peak " << last_peak
             << " m; last-period mean offset " << mean << " m (expected " << c_m * last_peak * last_peak / 4
             << "); balance " << balance << " J of " << L.dissipated() << " J dissipated");
  REQUIRE(peaks > 25);
  REQUIRE(worst < 0.03);
  REQUIRE(std::abs(mean - c_m * last_peak * last_peak / 4) < 1e-4);
  REQUIRE(balance < (omega * p.dt) * (omega * p.dt) * 0.5 * kRhoW * kG * A * a0 * a0);
  REQUIRE(sim.system().state.q[0].angularDistance(Quat::Identity()) < 1e-12);  // symmetric: no tilt
}

TEST_CASE("small heave period against the closed form, order 2 in dt", "[buoyancy][heave]") {
  const double A_wp = 4 * kHalf.x() * kHalf.y();
  const double m = kRhoI * 8 * kHalf.prod();
  const double omega = std::sqrt(kRhoW * kG * A_wp / m);
  const double T = 2 * M_PI / omega;
  std::vector<double> err;
  const std::vector<double> dts = {0.02, 0.01, 0.005};
  for (double dt : dts) {
    SimulationParams p;
    p.dt = dt;
    Simulation sim(floating_box(0.05, 0.0), p);
    std::vector<double> up;  // upward zero crossings of z − z_eq
    double prev = sim.system().state.x[0].z() - z_eq(), tprev = 0.0;
    while (up.size() < 6) {
      sim.step();
      const double cur = sim.system().state.x[0].z() - z_eq();
      if (prev < 0.0 && cur >= 0.0) up.push_back(tprev + dt * (-prev) / (cur - prev));
      prev = cur;
      tprev = sim.time();
    }
    const double Th = (up.back() - up.front()) / (up.size() - 1);
    err.push_back(std::abs(Th - T));
    WARN("dt = " << dt << " (omega dt = " << omega * dt << "): T_h = " << Th << " s, T = " << T << " s, error "
                 << Th - T);
    REQUIRE(std::abs(Th - T) <= 2 * (omega * dt) * (omega * dt) / 24 * T);
  }
  REQUIRE(verify::observed_order(err[1], err[2]) == Approx(2.0).margin(0.1));
}

TEST_CASE("buoyancy heave stiffness gives the measured stable step", "[buoyancy][stability]") {
  SimulationParams p;
  p.dt = 0.01;
  Simulation sim(floating_box(0.0, 0.0), p);
  const double m = sim.system().state.mass[0];
  const double omega = std::sqrt(kRhoW * kG * 4 * kHalf.x() * kHalf.y() / m);
  REQUIRE(sim.stable_step().dt_crit == Approx(2 / omega).epsilon(1e-12));
  REQUIRE(sim.stable_step().where.find("buoyancy") != std::string::npos);
  System& sys = sim.system();
  hydro::WaterParams w = sys.environment.water;
  const auto meas = measure_stable_step(
      sys.state,
      [&](ParticleState& s) {
        geometry::PosedShapes ps;
        ps.body = sys.shapes->body;
        ps.update(s);
        s.force[0] += s.mass[0] * sys.environment.gravity;
        hydro::Buoyancy b(&ps, &s, w, kG);
        b.accumulate(ForceContext{}, s);
      },
      1e-6, 1e-6, 10.0);
  WARN("estimate " << sim.stable_step().dt_crit << " s, measured " << meas.dt_crit << " s, omega_max "
                   << meas.omega_max << " rad/s");
  REQUIRE(meas.dt_crit == Approx(sim.stable_step().dt_crit).epsilon(1e-6));
}
