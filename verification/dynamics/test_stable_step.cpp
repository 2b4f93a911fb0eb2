// Rung `dynamics` — the stable time step: estimate, measurement, refusal, and the instability guard.
//
// Claims and references:
//  1. For one damped mode (mass m on a spring k with a dashpot c evaluated at the lagged velocity) the
//     central-difference limit is dt_crit = (2/ω)(sqrt(1+ζ²) − ζ), ω = sqrt(k/m), ζ = c/(2 sqrt(k m))
//     (Belytschko, Liu & Moran 2000, §6.2). The independent measurement (finite-difference linearisation and
//     bisection on the spectral radius of the step operator, integrate/stable_step.hpp) agrees to 1e-6
//     (bisection to 2^-60, finite differences of a linear force exact to round-off; the 1e-6 margin covers the
//     Jordan-block threshold used to separate rigid modes), for ζ = 0, 0.3, 0.75, 2.
//  2. Power iteration gives ω_max of a free–free two-mass spring, sqrt(2k/m) (closed form), to 1e-8.
//  3. Stepping confirms it: 0.98 dt_crit stays bounded for 20 000 steps and the guard raises no false alarm,
//     although the whole-step energy there swings between the shadow energy and 25× it (a²/(4 − a²) = 24,
//     a = ω dt = 1.96; instability_guard.hpp); 1.02 dt_crit is caught by the guard at its first check
//     (InstabilityError naming the step and the particle) with the last good state finite and unblown.
//  4. A fixed dt above the estimate is refused with InputError on key "run.dt" naming both numbers, accepted
//     with allow_unstable; dt = auto gives dt_safety × estimate.
//  5. A non-finite force is reported (with the particle id) before the state used for checkpoints is corrupted.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "core/error.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::integrate;

namespace {

/// Spring k [N/m] and dashpot c [N s/m] from particle a to a fixed anchor (b < 0) or to particle b.
/// Reports the spring energy (the guard needs it); the dashpot's dissipation is not booked (it is only used
/// undamped in stepping runs).
class SpringDashpot final : public ForceTerm {
 public:
  SpringDashpot(int a, int b, double k, double c) : a_(a), b_(b), k_(k), c_(c) {}
  std::string name() const override { return "spring-dashpot"; }
  void accumulate(const ForceContext&, ParticleState& s) override {
    const Vec3 xb = b_ >= 0 ? s.x[b_] : Vec3::Zero();
    const Vec3 vb = b_ >= 0 ? s.v[b_] : Vec3::Zero();
    const Vec3 f = -k_ * (s.x[a_] - xb) - c_ * (s.v[a_] - vb);
    s.force[a_] += f;
    if (b_ >= 0) s.force[b_] -= f;
    energy_ = 0.5 * k_ * (s.x[a_] - xb).squaredNorm();
  }
  void add_to_ledger(EnergyLedger& e) const override { e.beam_elastic += energy_; }
  StabilityHint stability(const ParticleState& s) const override {
    const double w = std::sqrt(k_ / s.mass[a_]);
    return {w, c_ / (2.0 * std::sqrt(k_ * s.mass[a_])), "spring-dashpot"};
  }

 private:
  int a_, b_;
  double k_, c_;
  double energy_ = 0.0;
};

/// Adds NaN to particle 0's force from step `when` on.
class Poison final : public ForceTerm {
 public:
  explicit Poison(std::int64_t when) : when_(when) {}
  std::string name() const override { return "poison"; }
  void accumulate(const ForceContext& ctx, ParticleState& s) override {
    if (ctx.step >= when_) s.force[0].x() += std::nan("");
  }
  void add_to_ledger(EnergyLedger&) const override {}

 private:
  std::int64_t when_;
};

System oscillator(double k, double c, double m = 2.0) {
  System sys;
  sys.environment.gravity = Vec3::Zero();
  const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3(0.5, 0.5, 0.5)));
  sys.state.add(Vec3(0.1, 0.05, 0), Quat::Identity(), m, Vec3::Ones() * m / 6.0, shape, Motion::free);
  sys.terms.push_back(std::make_unique<SpringDashpot>(0, -1, k, c));
  return sys;
}

}  // namespace

TEST_CASE("damped central-difference limit: formula vs measured step operator", "[dynamics][stability]") {
  const double k = 1e4, m = 2.0;
  for (double zeta : {0.0, 0.3, 0.75, 2.0}) {
    const double c = 2.0 * zeta * std::sqrt(k * m);
    System sys = oscillator(k, c, m);
    const ForceTerm* term = sys.terms[0].get();
    const double estimate = estimate_stable_step(sys.state, std::span<const ForceTerm* const>(&term, 1)).dt_crit;
    REQUIRE(estimate == Approx(critical_step(std::sqrt(k / m), zeta)).epsilon(1e-14));
    SpringDashpot* sd = static_cast<SpringDashpot*>(sys.terms[0].get());
    const auto meas = measure_stable_step(
        sys.state, [&](ParticleState& s) { sd->accumulate(ForceContext{}, s); }, 1e-6, 1e-6, 1.0);
    WARN("zeta = " << zeta << ": estimate " << estimate << " s, measured " << meas.dt_crit << " s");
    REQUIRE(meas.dt_crit == Approx(estimate).epsilon(1e-6));
    REQUIRE(meas.omega_max == Approx(std::sqrt(k / m)).epsilon(1e-8));
  }
}

TEST_CASE("power iteration finds the two-mass free-free frequency", "[dynamics][stability]") {
  const double k = 300.0, m = 1.5;
  System sys;
  sys.environment.gravity = Vec3::Zero();
  const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3(0.5, 0.5, 0.5)));
  sys.state.add(Vec3(0, 0, 0), Quat::Identity(), m, Vec3::Ones(), shape, Motion::free);
  sys.state.add(Vec3(1, 0, 0), Quat::Identity(), m, Vec3::Ones(), shape, Motion::free);
  SpringDashpot sd(0, 1, k, 0.0);
  const auto meas = measure_stable_step(sys.state, [&](ParticleState& s) { sd.accumulate(ForceContext{}, s); },
                                        1e-6, 1e-6, 1.0);
  REQUIRE(meas.dofs == 12);
  REQUIRE(meas.omega_max == Approx(std::sqrt(2 * k / m)).epsilon(1e-8));
  REQUIRE(meas.dt_crit == Approx(2.0 / std::sqrt(2 * k / m)).epsilon(1e-6));
}

TEST_CASE("stepping below the limit is bounded, above it the guard fires", "[dynamics][stability][guard]") {
  const double k = 1e4, m = 2.0;
  const double dtc = critical_step(std::sqrt(k / m), 0.0);
  {
    SimulationParams p;
    p.dt = 0.98 * dtc;
    Simulation sim(oscillator(k, 0.0, m), p);
    for (int i = 0; i < 20000; ++i) sim.step();  // guard runs every 100 steps
    REQUIRE(sim.system().state.x[0].norm() < 1.0);
    REQUIRE_NOTHROW(sim.check());
  }
  {
    SimulationParams p;
    p.dt = 1.02 * dtc;
    p.allow_unstable = true;
    Simulation sim(oscillator(k, 0.0, m), p);
    bool caught = false;
    try {
      for (int i = 0; i < 20000; ++i) sim.step();
    } catch (const InstabilityError& e) {
      caught = true;
      const std::string what = e.what();
      WARN(what);
      REQUIRE(what.find("step") != std::string::npos);
      REQUIRE(what.find("particle 0") != std::string::npos);
      REQUIRE(sim.step_index() < 2000);  // caught while the blow-up is still moderate
    }
    REQUIRE(caught);
    REQUIRE(sim.last_good() != nullptr);
    const auto& good = sim.last_good()->state;
    REQUIRE(std::isfinite(good.x[0].norm()));
    REQUIRE(good.x[0].norm() < 10.0);
  }
}

TEST_CASE("a dt above the estimate is refused unless allowed; auto uses the safety factor", "[dynamics][stability]") {
  const double k = 1e4, m = 2.0;
  const double dtc = critical_step(std::sqrt(k / m), 0.0);
  SimulationParams p;
  p.dt = 1.1 * dtc;
  try {
    Simulation sim(oscillator(k, 0.0, m), p);
    FAIL("dt above the estimate was accepted");
  } catch (const InputError& e) {
    REQUIRE(e.key == "run.dt");
    const std::string what = e.what();
    WARN(what);
    REQUIRE(what.find("0.0311127") != std::string::npos);  // the given dt = 1.1 × 2/sqrt(5000)
    REQUIRE(what.find("0.0282843") != std::string::npos);  // the estimate 2/sqrt(5000)
  }
  p.allow_unstable = true;
  REQUIRE_NOTHROW(Simulation(oscillator(k, 0.0, m), p));
  SimulationParams a;
  a.dt_auto = true;
  a.dt_safety = 0.5;
  Simulation sim(oscillator(k, 0.0, m), a);
  REQUIRE(sim.dt() == Approx(0.5 * dtc).epsilon(1e-15));
  REQUIRE(sim.stable_step().where == "spring-dashpot");
  // Nothing stiff at all: auto cannot choose.
  System free_body;
  const int shape = free_body.add_shape(geometry::ConvexPolyhedron::box(Vec3(0.5, 0.5, 0.5)));
  free_body.state.add(Vec3::Zero(), Quat::Identity(), 1.0, Vec3::Ones(), shape, Motion::free);
  REQUIRE_THROWS_AS(Simulation(std::move(free_body), a), InputError);
}

TEST_CASE("non-finite forces are caught with the particle named, last good state stays finite", "[dynamics][guard]") {
  System sys = oscillator(1e4, 0.0);
  sys.terms.push_back(std::make_unique<Poison>(250));
  SimulationParams p;
  p.dt = 1e-3;
  p.guard.interval = 100;
  Simulation sim(std::move(sys), p);
  try {
    for (int i = 0; i < 1000; ++i) sim.step();
    FAIL("NaN not detected");
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    WARN(what);
    REQUIRE(what.find("non-finite") != std::string::npos);
    REQUIRE(what.find("particle 0") != std::string::npos);
  }
  REQUIRE(sim.step_index() == 300);  // the first check after the poison
  REQUIRE(sim.last_good()->checkpoint.step == 200);
  REQUIRE(std::isfinite(sim.last_good()->state.force[0].x()));
}
