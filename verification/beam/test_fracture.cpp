// Rung `beam` — beam failure and cohesive softening (MODEL.md §3).
//
// Claims and references:
// 1. A beam pulled apart quasi-statically (displacement control, all other DOFs held) follows the linear
//    cohesive law exactly: N = E A u / L0 up to sigma_f A at u0 = sigma_f L0/E, then
//    N = sigma_f A (1 - (u - u0)/w_c), broken at u0 + w_c with w_c = 2 G_f/sigma_f - u0, and the energy ledger's
//    fracture entry is exactly G_f A (softening_linear_cohesive.cpp). The external work (trapezoid of the sampled
//    N-u curve, exact for a piecewise-linear curve whose kinks are sample points) is G_f A too, and the ledger is
//    step-size independent (proportional path, softening_law.hpp). No snap-back: N(u) is single-valued, its
//    softening slope is -sigma_f A / w_c (finite). With include_elastic = 0 the total is G_f A + sigma_f u0 A / 2.
// 2. Onset in pure tension at sigma = sigma_f; in pure shear (torsion with with_torsion = 1) at tau = tau_f;
//    in a mixed state (stretch + clamped-guided transverse offset) on the criterion surface F(sigma, tau) = 0,
//    with the stresses from the closed-form Timoshenko end forces (N = EA u/L, M = 6EI w/(L^2(1+Phi)),
//    V = 2M/L), independent of the code's stress routine.
// 3. Criterion functions: s = 1 on the surface, degree-1 homogeneity, compression raises the shear capacity
//    (parabola), tension/shear shares add to one; the failure log records time, beam, position and mode.
// Tolerances: the pull is linear algebra on one beam, but the prescribed positions carry ulp(x) ~ 3e-17 m against
// u0 = 1.5e-5 m, a strain error ~2e-12: kPull = 1e-10 relative to sigma_f A. The break sample u0 + w_c may land a
// rounding error short of w = w_c, so "broken" is asserted at the first sample beyond it with N(u0 + w_c) ~ 0. Mixed onset: the
// co-rotational coupling adds w^2/(2L) to the stretch, ~1e-4 relative here, so the onset load factor is
// bracketed at +-1e-3.
#include <catch2/catch.hpp>

#include <cmath>

#include "beam_fixtures.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {

constexpr double kPull = 1e-10;

struct PullResult {
  std::vector<double> u, N;
  double fracture = 0.0, work = 0.0, u_break = -1.0;
  std::vector<bonds::BondEvent> events;
};

/// One beam along x, particle 0 fixed, particle 1 displaced along x in the given increments (both held fixed
/// in every other DOF); returns the axial force history and energies.
PullResult pull(const std::vector<double>& us, const bonds::BeamMaterial& mat, const bonds::ParameterMap& soft = {}) {
  Chain c = straight_chain(1, 0.15, 0.12, 0.1, mat, 900, true);
  c.s.motion[1] = Motion::fixed;
  bonds::BeamSetOptions o;
  o.softening_params = soft;
  bonds::BeamSet set(c.beams, c.s, o);
  PullResult r;
  const Vec3 x1 = c.s.x[1];
  double prevN = 0.0, prevu = 0.0;
  for (std::size_t k = 0; k < us.size(); ++k) {
    c.s.x[1] = x1 + Vec3(us[k], 0, 0);
    ForceContext ctx;
    ctx.time = 1e-3 * k;
    ctx.step = k;
    beam_loads(set, c.s);
    const double N = -c.s.force[1].x();  // tension pulls particle 1 back
    r.u.push_back(us[k]);
    r.N.push_back(N);
    r.work += 0.5 * (N + prevN) * (us[k] - prevu);
    prevN = N;
    prevu = us[k];
    if (r.u_break < 0 && set.state(0) == bonds::BondState::broken) r.u_break = us[k];
  }
  EnergyLedger L;
  set.add_to_ledger(L);
  r.fracture = L.fracture;
  r.events = set.events();
  return r;
}

std::vector<double> pull_path(double u0, double wc, int n1, int n2) {
  std::vector<double> us;
  for (int k = 0; k <= n1; ++k) us.push_back(u0 * k / n1);
  for (int k = 1; k <= n2; ++k) us.push_back(u0 + wc * k / n2);
  us.push_back(u0 + 1.2 * wc);
  return us;
}

}  // namespace

TEST_CASE("quasi-static pull: linear cohesive law, fracture energy exactly G_f A", "[beam][fracture]") {
  const double sigma_f = 1e5;             // [Pa]
  const auto mat0 = test_material(sigma_f, 0.0);
  const double L0 = 0.15, A = 0.12 * 0.1;
  const double u0 = sigma_f * L0 / mat0.E;
  const double G_f = 3.0 * sigma_f * u0;  // [J/m^2], well above sigma_f u0 / 2
  const auto mat = test_material(sigma_f, G_f);
  const double wc = 2 * G_f / sigma_f - u0;
  const double F = sigma_f * A;

  for (auto [n1, n2] : {std::pair{10, 40}, std::pair{1, 3}, std::pair{3, 1}}) {
    const PullResult r = pull(pull_path(u0, wc, n1, n2), mat);
    INFO("steps " << n1 << " + " << n2);
    // Peak at onset, exactly sigma_f A; elastic branch E A u / L0.
    CHECK(r.N[n1] == Approx(F).epsilon(kPull));
    for (int k = 0; k <= n1; ++k) CHECK(std::abs(r.N[k] - mat.E * A * r.u[k] / L0) < kPull * F);
    // Softening branch on the linear law; single-valued, monotone, slope -F/wc.
    for (std::size_t k = n1 + 1; k < r.u.size(); ++k) {
      const double expect = std::max(0.0, F * (1 - (r.u[k] - u0) / wc));
      CHECK(std::abs(r.N[k] - expect) < kPull * F);
      CHECK(r.N[k] <= r.N[k - 1] + kPull * F);
    }
    CHECK(r.u_break >= u0 + wc * (1 - kPull));
    CHECK(r.u_break <= u0 + 1.2 * wc);
    // Energy: ledger exactly G_f A, external work too (kinks at samples).
    CHECK(r.fracture == Approx(G_f * A).epsilon(kPull));
    CHECK(r.work == Approx(G_f * A).epsilon(kPull));
    // Log: onset in tension at the face centroid, then broken.
    REQUIRE(r.events.size() == 2);
    CHECK(r.events[0].kind == bonds::BondEventKind::softening_onset);
    CHECK(r.events[0].mode == bonds::FailureMode::tension);
    CHECK(r.events[0].tension_share == Approx(1.0));
    CHECK(r.events[1].kind == bonds::BondEventKind::broken);
    CHECK(r.events[0].position.x() == Approx(0.5 * L0));
  }
  // Softening-only reading of G_f: total = G_f A + sigma_f u0 A / 2.
  const double wc2 = 2 * G_f / sigma_f;
  const PullResult r2 = pull(pull_path(u0, wc2, 5, 20), mat, {{"include_elastic", 0.0}});
  CHECK(r2.fracture == Approx(G_f * A + 0.5 * sigma_f * u0 * A).epsilon(kPull));
  CHECK(r2.u_break >= u0 + wc2 * (1 - kPull));
}

TEST_CASE("fracture energy below the onset energy is rejected (would snap back)", "[beam][fracture]") {
  const double sigma_f = 1e5;
  const double u0 = sigma_f * 0.15 / test_material().E;
  Chain c = straight_chain(1, 0.15, 0.12, 0.1, test_material(sigma_f, 0.4 * sigma_f * u0), 900, true);
  CHECK_THROWS_AS(bonds::BeamSet(c.beams, c.s), InputError);
}

TEST_CASE("criterion functions", "[beam][fracture]") {
  auto para = bonds::criterion_registry().create("schreyer_parabola");
  auto ell = bonds::criterion_registry().create("elliptic");
  CHECK(para->ratio(1, 0) == Approx(1));
  CHECK(para->ratio(0, 1) == Approx(1));
  CHECK(para->ratio(-5, 0) == 0.0);
  CHECK(ell->ratio(1, 0) == Approx(1));
  CHECK(ell->ratio(0, 1) == Approx(1));
  CHECK(ell->ratio(-3, 0) == 0.0);
  // Compression raises the shear capacity of the parabola: tau_max = tau_f sqrt(1 + |sigma|/sigma_f).
  CHECK(para->ratio(-3, 2.0) == Approx(1.0).epsilon(kRoundoff));
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const double sn = rng.uniform(-2, 2), tn = rng.uniform(0, 2), lam = rng.uniform(0.1, 10);
    const double s = para->ratio(sn, tn);
    if (s > 0) {
      CHECK((tn / s) * (tn / s) + sn / s - 1 == Approx(0.0).margin(kRoundoff));  // on the surface F = 0
      const auto sh = para->shares(sn, tn);
      CHECK(sh.tension + sh.shear == Approx(1.0).epsilon(kRoundoff));
    }
    CHECK(para->ratio(lam * sn, lam * tn) == Approx(lam * s).epsilon(kRoundoff));
    const double se = ell->ratio(sn, tn);
    if (se > 0) CHECK(std::pow(std::max(sn, 0.0) / se, 2) + std::pow(tn / se, 2) == Approx(1.0).epsilon(kRoundoff));
  }
  CHECK_THROWS_AS(bonds::criterion_registry().create("no_such_law"), InputError);
}

TEST_CASE("pure shear onset at tau_f (torsion)", "[beam][fracture]") {
  const double sigma_f = 1e5;
  Chain c = straight_chain(1, 0.15, 0.12, 0.1, test_material(sigma_f, 1.0), 900, true);
  c.s.motion[1] = Motion::fixed;
  const auto& bm = c.beams[0];
  const double phi_c = sigma_f * bm.sec.WT * bm.L0 / (bm.G * bm.sec.J);  // tau = G J phi/L0 / WT = tau_f
  for (double f : {1 - 1e-9, 1 + 1e-9}) {
    bonds::BeamSetOptions o;
    o.criterion_params = {{"with_torsion", 1.0}};
    bonds::BeamSet set(c.beams, c.s, o);
    ParticleState s = c.s;
    s.q[1] = Quat(Eigen::AngleAxisd(f * phi_c, Vec3::UnitX()));
    beam_loads(set, s);
    if (f < 1) {
      CHECK(set.state(0) == bonds::BondState::intact);
    } else {
      CHECK(set.state(0) == bonds::BondState::softening);
      REQUIRE(set.events().size() == 1);
      CHECK(set.events()[0].mode == bonds::FailureMode::shear);
      CHECK(set.events()[0].shear_share == Approx(1.0).epsilon(1e-6));
    }
  }
}

TEST_CASE("mixed-mode onset lies on the criterion surface", "[beam][fracture]") {
  const double sigma_f = 1e5;
  const double L = 0.1, b = 0.12, h = 0.1;
  const auto mat = test_material(sigma_f, 1.0);
  Chain c = straight_chain(1, L, b, h, mat, 900, true);
  c.s.motion[1] = Motion::fixed;
  const auto& bm = c.beams[0];
  const auto sec = bm.sec;
  for (double mix : {0.2, 1.0, 5.0}) {  // transverse offset w = mix * u
    // Closed form per unit stretch u = 1: sigma and tau at the ends of a clamped-guided beam.
    const double u = 1.0, w = mix * u;
    const double N = mat.E * sec.A * u / L;
    const double M = 6 * mat.E * sec.I2 * w / (L * L * (1 + bm.phi2));
    const double V = 2 * M / L;
    const double sn = (N / sec.A + M / sec.W2) / sigma_f, tn = (V / sec.A) / sigma_f;
    const double s1 = 0.5 * (sn + std::sqrt(sn * sn + 4 * tn * tn));
    const double lam = 1.0 / s1;  // onset load factor
    for (double f : {1 - 1e-3, 1 + 1e-3}) {
      bonds::BeamSet set(c.beams, c.s, bonds::BeamSetOptions{});
      ParticleState s = c.s;
      s.x[1] += f * lam * Vec3(u, 0, w);
      beam_loads(set, s);
      INFO("mix " << mix << " factor " << f);
      if (f < 1) {
        CHECK(set.state(0) == bonds::BondState::intact);
      } else {
        CHECK(set.state(0) == bonds::BondState::softening);
        REQUIRE(set.events().size() == 1);
        CHECK(set.events()[0].tension_share == Approx(sn / s1).epsilon(1e-2));
        CHECK(set.events()[0].mode == (sn / s1 >= 0.9 ? bonds::FailureMode::tension : bonds::FailureMode::mixed));
      }
    }
  }
}

TEST_CASE("softening makes the pair a contact candidate", "[beam][fracture]") {
  const double sigma_f = 1e5;
  const double u0 = sigma_f * 0.15 / test_material().E;
  Chain c = straight_chain(1, 0.15, 0.12, 0.1, test_material(sigma_f, 3 * sigma_f * u0), 900, true);
  bonds::BeamSet set(c.beams, c.s);
  CHECK(set.excludes_contact(0, 1));
  CHECK(set.excludes_contact(1, 0));
  c.s.x[1].x() += 1.5 * u0;
  beam_loads(set, c.s);
  CHECK(set.state(0) == bonds::BondState::softening);
  CHECK_FALSE(set.excludes_contact(0, 1));
}
