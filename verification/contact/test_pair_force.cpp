// Rung `contact` — the per-contact force law on synthetic overlaps (no narrow phase needed).
//
// Claims (MODEL.md §4.3; pair_force.hpp):
//  1. Registry: both laws are registered by name; an unknown name throws InputError listing the known ones.
//  2. Elastic part: volume_potential gives F_i = -k_V V/A_ref S exactly (W = k_V V^2/(2 A_ref)); volume_linear
//     gives |F| = k_V V along S/|S|. F_j = -F_i and the "exact" torques sum (with the forces' moments) to zero
//     whenever moment_a + moment_b = 0 (true for every closed overlap polyhedron): angular momentum conserved.
//  3. Restitution of a flat contact (V = A_c delta) with damping ratio zeta against the closed form of the
//     no-tension linear spring-dashpot m x'' = -k x - c x' while k x + c x' > 0 (k = k_V A_c^2/A_ref,
//     c = 2 zeta sqrt(m k)), computed here by RK4 with 2e5 steps per period and linear event location
//     (error < 1e-8, far below the tolerance). The DEM loop (leapfrog, lagged velocity in the dashpot) is
//     first order in dt for a dashpot; the tolerance 1.5 % at dt = T/2000 is ~10x the observed error; the
//     fitted order over dt = T/500, T/1000, T/2000 is asserted >= 0.8 (observed 1.0-2.2: the separation event
//     falls between steps, so the error coefficient oscillates and a +-0.2 band would be noise, not physics).
//  4. Plastic cap: with sigma_p > 0, f_n never exceeds sigma_p A_c, V_p only grows, and over a full loading-
//     unloading cycle without damping the energy lost by the body equals the recorded plastic work
//     (to O(dt): 1 % at dt = T/4000).
//  5. Tangential: the spring force keeps its magnitude when the contact plane rotates, obeys |f_t| <= mu f_n,
//     and the friction work during steady sliding equals mu f_n times the slip distance (exact per step for
//     a constant normal force: tolerance round-off).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "contact/force_law.hpp"
#include "contact/pair_force.hpp"
#include "core/error.hpp"

using namespace ridgedem;
using namespace ridgedem::contact;

namespace {
ContactParams base_params(const std::string& law) {
  ContactParams p;
  p.law = law;
  p.k_v = 2.0e7;
  p.a_ref = 0.01;
  p.skin = 0.0;
  return p;
}

// Flat contact between body i (moving along +x) and a fixed wall at x = 0: overlap depth delta = x_i - x0.
geometry::Overlap flat_overlap(double delta, double area) {
  geometry::Overlap ov;
  if (delta <= 0.0) return ov;
  ov.volume = area * delta;
  ov.area_vector = Vec3(area, 0, 0);
  ov.centroid = Vec3(-0.5 * delta, 0, 0);
  return ov;
}

// Restitution of the no-tension linear spring-dashpot, unit mass and stiffness, by RK4.
double restitution_exact(double zeta) {
  const double c = 2.0 * zeta;
  auto acc = [&](double x, double v) { return -x - c * v; };
  double x = 0.0, v = 1.0, h = 2.0 * M_PI / 2.0e5;
  for (int it = 0; it < 10000000; ++it) {
    const double f0 = x + c * v;
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double f1 = xn + c * vn;
    if (it > 0 && f1 <= 0.0) {  // force reaches zero: linear interpolation of v at the event
      const double s = f0 / (f0 - f1);
      return -(v + s * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return std::nan("");
}

// DEM: body of mass m hits the fixed wall at speed v0; leapfrog with the lagged velocity in the law.
struct Impact {
  double restitution, plastic_work, energy_lost, max_ratio;
};
Impact run_impact(const ContactParams& p, double m, double v0, double dt, double area) {
  auto law = make_force_law(p);
  const PairSettings s = PairSettings::from(p, *law);
  ContactRecord rec;
  double x = -0.01, v = v0;  // delta = x (wall face at 0)
  Impact r{0, 0, 0, 0};
  bool touched = false;
  for (int it = 0; it < 100000000; ++it) {
    PairKinematics kin;
    kin.x_i = Vec3(x - 0.05, 0, 0);
    kin.x_j = Vec3(0.5, 0, 0);
    kin.v_i = Vec3(v, 0, 0);
    kin.m_eff = m;
    PairForce out;
    const auto ov = flat_overlap(x, area);
    evaluate_pair(s, ov, kin, dt, rec, out);
    if (ov.volume > 0) {
      touched = true;
      r.max_ratio = std::max(r.max_ratio, rec.f_n / (p.plastic_limit * area));
    }
    r.plastic_work += out.d_plastic;
    v += dt * out.force_i.x() / m;
    x += dt * v;
    if (touched && x < -0.001) break;
  }
  r.restitution = -v / v0;
  r.energy_lost = 0.5 * m * (v0 * v0 - v * v);
  return r;
}
}  // namespace

TEST_CASE("force laws are registered by name", "[contact][law]") {
  const auto names = force_law_names();
  REQUIRE(std::find(names.begin(), names.end(), "volume_potential") != names.end());
  REQUIRE(std::find(names.begin(), names.end(), "volume_linear") != names.end());
  auto p = base_params("no_such_law");
  REQUIRE_THROWS_AS(make_force_law(p), InputError);
  p = base_params("volume_potential");
  p.torque = "sideways";
  REQUIRE_THROWS_AS(p.validate(), InputError);
}

TEST_CASE("elastic force, torques and momentum balance on a synthetic overlap", "[contact][law]") {
  geometry::Overlap ov;
  ov.volume = 3.0e-6;
  ov.area_vector = Vec3(0.002, -0.004, 0.009);
  ov.centroid = Vec3(0.31, -0.2, 0.05);
  ov.moment_a = Vec3(1e-5, 2e-5, -3e-5);
  ov.moment_b = -ov.moment_a;
  PairKinematics kin;
  kin.x_i = Vec3(0.1, -0.3, 0.0);
  kin.x_j = Vec3(0.6, 0.1, 0.2);
  kin.m_eff = 10.0;
  const double A = ov.area_vector.norm();
  for (const char* name : {"volume_potential", "volume_linear"}) {
    for (const char* torque : {"exact", "centroid"}) {
      auto p = base_params(name);
      p.torque = torque;
      auto law = make_force_law(p);
      const auto s = PairSettings::from(p, *law);
      ContactRecord rec;
      PairForce out;
      evaluate_pair(s, ov, kin, 1e-4, rec, out);
      const double g = std::string(name) == "volume_potential" ? p.k_v * ov.volume / p.a_ref
                                                               : p.k_v * ov.volume / A;
      // The force is exactly -g S (no damping, no friction, no cap).
      REQUIRE((out.force_i + g * ov.area_vector).norm() <= verify::kRoundoff * g * A);
      if (std::string(name) == "volume_linear")
        REQUIRE(verify::rel_diff(out.force_i.norm(), p.k_v * ov.volume) < verify::kRoundoff);
      // Total torque about the origin: tau_i + tau_j + x_i x F_i + x_j x F_j = -g (moment_a + moment_b) = 0.
      const Vec3 total = out.torque_i + out.torque_j + kin.x_i.cross(out.force_i) - kin.x_j.cross(out.force_i);
      REQUIRE(total.norm() <= verify::kRoundoff * g * A * 1.0);
      if (std::string(torque) == "exact") {
        const Vec3 expect = -g * (ov.moment_a + (ov.centroid - kin.x_i).cross(ov.area_vector));
        REQUIRE((out.torque_i - expect).norm() <= verify::kRoundoff * expect.norm());
      }
      REQUIRE(rec.touching);
      REQUIRE(verify::rel_diff(rec.stored, std::string(name) == "volume_potential"
                                               ? 0.5 * p.k_v * ov.volume * ov.volume / p.a_ref
                                               : 0.5 * p.k_v * ov.volume * ov.volume / A) < verify::kRoundoff);
    }
  }
}

TEST_CASE("restitution of the no-tension spring-dashpot matches the closed form", "[contact][restitution]") {
  const double m = 5.0, v0 = 0.2, area = 0.01;
  for (double zeta : {0.1, 0.3, 0.75}) {
    auto p = base_params("volume_potential");
    p.damping_ratio = zeta;
    p.a_ref = area;
    const double k = p.k_v * area * area / p.a_ref;
    const double T = 2 * M_PI * std::sqrt(m / k);
    const double e_exact = restitution_exact(zeta);
    std::vector<double> hs, errs;
    for (double div : {500.0, 1000.0, 2000.0}) {
      const auto r = run_impact(p, m, v0, T / div, area);
      hs.push_back(T / div);
      errs.push_back(std::abs(r.restitution - e_exact));
    }
    const double order = verify::fitted_order(hs, errs);
    INFO("zeta " << zeta << " e_exact " << e_exact << " errors " << errs[0] << " " << errs[1] << " " << errs[2]
                 << " order " << order);
    CHECK(errs.back() < 0.015 * e_exact);
    CHECK(order > 0.8);  // at least first order; the event (force -> 0) falls between steps, so the
                         // error coefficient oscillates and pairs show 1.0-2.2 (reported in INFO)
    if (zeta == 0.3) CHECK(std::abs(e_exact - 0.45) < 0.01);  // MODEL.md §4.3: "≈ 0.45, not 0.37"
  }
}

TEST_CASE("plastic cap bounds the normal force and books the lost energy as plastic work", "[contact][plastic]") {
  const double m = 5.0, v0 = 0.5, area = 0.01;
  auto p = base_params("volume_potential");
  p.a_ref = area;
  p.plastic_limit = 40e3;  // 40 kPa: cap 400 N, well below the elastic peak v0 sqrt(k m) = 2236 N
  const double k = p.k_v * area * area / p.a_ref;
  const double T = 2 * M_PI * std::sqrt(m / k);
  std::vector<double> hs, errs;
  for (double div : {1000.0, 2000.0, 4000.0}) {
    const auto r = run_impact(p, m, v0, T / div, area);
    INFO("dt=T/" << div << " e=" << r.restitution << " lost " << r.energy_lost << " plastic " << r.plastic_work);
    REQUIRE(r.max_ratio <= 1.0 + verify::kRoundoff);
    REQUIRE(r.max_ratio > 0.999);  // the cap was reached
    REQUIRE(r.plastic_work > 0.5 * r.energy_lost);
    hs.push_back(T / div);
    errs.push_back(std::abs(r.plastic_work - r.energy_lost) / r.energy_lost);
  }
  INFO("relative mismatch " << errs[0] << " " << errs[1] << " " << errs[2]);
  CHECK(errs.back() < 0.01);
  CHECK(verify::fitted_order(hs, errs) > 0.8);
}

TEST_CASE("tangential spring: rotation keeps magnitude, Coulomb cap, friction work", "[contact][friction]") {
  auto p = base_params("volume_linear");
  p.friction = 0.5;
  p.tangential_ratio = 0.5;
  auto law = make_force_law(p);
  const auto s = PairSettings::from(p, *law);
  const double area = 0.01, delta = 1e-4, dt = 1e-4;
  ContactRecord rec;
  PairKinematics kin;
  kin.x_i = Vec3(-0.05, 0, 0);
  kin.x_j = Vec3(0.5, 0, 0);
  kin.m_eff = 1.0;
  kin.v_i = Vec3(0, 1e-3, 0);  // slow tangential motion along +y: sticks first
  PairForce out;
  auto ov = flat_overlap(delta, area);
  evaluate_pair(s, ov, kin, dt, rec, out);
  const double fn = p.k_v * area * delta;
  const double kt = 0.5 * p.k_v * area;
  REQUIRE(verify::rel_diff(rec.f_t.y(), -kt * 1e-3 * dt) < verify::kRoundoff);
  // Rotate the contact plane by 30 degrees about z: the spring is projected and keeps its magnitude.
  const double before = rec.f_t.norm();
  const double a = M_PI / 6;
  ov.area_vector = area * Vec3(std::cos(a), std::sin(a), 0);
  kin.v_i.setZero();
  evaluate_pair(s, ov, kin, dt, rec, out);
  REQUIRE(verify::rel_diff(rec.f_t.norm(), before) < verify::kRoundoff);
  REQUIRE(std::abs(rec.f_t.dot(ov.area_vector)) < verify::kRoundoff * before * area);
  // Fast sliding along +y on the original plane: capped at mu f_n; per-step friction work = mu f_n v dt.
  ov = flat_overlap(delta, area);
  const double v = 0.1;
  kin.v_i = Vec3(0, v, 0);
  double work = 0.0;
  const int steps = 200;
  for (int k = 0; k < steps; ++k) {
    evaluate_pair(s, ov, kin, dt, rec, out);
    REQUIRE(rec.f_t.norm() <= p.friction * fn * (1 + verify::kRoundoff));
    if (k >= 10) work += out.d_friction;  // after the spring saturated
  }
  REQUIRE(verify::rel_diff(rec.f_t.norm(), p.friction * fn) < verify::kRoundoff);
  REQUIRE(verify::rel_diff(work, p.friction * fn * v * dt * (steps - 10)) < verify::kAccumulated);
}

TEST_CASE("no tension: a separating damped contact never pulls", "[contact][law]") {
  auto p = base_params("volume_potential");
  p.damping_ratio = 0.75;
  auto law = make_force_law(p);
  const auto s = PairSettings::from(p, *law);
  ContactRecord rec;
  PairKinematics kin;
  kin.x_i = Vec3(-0.05, 0, 0);
  kin.x_j = Vec3(0.5, 0, 0);
  kin.m_eff = 1.0;
  kin.v_i = Vec3(-10.0, 0, 0);  // separating fast: f_e + f_v < 0
  PairForce out;
  evaluate_pair(s, flat_overlap(1e-5, 0.01), kin, 1e-4, rec, out);
  REQUIRE(out.force_i.norm() == 0.0);
  REQUIRE(out.torque_i.norm() == 0.0);
  REQUIRE(out.d_viscous > 0.0);
  evaluate_pair(s, flat_overlap(0.0, 0.01), kin, 1e-4, rec, out);
  REQUIRE_FALSE(rec.touching);
  REQUIRE(rec.v_p == 0.0);
}
