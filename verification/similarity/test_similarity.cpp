// Rung `similarity` — Cauchy–Froude similarity of the ridging simulation (paper §2.2.2, Eq. 2–3; MODEL.md §7.4).
//
// Claim: a scene and its exact twin scaled by λ (lengths ×λ, E and all strengths ×λ, velocities ×√λ, G_f ×λ²,
// densities, friction, ratios and g unchanged; the time step follows from the scaled stability estimate ×√λ)
// evolve identically in scaled units: F_λ(δ_λ) = λ³ F_1(δ_1), δ_λ = λ δ_1, t_λ = √λ t_1.
// (a) λ = 4: every scale factor is a power of two (λ, λ² = 16, λ³ = 64, √λ = 2). IEEE-754 addition,
//     multiplication, division and sqrt are correctly rounded, so scaling every input by a power of two scales
//     every intermediate exactly (no overflow/underflow here): the twin must match BIT FOR BIT at every step
//     (F_4 == 64 F_1, identical failure sequence). Dimensionless libm calls (asin of strains, tan of the slope,
//     exp-map of dt·ω) see identical arguments. Any hidden dimensional constant in the code (a tolerance in
//     metres, a velocity threshold in m/s, pow/cbrt of a dimensional value) breaks this.
// (b) λ = 10: factors are not exact, so round-off differs; up to the first fracture the response is smooth and
//     F_10/λ³ must equal F_1 to 1e-9 of the peak force (round-off amplification over ~10³ steps of a
//     well-conditioned elastic-contact response stays many orders below this; a wrong exponent in any scaling is
//     O(1)). After fracture the systems may diverge chaotically; the first failures must still occur in the same
//     beams and order.
// The scene is the small S1-type ridging fixture (verification/ridging/ridging_fixture.hpp), pushed 0.15 m.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ridging_fixture.hpp"

using namespace ridgedem;

namespace {

/// Scales every dimensional input of the ridging parameters by Cauchy–Froude similarity with factor lam;
/// sqrt_lam is passed separately so that λ = 4 uses the exact 2.
scene::RidgingParams scaled(scene::RidgingParams p, double lam, double sqrt_lam) {
  const double L = lam, S = lam;  // lengths; stresses and moduli (M L^-1 T^-2 -> λ^(3-1-1) = λ)
  p.h *= L;
  p.floe_length *= L;
  p.floe_width *= L;
  p.cell_size *= L;
  p.front_amplitude *= L;
  p.front_correlation *= L;
  p.pusher_strip *= L;
  p.rigid_thickness *= L;
  p.rigid_length *= L;
  p.initial_gap *= L;
  p.side_gap *= L;
  p.side_width *= L;
  p.water_level *= L;
  p.material.E *= S;
  p.material.sigma_f *= S;
  p.material.tau_f *= S;
  p.material.G_f *= lam * lam;  // M T^-2 -> λ^(3-1) = λ²
  p.velocity *= sqrt_lam;
  p.contact.plastic_limit *= S;
  // k_v, a_ref and skin are derived in build_ridging from E, the cell size and the tessellation.
  return p;
}

struct Trace {
  std::vector<double> t, F;
  std::vector<std::int32_t> failures;  // beam ids in event order (softening onsets)
  double dt = 0.0;
  double first_failure_time = -1.0;
};

Trace run(const scene::RidgingParams& p, double push) {
  const auto run = verify::start_ridging(p, 0.5);
  const scene::RidgingScene& rs = run->rs;
  integrate::Simulation& sim = *run->sim;
  const scene::RidgeProbe& probe = *run->probe;
  Trace tr;
  tr.dt = sim.dt();
  const double t_end = push / p.velocity;
  while (sim.time() < t_end - 0.5 * sim.dt()) {
    sim.step();
    tr.t.push_back(sim.time());
    tr.F.push_back(probe.ridging_force(sim.system().state));
  }
  for (const auto& e : rs.beams->events()) {
    if (e.kind != bonds::BondEventKind::softening_onset) continue;
    if (tr.first_failure_time < 0) tr.first_failure_time = e.time;
    tr.failures.push_back(e.beam);
  }
  return tr;
}

}  // namespace

TEST_CASE("lambda = 4 twin matches bit for bit", "[similarity]") {
  const auto p1 = verify::small_ridging_params(0.2);
  const auto p4 = scaled(p1, 4.0, 2.0);
  const Trace a = run(p1, 0.15), b = run(p4, 4.0 * 0.15);
  REQUIRE(b.dt == 2.0 * a.dt);
  REQUIRE(a.t.size() == b.t.size());
  std::size_t mismatches = 0, first_bad = a.F.size();
  double fmax = 0.0;
  for (std::size_t k = 0; k < a.F.size(); ++k) {
    fmax = std::max(fmax, std::abs(a.F[k]));
    if (b.F[k] != 64.0 * a.F[k] || b.t[k] != 2.0 * a.t[k]) {
      if (!mismatches) first_bad = k;
      ++mismatches;
    }
  }
  std::printf("similarity λ=4: %zu steps, peak F %.4g N, %zu failures, mismatching steps %zu (first %zu)\n", a.F.size(),
              fmax, a.failures.size(), mismatches, first_bad);
  CHECK(fmax > 0.0);            // the floes met
  CHECK(!a.failures.empty());   // and the ice failed: the comparison covers fracture too
  CHECK(mismatches == 0);
  CHECK(a.failures == b.failures);
}

TEST_CASE("lambda = 10 twin matches to 1e-9 of the peak force up to the first fracture", "[similarity]") {
  const double lam = 10.0;
  const auto p1 = verify::small_ridging_params(0.2);
  const auto p10 = scaled(p1, lam, std::sqrt(lam));
  const Trace a = run(p1, 0.15), b = run(p10, lam * 0.15);
  REQUIRE(a.t.size() == b.t.size());
  REQUIRE(a.first_failure_time > 0.0);
  double fmax = 0.0, err = 0.0;
  for (std::size_t k = 0; k < a.F.size() && a.t[k] < a.first_failure_time; ++k) {
    fmax = std::max(fmax, std::abs(a.F[k]));
    err = std::max(err, std::abs(b.F[k] / (lam * lam * lam) - a.F[k]));
  }
  std::size_t same = 0;
  while (same < std::min(a.failures.size(), b.failures.size()) && a.failures[same] == b.failures[same]) ++same;
  std::printf("similarity λ=10: peak F before fracture %.4g N, max |F10/λ³ − F1| %.3g N (%.3g of peak); "
              "failure order identical for the first %zu of %zu\n",
              fmax, err, fmax > 0 ? err / fmax : 0.0, same, a.failures.size());
  CHECK(fmax > 0.0);
  CHECK(err <= 1e-9 * fmax);
  CHECK(same >= std::min<std::size_t>(5, a.failures.size()));
}
