// Rung `beam` — cantilevers of rigid particles joined by co-rotational Timoshenko beams, solved quasi-statically
// by dynamic relaxation (bonds/dynamic_relaxation.hpp).
//
// Claims and references:
// 1. Stubby cantilever (length/depth = 2, one beam and a chain of four), tip load P: the tip deflection is
//    Timoshenko's delta = P L^3/(3 E I) + P L/(kappa G A) (Timoshenko & Gere 1972), where the shear term is ~16 %
//    of the total, so the Euler-Bernoulli value P L^3/(3EI) lies far outside the band: the test fails if shear is
//    missing or wrong. The two-node Timoshenko element with Phi is exact for end loads, hence a chain of any N
//    reproduces delta exactly (and the tip rotation P L^2/(2EI)).
// 2. Slender cantilever (L/h = 20), N = 1, 2, 4, 8: exact per element, as in 1.
// 3. Uniform load q lumped at the nodes (q Le inside, q Le/2 at the tip): delta = q L^4/(8EI) + q L^2/(2 kappa G A);
//    lumping drops the consistent nodal moments, whose only uncancelled part is -q Le^2/12 at the tip, so the error
//    is q L^4/(24 E I N^2) exactly: observed order 2 (band +-0.1) and a ceiling.
// 4. Large deflection (tip load P L^2/(EI) = 3, tip rotation ~ 60 deg): tip displacement against Reissner's
//    geometrically exact (extensible, shearable) elastica integrated by RK4 with shooting (Reissner 1972; the
//    continuum limit of co-rotational Timoshenko elements). Observed order 2 (band +-0.2) and a ceiling.
// Tolerances: small-load cases (delta/L ~ 1e-4) are linear to (delta/L)^2 ~ 1e-8, and dynamic relaxation stops
// at a relative residual 1e-10 or at the round-off floor of the beam forces (~ ulp(x) k_ax per particle, since
// positions are absolute). That floor (~1e-7 N here) times the tip compliance L^3/(3EI) leaves ~1e-6 of the
// deflection: kExactTol = 2e-6 on results that are exact in theory (the Euler-Bernoulli value is 16 % off).
// Gnuplot: plot 'elastica.dat' u (log($1)):(log($2)) — not needed for pass/fail.
#include <catch2/catch.hpp>

#include <array>
#include <functional>

#include "beam_fixtures.hpp"
#include "bonds/dynamic_relaxation.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {

constexpr double kExactTol = 2e-6;

struct TipResult {
  Vec3 disp;
  double rot;  // rotation about e2 (-y for a chain along x with e3 = z)
  bonds::RelaxationResult dr;
};

/// Cantilever along x (e3 = z), clamped at particle 0, nodal loads `loads` (size n+1) in z.
TipResult solve_cantilever(int n, double L, double b, double h, const std::vector<double>& loads_z,
                           double tol = 1e-10) {
  Chain c = straight_chain(n, L / n, b, h, test_material(), 900.0, true);
  bonds::BeamSet set(c.beams, c.s, elastic_options());
  bonds::RelaxationProblem pb;
  pb.force.assign(c.s.size(), Vec3::Zero());
  for (int k = 0; k <= n; ++k) pb.force[k] = Vec3(0, 0, loads_z[k]);
  bonds::RelaxationOptions opt;
  opt.tolerance = tol;
  const Vec3 x_tip0 = c.s.x[n];
  TipResult r;
  r.dr = bonds::relax(c.s, set, pb, opt);
  r.disp = c.s.x[n] - x_tip0;
  const Vec3 t = c.s.q[n] * Vec3::UnitX();
  r.rot = std::atan2(t.z(), t.x());
  return r;
}

std::vector<double> tip_load(int n, double P) {
  std::vector<double> f(n + 1, 0.0);
  f[n] = P;
  return f;
}

double timoshenko_tip(double P, double L, double b, double h) {
  const auto m = test_material();
  const auto s = bonds::BeamSection::rectangle(b, h);
  const double G = m.E / (2 * (1 + m.nu));
  return P * L * L * L / (3 * m.E * s.I2) + P * L / (G * s.As);
}

/// Reissner's elastica of a cantilever along x under a dead tip load P along +z: state (theta, m, x, z).
struct Elastica {
  double x, z, theta;
};
Elastica reissner_elastica(double P, double L, double EI, double EA, double GAs) {
  const int steps = 4000;
  auto rhs = [&](const std::array<double, 4>& y) {
    const double th = y[0], m = y[1];
    const double eps = P * std::sin(th) / EA, gam = P * std::cos(th) / GAs;
    const double xp = (1 + eps) * std::cos(th) - gam * std::sin(th);
    const double zp = (1 + eps) * std::sin(th) + gam * std::cos(th);
    return std::array<double, 4>{m / EI, -P * xp, xp, zp};
  };
  auto shoot = [&](double m0, std::array<double, 4>& y) {
    y = {0.0, m0, 0.0, 0.0};
    const double ds = L / steps;
    for (int i = 0; i < steps; ++i) {
      auto k1 = rhs(y);
      std::array<double, 4> t;
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * ds * k1[j];
      auto k2 = rhs(t);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * ds * k2[j];
      auto k3 = rhs(t);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + ds * k3[j];
      auto k4 = rhs(t);
      for (int j = 0; j < 4; ++j) y[j] += ds / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return y[1];  // m(L), must vanish
  };
  double lo = 0.0, hi = 1.2 * P * L;
  std::array<double, 4> y;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (shoot(mid, y) > 0 ? hi : lo) = mid;
  }
  shoot(0.5 * (lo + hi), y);
  return {y[2], y[3], y[0]};
}

}  // namespace

TEST_CASE("stubby cantilever L/h = 2: Timoshenko deflection, Euler-Bernoulli rejected", "[beam][cantilever]") {
  const double h = 0.1, b = 0.1, L = 2 * h;
  const auto s = bonds::BeamSection::rectangle(b, h);
  const double E = test_material().E;
  const double P = 1e-4 * L / (L * L * L / (3 * E * s.I2));  // delta / L ~ 1e-4: linear regime
  const double dT = timoshenko_tip(P, L, b, h);
  const double dEB = P * L * L * L / (3 * E * s.I2);
  INFO("shear share of the deflection " << 1 - dEB / dT);
  REQUIRE(1 - dEB / dT > 0.15);
  for (int n : {1, 4}) {
    const TipResult r = solve_cantilever(n, L, b, h, tip_load(n, P));
    REQUIRE(r.dr.converged);
    CHECK(r.disp.z() == Approx(dT).epsilon(kExactTol));
    CHECK(std::abs(r.disp.z() - dEB) / dT > 0.1);  // Euler-Bernoulli far outside the band
    CHECK(r.rot == Approx(P * L * L / (2 * E * s.I2)).epsilon(kExactTol));
  }
}

TEST_CASE("slender cantilever L/h = 20: exact for every N", "[beam][cantilever]") {
  const double h = 0.05, b = 0.08, L = 20 * h;
  const auto s = bonds::BeamSection::rectangle(b, h);
  const double E = test_material().E;
  const double P = 1e-4 * L / (L * L * L / (3 * E * s.I2));
  const double dT = timoshenko_tip(P, L, b, h);
  for (int n : {1, 2, 4, 8}) {
    const TipResult r = solve_cantilever(n, L, b, h, tip_load(n, P));
    REQUIRE(r.dr.converged);
    INFO("N = " << n << " iterations " << r.dr.iterations);
    CHECK(r.disp.z() == Approx(dT).epsilon(kExactTol));
  }
}

TEST_CASE("uniform load lumped at the particles: second-order convergence", "[beam][cantilever]") {
  const double h = 0.05, b = 0.08, L = 20 * h;
  const auto s = bonds::BeamSection::rectangle(b, h);
  const auto m = test_material();
  const double G = m.E / (2 * (1 + m.nu));
  const double EI = m.E * s.I2;
  const double q = 1e-4 * L / (L * L * L * L / (8 * EI));  // [N/m]
  const double ref = q * L * L * L * L / (8 * EI) + q * L * L / (2 * G * s.As);
  std::vector<double> hs, errs;
  for (int n : {2, 4, 8, 16}) {
    std::vector<double> f(n + 1, q * L / n);
    f[0] = 0.0;
    f[n] = 0.5 * q * L / n;
    const TipResult r = solve_cantilever(n, L, b, h, f, 1e-13);
    REQUIRE(r.dr.converged);
    INFO("N = " << n << " at round-off " << r.dr.at_roundoff << " residual " << r.dr.residual << " iterations " << r.dr.iterations);
    const double err = std::abs(r.disp.z() - ref) / ref;
    // The lumping error is known in closed form: q L^4 / (24 E I N^2).
    CHECK(r.disp.z() == Approx(ref + q * L * L * L * L / (24 * EI * n * n)).epsilon(kExactTol));
    hs.push_back(1.0 / n);
    errs.push_back(err);
  }
  for (std::size_t k = 1; k < hs.size(); ++k) CHECK(observed_order(errs[k - 1], errs[k]) == Approx(2.0).margin(0.1));
  CHECK(errs.back() < 1.5e-3);  // closed form: 1/(3 N^2) of the bending part = 1.3e-3 at N = 16
}

TEST_CASE("large-deflection cantilever against Reissner's elastica", "[beam][cantilever]") {
  const double h = 0.01, b = 0.02, L = 100 * h;
  const auto s = bonds::BeamSection::rectangle(b, h);
  const auto m = test_material();
  const double G = m.E / (2 * (1 + m.nu));
  const double EI = m.E * s.I2;
  const double P = 3.0 * EI / (L * L);
  const Elastica ref = reissner_elastica(P, L, EI, m.E * s.A, G * s.As);
  INFO("elastica tip: x = " << ref.x << " z = " << ref.z << " theta = " << ref.theta);
  REQUIRE(ref.theta > 0.9);  // a genuinely large rotation (> 50 deg)
  std::vector<double> errs;
  for (int n : {8, 16, 32}) {
    const TipResult r = solve_cantilever(n, L, b, h, tip_load(n, P), 1e-11);
    REQUIRE(r.dr.converged);
    const double ex = (L + r.disp.x()) - ref.x, ez = r.disp.z() - ref.z;
    const double err = std::hypot(ex, ez) / L;
    INFO("N = " << n << " err " << err << " iterations " << r.dr.iterations);
    CHECK(err < 2e-2);
    errs.push_back(err);
  }
  for (std::size_t k = 1; k < errs.size(); ++k) CHECK(observed_order(errs[k - 1], errs[k]) == Approx(2.0).margin(0.2));
  CHECK(errs.back() < 1e-3);
}
