// Rung `similarity`, label `long` (not run by CI) — second-phase statistics at both scales.
//
// Claim: after fracture the lab-scale scene and its exact Cauchy–Froude twin (λ = 10, everything scaled, no
// exceptions) diverge chaotically from round-off, but they are the same physical system, so their ridging-force
// STATISTICS agree in scaled units: the mean force over the late part of the push, F̄ (the paper's second-phase
// mean, App. A), satisfies F̄_10/λ³ = F̄_1 within the statistical error of the two records, and so does the
// standard deviation of F in that window. This is what the short `similarity` rung cannot show (it stops at the
// first fractures), and what the paper relies on when it upscales lab records (Eq. 3).
// Scene: the small S1-type ridging fixture (verification/ridging/ridging_fixture.hpp) made 3 m long and pushed
// 2 m at 0.2 m/s; "late part" = δ ∈ [1.0, 2.0] m (the keel of this 1 m wide scene stops deepening after about
// 0.5–0.8 m; the window is stated, not detected, so the test does not depend on the phase detector).
// Reference: the lab record itself (similarity is a property of the equations; there is no closed form for F̄).
// Tolerance: the standard error of each mean is estimated by batch means (10 batches of 0.1 m, longer than the
// force correlation length of a few cell sizes); the twins must agree within 4 combined standard errors
// (a 4σ band: a false alarm has probability ~6e-5 per run if the batches are independent). A wrong exponent in
// the force or length scaling (F × λ³, δ × λ) shifts F̄ by a factor λ^(1/2) or more (≥ 3×), far outside the
// band; a wrong material scaling (E, σ_f, G_f) changes F̄ by amounts this statistic may not resolve — the short
// `similarity` rung tests those bit for bit. The standard deviations are compared within a factor 2: with ~10
// effective samples per record (the batches) the ratio of two sample variances follows F(9, 9), whose 97.5 %
// quantile is 4.03, i.e. a standard-deviation ratio of 2.0.
// Measured (commit of this file, 1 thread, 53 s): lab F̄ = 117.6 ± 4.4 N (sd 24 N, 315 beams broken), full scale
// /λ³ 112.7 ± 6.6 N (sd 32.5 N, 330 broken): difference −4.9 N within the 31.6 N band.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ridging_fixture.hpp"

using namespace ridgedem;

namespace {

scene::RidgingParams scaled(scene::RidgingParams p, double lam) {
  const double s = std::sqrt(lam);
  for (double* L : {&p.h, &p.floe_length, &p.floe_width, &p.cell_size, &p.front_amplitude, &p.front_correlation,
                    &p.pusher_strip, &p.rigid_thickness, &p.rigid_length, &p.initial_gap, &p.side_gap, &p.side_width,
                    &p.water_level})
    *L *= lam;
  p.material.E *= lam;
  p.material.sigma_f *= lam;
  p.material.tau_f *= lam;
  p.material.G_f *= lam * lam;
  p.velocity *= s;
  p.contact.plastic_limit *= lam;
  return p;
}

struct Stats {
  double mean = 0.0, stderr_mean = 0.0, sd = 0.0;
  std::size_t samples = 0, broken = 0;
};

/// Runs the scene to `push` and returns the statistics of F over δ ∈ [d0, d1] (lab units after dividing F by
/// `force_scale` and δ by `length_scale`), sampled every step.
Stats run(const scene::RidgingParams& p, double push, double d0, double d1, double length_scale, double force_scale) {
  integrate::System sys = verify::empty_system();
  sys.environment.water.level = p.water_level;
  const auto run = verify::start_ridging(p, 0.8, std::move(sys));
  const scene::RidgingScene& rs = run->rs;
  integrate::Simulation& sim = *run->sim;
  const scene::RidgeProbe& probe = *run->probe;
  constexpr int kBatches = 10;
  std::vector<double> batch_sum(kBatches, 0.0), batch_n(kBatches, 0.0);
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  const double t_end = push / p.velocity;
  while (sim.time() < t_end - 0.5 * sim.dt()) {
    sim.step();
    const double d = probe.delta(sim.time()) / length_scale;
    if (d < d0 || d > d1) continue;
    const double F = probe.ridging_force(sim.system().state) / force_scale;
    const int b = std::min(kBatches - 1, static_cast<int>((d - d0) / (d1 - d0) * kBatches));
    batch_sum[b] += F;
    batch_n[b] += 1.0;
    sum += F;
    sum2 += F * F;
    ++n;
  }
  Stats s;
  s.samples = n;
  s.mean = sum / n;
  s.sd = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  double v = 0.0;
  for (int b = 0; b < kBatches; ++b) v += std::pow(batch_sum[b] / batch_n[b] - s.mean, 2);
  s.stderr_mean = std::sqrt(v / (kBatches - 1) / kBatches);
  for (std::size_t b = 0; b < rs.beams->size(); ++b) s.broken += rs.beams->state(b) == bonds::BondState::broken;
  return s;
}

}  // namespace

TEST_CASE("second-phase force statistics agree at lab and full scale (lambda = 10)", "[similarity][long]") {
  const double lam = 10.0;
  auto p1 = verify::small_ridging_params(0.2);
  p1.floe_length = 3.0;
  p1.rigid_length = 2.5;
  const auto p10 = scaled(p1, lam);
  const double push = 2.0, d0 = 1.0, d1 = 2.0;
  const Stats a = run(p1, push, d0, d1, 1.0, 1.0);
  const Stats b = run(p10, lam * push, d0, d1, lam, lam * lam * lam);
  const double band = 4.0 * std::hypot(a.stderr_mean, b.stderr_mean);
  std::printf("second phase (delta %.1f-%.1f m lab units): lab F = %.4g +- %.2g N (sd %.3g, %zu samples, %zu broken); "
              "full/lambda^3 F = %.4g +- %.2g N (sd %.3g, %zu broken); difference %.3g N, 4-sigma band %.3g N\n",
              d0, d1, a.mean, a.stderr_mean, a.sd, a.samples, a.broken, b.mean, b.stderr_mean, b.sd, b.broken,
              b.mean - a.mean, band);
  REQUIRE(a.samples > 1000);
  REQUIRE(a.mean > 0.0);       // the floe is being ridged
  REQUIRE(a.broken > 20);      // in the rubble-producing regime, not elastic
  CHECK(std::abs(b.mean - a.mean) <= band);
  CHECK(b.sd / a.sd < 2.0);
  CHECK(a.sd / b.sd < 2.0);
}
