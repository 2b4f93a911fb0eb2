// Rung `buoyancy` — face-based quadratic drag (hydro/drag.hpp): closed forms and terminal velocity.
//
// Claims and references:
//  1. Translation along a face normal: F = −½ rho_w C_d A |v| v with A the wetted face area (MODEL.md §5),
//     no torque — exact (round-off, kRoundoff relative). Oblique translation of an axis-aligned box at angle α:
//     F = −½ rho_w C_d u² (A_x cos²α e_x − A_z sin²α e_z) (each advancing face contributes its own u_n²): the
//     documented shape factor versus ½ rho_w C_d A_⊥ u² — exact.
//  2. Half-wetted face: only the part below z = z_w counts (area halves at half draft) — exact.
//  3. Spin of a submerged cube (edge a) about a face normal through its centroid: u_n = ω s on each side face
//     (s = in-plane coordinate), advancing on half of it; per face ∫_{s>0} ω² s² dA = ω² a⁴/24, torque magnitude
//     per face ½ rho_w C_d ω² ∫ s³ ds dh = ½ rho_w C_d ω² a⁵/64, total M = −4 · ½ rho_w C_d ω² a⁵/64 e_ω, net force
//     zero — exact (the degree-3 rule integrates u² s exactly). A centroid-sampled drag would give M = 0.
//  4. Terminal velocity of a fully submerged cube sinking (rho = 1500) and rising (rho = 500), no added mass:
//     v_t = sqrt(2 m' g / (rho_w C_d A)), m' = |rho − rho_w| V; the transient is v(t) = v_t tanh(g' t / v_t),
//     g' = m' g / m. The steady state of the lagged-velocity update is exact (tolerance 1e-9 relative after
//     ~15 time constants; e^{-30}); the transient error is O(dt) because drag uses v^{n−½} (asserted order in
//     [0.85, 1.15], documented limitation of explicit DEM drag).
//  5. Energy: kinetic + gravity + buoyancy potential + drag dissipation balances; with the trapezoidal booking of
//     the dissipation (drag.hpp) the error is O(dt²) even though the force is lagged: asserted order in
//     [1.8, 2.2] and below 1e-5 of the dissipated energy at the finest step (measured 9e-9 / 9e-8).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "hydro/drag.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::integrate;

namespace {

constexpr double kRho = 1000.0, kCd = 1.0, kG = 9.81;

struct OneBody {
  geometry::PosedShapes shapes;
  ParticleState s;
  hydro::WaterParams w;
  OneBody(const Vec3& half, const Vec3& x, const Quat& q = Quat::Identity()) {
    shapes.body.push_back(geometry::ConvexPolyhedron::box(half));
    s.add(x, q, 1.0, Vec3::Ones(), 0, Motion::free);
    shapes.update(s);
    w.enabled = true;
    w.rho_w = kRho;
    w.drag_coefficient = kCd;
  }
  void eval(const Vec3& v, const Vec3& omega) {
    s.v[0] = v;
    s.omega[0] = omega;
    s.force[0].setZero();
    s.torque[0].setZero();
    hydro::Drag d(&shapes, w, nullptr);
    d.accumulate(ForceContext{0, 1e-3, 0}, s);
  }
};

}  // namespace

TEST_CASE("drag closed forms: normal, oblique, half-wetted, spin", "[buoyancy][drag]") {
  const double u = 0.7;
  {  // fully submerged box 2 x 1 x 0.5, moving down: bottom face (A = 2) advances
    OneBody b(Vec3(1.0, 0.5, 0.25), Vec3(0, 0, -5));
    b.eval(Vec3(0, 0, -u), Vec3::Zero());
    const double Fz = 0.5 * kRho * kCd * 2.0 * u * u;
    REQUIRE((b.s.force[0] - Vec3(0, 0, Fz)).norm() <= verify::kRoundoff * Fz);
    REQUIRE(b.s.torque[0].norm() <= verify::kRoundoff * Fz);
    const double a = 0.6;  // oblique: +x face (A_x = 1 x 0.5) and bottom (A_z = 2)
    b.eval(u * Vec3(std::cos(a), 0, -std::sin(a)), Vec3::Zero());
    const Vec3 F = -0.5 * kRho * kCd * u * u * Vec3(0.5 * std::cos(a) * std::cos(a), 0, -2.0 * std::sin(a) * std::sin(a));
    REQUIRE((b.s.force[0] - F).norm() <= verify::kRoundoff * F.norm());
  }
  {  // half-wetted: box centred on the waterline, moving along +x: wetted +x face area = 1 x 0.25
    OneBody b(Vec3(1.0, 0.5, 0.25), Vec3(0, 0, 0));
    b.eval(Vec3(u, 0, 0), Vec3::Zero());
    const double Fx = -0.5 * kRho * kCd * 0.25 * u * u;
    REQUIRE(std::abs(b.s.force[0].x() - Fx) <= verify::kRoundoff * std::abs(Fx));
    // Its wetted centroid is 1/8 below x: torque (r − x) × F = (1, 0, −0.125) × (Fx, 0, 0) = (0, −0.125 Fx, 0).
    REQUIRE((b.s.torque[0] - Vec3(0, -0.125 * Fx, 0)).norm() <= verify::kRoundoff * std::abs(Fx));
  }
  {  // spinning cube about z
    const double a = 0.8, w = 1.3;
    OneBody b(Vec3::Constant(a / 2), Vec3(0, 0, -3));
    b.eval(Vec3::Zero(), Vec3(0, 0, w));
    const double M = 4 * 0.5 * kRho * kCd * w * w * std::pow(a, 5) / 64;
    REQUIRE(b.s.force[0].norm() <= verify::kAccumulated * M / a);
    REQUIRE((b.s.torque[0] - Vec3(0, 0, -M)).norm() <= verify::kAccumulated * M);
  }
}

TEST_CASE("terminal velocity of sinking and rising submerged cubes", "[buoyancy][drag]") {
  for (double rho : {1500.0, 500.0}) {
    const double a = 1.0, V = a * a * a, m = rho * V, mp = std::abs(rho - kRho) * V;
    const double vt = std::sqrt(2 * mp * kG / (kRho * kCd * a * a));
    const double gp = mp * kG / m, tau = vt / gp;
    const double sign = rho > kRho ? -1.0 : 1.0;
    std::vector<double> err, bal;
    double steady_err = 0.0, balance = 0.0;
    for (double dt : {0.004, 0.002, 0.001}) {
      System sys;
      sys.environment.water.enabled = true;
      sys.environment.water.rho_w = kRho;
      sys.environment.water.drag_coefficient = kCd;
      const int shape = sys.add_shape(geometry::ConvexPolyhedron::box(Vec3::Constant(a / 2)));
      sys.state.add(Vec3(0, 0, -300), Quat::Identity(), m, Vec3::Ones() * m * a * a / 6, shape, Motion::free);
      SimulationParams p;
      p.dt = dt;
      Simulation sim(std::move(sys), p);
      const double E0 = sim.ledger().stored();
      double e = 0.0;
      while (sim.time() < 15 * tau - 0.5 * dt) {
        sim.step();
        if (sim.time() < 3 * tau)
          e = std::max(e, std::abs(sim.velocity(0).z() - sign * vt * std::tanh(sim.time() / tau)));
      }
      err.push_back(e);
      steady_err = std::abs(sim.velocity(0).z() - sign * vt) / vt;
      const auto L = sim.ledger();
      balance = std::abs(L.stored() + L.dissipated() - E0) / L.dissipated();
      bal.push_back(balance);
      WARN("rho = " << rho << " dt = " << dt << ": max transient error " << e << " m/s, steady " << steady_err
                    << ", energy balance " << balance);
      REQUIRE(sim.system().state.x[0].z() + a / 2 < 0.0);  // still fully submerged
    }
    REQUIRE(steady_err < 1e-9);
    REQUIRE(verify::observed_order(err[1], err[2]) == Approx(1.0).margin(0.15));
    REQUIRE(err[2] < 1e-2 * vt);
    REQUIRE(balance < 1e-5);
    REQUIRE(verify::observed_order(bal[1], bal[2]) == Approx(2.0).margin(0.2));
  }
}
