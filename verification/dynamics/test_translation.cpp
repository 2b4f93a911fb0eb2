// Rung `dynamics` — translation, prescribed motion, restart and the energy ledger of the central-difference step.
//
// Claims and references:
//  1. Free fall is exact: central differences integrate a constant acceleration exactly when v^{−½} =
//     v^0 − ½ dt g (x^n = x^0 + v^0 t − ½ g t², v^n = v^0 − g t). Tolerance: round-off of n additions,
//     kAccumulated × n relative to the travelled distance.
//  2. A kinematic body moves exactly with its prescribed velocity (x^n = x^0 + n dt v; with dt and v powers of
//     two every addition is exact, so equality is asserted bit for bit), also rotating (q^n = exp(n dt ω) q^0
//     to round-off); a fixed body never moves (bit for bit), whatever force acts on it.
//  3. A mass on a linear spring (test ForceTerm) has the leapfrog frequency ω_h = (2/dt) asin(ω dt/2)
//     (Hairer, Lubich & Wanner 2006, Geometric Numerical Integration, §I.1); the position error after a fixed
//     time is O(dt²): observed order in [1.9, 2.1] on asymptotic pairs (ω dt ≤ 0.05).
//  4. Energy from velocities synchronised to whole steps: for the spring, |E^n − E^0|/E^0 ≤ (ω dt)²/4 + round-off
//     (the averaged velocity v^n overestimates the leapfrog's exactly conserved ½ m v^{n−½}v^{n+½} by
//     ⅛ m dt² ω⁴ x²), order 2.
//  5. work_in: a kinematic body pulling a free mass through a spring does work equal to the change of stored
//     energy (kinetic + spring); balance error O(dt²) (asserted order in [1.8, 2.2]).
//  6. Restart: a Simulation rebuilt from a checkpoint (System state arrays + SimulationCheckpoint) continues bit
//     for bit like the uninterrupted run.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::integrate;

namespace {

/// Linear spring of stiffness k [N/m] between particle a and particle b (or an anchor point when b < 0).
class Spring final : public ForceTerm {
 public:
  Spring(int a, int b, double k, const Vec3& anchor = Vec3::Zero()) : a_(a), b_(b), k_(k), anchor_(anchor) {}
  std::string name() const override { return "test spring"; }
  void accumulate(const ForceContext&, ParticleState& s) override {
    const Vec3 xb = b_ >= 0 ? s.x[b_] : anchor_;
    const Vec3 f = -k_ * (s.x[a_] - xb);
    s.force[a_] += f;
    if (b_ >= 0) s.force[b_] -= f;
    energy_ = 0.5 * k_ * (s.x[a_] - xb).squaredNorm();
  }
  void add_to_ledger(EnergyLedger& e) const override { e.beam_elastic += energy_; }
  StabilityHint stability(const ParticleState& s) const override {
    return {std::sqrt(k_ / s.mass[a_]), 0.0, "test spring"};
  }

 private:
  int a_, b_;
  double k_;
  Vec3 anchor_;
  double energy_ = 0.0;
};

System one_box(Motion m, const Vec3& x0 = Vec3::Zero()) {
  System sys;
  const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3(0.5, 0.5, 0.5)));
  sys.state.add(x0, Quat::Identity(), 2.0, Vec3(1, 1, 1) * (2.0 / 6.0), shape, m);
  return sys;
}

}  // namespace

TEST_CASE("free fall is exact", "[dynamics][translation]") {
  System sys = one_box(Motion::free, Vec3(0, 0, 10));
  sys.state.v[0] = Vec3(1.5, -0.5, 3.0);
  const Vec3 g = sys.environment.gravity, v0 = sys.state.v[0], x0 = sys.state.x[0];
  SimulationParams p;
  p.dt = 1e-3;
  Simulation sim(std::move(sys), p);
  const int n = 2000;
  for (int k = 0; k < n; ++k) sim.step();
  const double t = sim.time();
  const Vec3 x_exact = x0 + v0 * t + 0.5 * g * t * t;
  const Vec3 v_exact = v0 + g * t;
  REQUIRE((sim.system().state.x[0] - x_exact).norm() <= verify::kAccumulated * n * (x_exact - x0).norm());
  REQUIRE((sim.velocity(0) - v_exact).norm() <= verify::kAccumulated * n * v_exact.norm());
  // Energy: kinetic + gravity potential constant to round-off (no dt error for constant force).
  const auto e = sim.ledger();
  const double E0 = 0.5 * 2.0 * v0.squaredNorm() - 2.0 * g.dot(x0);
  REQUIRE(std::abs(e.kinetic + e.gravity_potential - E0) <= verify::kAccumulated * n * E0);
}

TEST_CASE("kinematic bodies move exactly, fixed bodies never move", "[dynamics][motion]") {
  System sys;
  const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3(0.5, 0.5, 0.5)));
  sys.state.add(Vec3(0.25, 0, 0), Quat::Identity(), 2.0, Vec3::Ones(), shape, Motion::kinematic);
  sys.state.add(Vec3(3, 0, 0), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY())), 2.0, Vec3::Ones(), shape,
                Motion::fixed);
  sys.state.add(Vec3(6, 0, 0), Quat::Identity(), 2.0, Vec3::Ones(), shape, Motion::free);
  sys.set_kinematic_velocity(0, Vec3(0.5, -0.25, 0.125), Vec3(0, 0, 0.75));
  // Springs pull on the kinematic and the fixed body: they must not react.
  sys.terms.push_back(std::make_unique<Spring>(0, 2, 10.0));
  sys.terms.push_back(std::make_unique<Spring>(1, 2, 10.0));
  const Vec3 x1 = sys.state.x[1];
  const Quat q1 = sys.state.q[1];
  SimulationParams p;
  p.dt = 0.0078125;  // 2^-7
  Simulation sim(std::move(sys), p);
  const int n = 1024;
  for (int k = 0; k < n; ++k) sim.step();
  const auto& s = sim.system().state;
  const Vec3 x0_exact = Vec3(0.25, 0, 0) + (n * p.dt) * Vec3(0.5, -0.25, 0.125);
  REQUIRE(s.x[0] == x0_exact);  // every addition exact (dyadic numbers)
  const Quat q_exact(Eigen::AngleAxisd(0.75 * n * p.dt, Vec3::UnitZ()));
  REQUIRE(s.q[0].angularDistance(q_exact) < verify::kAccumulated * n);
  REQUIRE(s.v[0] == Vec3(0.5, -0.25, 0.125));
  REQUIRE(s.x[1] == x1);
  REQUIRE(s.q[1].coeffs() == q1.coeffs());
  REQUIRE(s.v[1] == Vec3::Zero());
  REQUIRE(sim.velocity(1) == Vec3::Zero());
}

TEST_CASE("harmonic oscillator: order 2 in position and synchronised energy", "[dynamics][translation]") {
  const double k = 50.0, m = 2.0, omega = std::sqrt(k / m), A = 0.1, T = 2.0;
  std::vector<double> ex, ee;
  for (double dt : {0.004, 0.002, 0.001}) {
    System sys = one_box(Motion::free, Vec3(A, 0, 0));
    sys.environment.gravity = Vec3::Zero();
    sys.terms.push_back(std::make_unique<Spring>(0, -1, k));
    SimulationParams p;
    p.dt = dt;
    Simulation sim(std::move(sys), p);
    const double E0 = 0.5 * k * A * A;
    double emax = 0.0;
    while (sim.time() < T - 0.5 * dt) {
      sim.step();
      if (sim.step_index() % 4) continue;  // sample every 4th step (cheaper; still resolves the period)
      const auto e = sim.ledger();
      emax = std::max(emax, std::abs(e.kinetic + e.beam_elastic - E0) / E0);
    }
    const double err = std::abs(sim.system().state.x[0].x() - A * std::cos(omega * sim.time()));
    // Leapfrog has the exact-in-form solution A cos(ω_h t) (up to the O(dt²) start phase): the error is the
    // phase drift (ω_h − ω) t ≈ ω³ dt² t / 24.
    WARN("dt = " << dt << "  |x - x_exact| = " << err << "  max|dE|/E = " << emax);
    REQUIRE(emax <= 0.25 * (omega * dt) * (omega * dt) * 1.01 + verify::kAccumulated);
    ex.push_back(err);
    ee.push_back(emax);
  }
  REQUIRE(verify::observed_order(ex[1], ex[2]) == Approx(2.0).margin(0.1));
  REQUIRE(verify::observed_order(ee[1], ee[2]) == Approx(2.0).margin(0.1));
}

TEST_CASE("work of a kinematic body balances the stored energy", "[dynamics][energy]") {
  std::vector<double> err;
  for (double dt : {0.004, 0.002, 0.001}) {
    System sys;
    sys.environment.gravity = Vec3::Zero();
    const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3(0.5, 0.5, 0.5)));
    sys.state.add(Vec3(0, 0, 0), Quat::Identity(), 1.0, Vec3::Ones(), shape, Motion::kinematic);
    sys.state.add(Vec3(1, 0, 0), Quat::Identity(), 2.0, Vec3::Ones(), shape, Motion::free);
    sys.set_kinematic_velocity(0, Vec3(0.3, 0.1, 0), Vec3::Zero());
    sys.terms.push_back(std::make_unique<Spring>(1, 0, 40.0));
    SimulationParams p;
    p.dt = dt;
    Simulation sim(std::move(sys), p);
    const double stored0 = sim.ledger().stored();
    double worst = 0.0, scale = 0.0;
    while (sim.time() < 3.0 - 0.5 * dt) {
      sim.step();
      const auto e = sim.ledger();
      worst = std::max(worst, std::abs(e.stored() - stored0 - e.work_in));
      scale = std::max(scale, std::abs(e.work_in));
    }
    WARN("dt = " << dt << "  max|work_in| = " << scale << "  max|stored - stored0 - work_in| = " << worst);
    REQUIRE(scale > 1.0);  // the prescribed body exchanged energy with the spring-mass system
    err.push_back(worst / scale);
  }
  REQUIRE(err[2] < 1e-3);
  REQUIRE(verify::observed_order(err[1], err[2]) == Approx(2.0).margin(0.2));
}

TEST_CASE("restart from a checkpoint continues bit for bit", "[dynamics][restart]") {
  auto build = [] {
    System sys;
    const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3(0.5, 0.3, 0.2)));
    sys.state.add(Vec3(0, 0, 0), Quat::Identity(), 1.0, Vec3(0.043, 0.097, 0.113), shape, Motion::free);
    sys.state.add(Vec3(1, 0.2, 0), Quat(Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized())), 1.5,
                  Vec3(0.05, 0.08, 0.1), shape, Motion::free);
    sys.state.add(Vec3(-1, 0, 0), Quat::Identity(), 1.0, Vec3::Ones(), shape, Motion::kinematic);
    sys.set_kinematic_velocity(2, Vec3(0.1, 0, 0), Vec3(0, 0.2, 0));
    sys.state.omega[0] = Vec3(2, 0.1, 3);
    sys.state.omega[1] = Vec3(-1, 2, 0.5);
    sys.terms.push_back(std::make_unique<Spring>(0, 1, 30.0));
    sys.terms.push_back(std::make_unique<Spring>(0, 2, 20.0));
    return sys;
  };
  SimulationParams p;
  p.dt = 1e-3;
  p.guard.interval = 50;
  Simulation ref(build(), p);
  for (int k = 0; k < 700; ++k) ref.step();
  const SimulationCheckpoint cp = ref.checkpoint();
  const ParticleState saved = ref.system().state;
  for (int k = 0; k < 800; ++k) ref.step();

  System sys = build();
  sys.state = saved;  // what io would restore from the checkpoint file
  Simulation again(std::move(sys), p, cp);
  REQUIRE(again.step_index() == 700);
  for (int k = 0; k < 800; ++k) again.step();
  const auto& a = ref.system().state;
  const auto& b = again.system().state;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a.x[i] == b.x[i]);
    REQUIRE(a.q[i].coeffs() == b.q[i].coeffs());
    REQUIRE(a.v[i] == b.v[i]);
    REQUIRE(a.omega[i] == b.omega[i]);
    REQUIRE(a.force[i] == b.force[i]);
  }
  REQUIRE(ref.time() == again.time());
  REQUIRE(ref.ledger().work_in == again.ledger().work_in);
}
