// Rung `analysis` — the two phases of the F–δ record (Muchow & Polojärvi 2024, Appendix A).
//
// Claim: for a SYNTHETIC record F = F_II·min(δ/δ_I, 1) + noise (analysis/synthetic.hpp) the procedure
//   (set mean → running mean, window w → slopes on Δ intervals → first negligible interval) finds the end of
//   phase I within one slope interval after δ_I (never before it), and F̄_II agrees with F_II within the noise.
// Reference: the closed-form record itself. With white noise of std σ on N samples per repeat and R repeats the
//   phase-II mean has standard error σ/√(N·R); we allow 4 standard errors (a false alarm probability of 6e-5 for
//   a fixed seed, and the seeds are fixed). The std over δ of the set-mean record is σ/√R (sample estimate over
//   N ≈ 600 values: relative error ≈ 1/√(2N) ≈ 3 %; we allow 12 %).
// Sensitivity: a criterion that fired in the rise (or the raw slope without the running mean) would give
//   δ_II < δ_I and fail; a biased mean (e.g. including phase I) would be off by ≫ 4 standard errors.
// Lab-scale windows are the full-scale ones / λ (paper_phase_options(0.1) = 1 m, 2 m); the detection on an
//   upscaled record with full-scale windows gives λ·δ_II (same grid points) and λ³·F̄_II (round-off).
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/phases.hpp"
#include "analysis/synthetic.hpp"
#include "analysis/upscaling.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem::analysis;

namespace {
std::vector<ForceRecord> repeats(double dI, double FII, double sigma, int R, double end = 10.0, double step = 0.01) {
  std::vector<ForceRecord> v;
  for (int k = 0; k < R; ++k) {
    synthetic::ForceSpec s;
    s.delta_end = end;
    s.step = step;
    s.delta_I = dI;
    s.F_II = FII;
    s.noise = sigma;
    s.seed = 100 + k;
    s.meta.set = "S1";
    v.push_back(synthetic::force_record(s));
  }
  return v;
}
}  // namespace

TEST_CASE("phase change found within one slope interval (lab scale, paper windows / lambda)", "[analysis][phases]") {
  const PhaseOptions opt = paper_phase_options(0.1);  // 1 m running mean, 2 m intervals
  REQUIRE(opt.running_window == Approx(1.0));
  REQUIRE(opt.slope_interval == Approx(2.0));
  for (double dI : {4.0, 3.0, 4.7, 5.5}) {
    const double FII = 1000, sigma = 60;
    const auto recs = repeats(dI, FII, sigma, 5, 14.0);
    const auto pa = analyse_phases(recs, opt);
    INFO("delta_I = " << dI << ", delta_II = " << pa.phase.delta_II << ", " << pa.phase.criterion_text);
    REQUIRE(pa.phase.found);
    CHECK(pa.phase.delta_II >= dI - 1e-9);
    CHECK(pa.phase.delta_II <= dI + opt.slope_interval + 1e-9);
    // F_II over delta >= delta_II of the set mean: standard error sigma / sqrt(N R).
    std::size_t N = 0;
    for (double d : recs[0].delta) N += d >= pa.phase.delta_II;
    const double se = sigma / std::sqrt(static_cast<double>(N) * 5);
    CHECK(std::abs(pa.phase.F_II - FII) < 4 * se);
    CHECK(pa.phase.F_II_std_delta == Approx(sigma / std::sqrt(5.0)).epsilon(0.12));
    // Per-repeat statistics: each repeat's std over delta is sigma (N ~ 800: 3 %; allow 10 %).
    REQUIRE(pa.phase.repeat_std.size() == 5);
    for (double s : pa.phase.repeat_std) CHECK(s == Approx(sigma).epsilon(0.10));
    CHECK(pa.phase.F_std_II_mean == Approx(sigma).epsilon(0.10));
    // Spread of the repeat means: sigma/sqrt(N); with 5 repeats the sample std scatters by ~35 %: only a band.
    CHECK(pa.phase.F_II_std_repeats < 3 * sigma / std::sqrt(static_cast<double>(N)));
  }
}

TEST_CASE("the paper's lab-scale example: ramp to 4 m gives delta_II = 4 m", "[analysis][phases]") {
  // Ramp ends exactly on an interval boundary: [4, 6] is the first flat interval.
  const auto pa = analyse_phases(repeats(4.0, 500, 20, 5), paper_phase_options(0.1));
  REQUIRE(pa.phase.found);
  CHECK(pa.phase.delta_II == Approx(4.0).margin(1e-12));
  CHECK(pa.phase.reference_slope == Approx(500.0 / 4.0).epsilon(0.15));
}

TEST_CASE("relative-change criterion also finds the phase change", "[analysis][phases]") {
  PhaseOptions opt = paper_phase_options(0.1);
  opt.criterion = PhaseCriterion::relative_change;
  opt.fraction = 0.05;
  const auto pa = analyse_phases(repeats(4.7, 800, 40, 5, 14.0), opt);
  REQUIRE(pa.phase.found);
  CHECK(pa.phase.delta_II >= 4.7);
  CHECK(pa.phase.delta_II <= 4.7 + 2.0 + 1e-9);
}

TEST_CASE("noise-free ramp: running mean and slopes are exact", "[analysis][phases]") {
  // F = 100 δ on a uniform grid: a centred running mean of a linear function is the function itself away from the
  // ends (round-off of an O(100)-term sum), so the interior interval slopes are 100 N/m.
  auto r = repeats(20.0, 2000, 0, 1, 20.0, 0.01);
  const auto R = running_mean(r[0].delta, r[0].F, 1.0);
  for (std::size_t i = 100; i + 100 < R.size(); i += 37)
    CHECK(std::abs(R[i] - r[0].F[i]) < ridgedem::verify::kAccumulated * 2000 * 10);
  const auto pa = analyse_phases(r, paper_phase_options(0.1));
  for (std::size_t k = 1; k + 1 < pa.intervals.size(); ++k)
    CHECK(pa.intervals[k].slope == Approx(100.0).epsilon(1e-10));
  CHECK_FALSE(pa.phase.found);  // a pure ramp has no second phase
}

TEST_CASE("set mean of repeats on a common grid", "[analysis][phases]") {
  // Two records sampled differently, F = 2δ and 4δ: the mean on any grid is 3δ exactly (linear interpolation
  // of linear functions), the sample std |4δ−2δ|/√2 = √2 δ.
  ForceRecord a, b;
  for (int i = 0; i <= 100; ++i) { a.delta.push_back(0.1 * i); a.F.push_back(2 * 0.1 * i); }
  for (int i = 0; i <= 30; ++i) { b.delta.push_back(0.3 * i + 0.05); b.F.push_back(4 * (0.3 * i + 0.05)); }
  const auto m = set_mean({a, b}, 0.25);
  REQUIRE(m.delta.front() == Approx(0.05));
  REQUIRE(m.delta.back() <= 9.05 + 1e-12);
  for (std::size_t i = 0; i < m.delta.size(); ++i) {
    CHECK(m.mean[i] == Approx(3 * m.delta[i]).epsilon(1e-12));
    CHECK(m.std[i] == Approx(std::sqrt(2.0) * m.delta[i]).epsilon(1e-12));
  }
}

TEST_CASE("full-scale analysis of an upscaled lab record: delta_II x lambda, F_II x lambda^3", "[analysis][phases]") {
  const auto lab = repeats(4.0, 300, 15, 5);
  std::vector<ForceRecord> fs;
  for (const auto& r : lab) fs.push_back(upscale(r, 10.0));
  const auto a = analyse_phases(lab, paper_phase_options(0.1));
  const auto b = analyse_phases(fs, paper_phase_options(1.0));
  REQUIRE(a.phase.found);
  REQUIRE(b.phase.found);
  CHECK(b.phase.delta_II == Approx(10 * a.phase.delta_II).epsilon(1e-12));
  CHECK(b.phase.F_II == Approx(1000 * a.phase.F_II).epsilon(1e-12));
  CHECK(b.phase.F_II_std_delta == Approx(1000 * a.phase.F_II_std_delta).epsilon(1e-10));
}

TEST_CASE("imposed phase start", "[analysis][phases]") {
  PhaseOptions opt = paper_phase_options(0.1);
  opt.fixed_start = 6.0;
  const auto pa = analyse_phases(repeats(4.0, 300, 0, 2), opt);
  REQUIRE(pa.phase.imposed);
  CHECK(pa.phase.delta_II == 6.0);
  CHECK(pa.phase.F_II == Approx(300).epsilon(1e-12));
}

TEST_CASE("the running mean leaves slope s*w/(8*Delta) in the first flat interval (why fraction = 0.15)", "[analysis][phases]") {
  // Noise-free ramp of slope s = 250 N/m to delta_I = 4 m. The centred 1 m window at delta = 4 m averages the
  // ramp's last 0.5 m and the plateau's first 0.5 m: deficit s*w/8 (triangle area / w); at 6 m the deficit is 0.
  // Slope of [4, 6] m = s*w/(8*2 m) = s/16. The discrete window (101 samples) matches to O(step/w) = 1 %.
  const auto pa = analyse_phases(repeats(4.0, 1000, 0, 1), paper_phase_options(0.1));
  REQUIRE(pa.intervals.size() >= 3);
  CHECK(pa.intervals[2].start == Approx(4.0));
  CHECK(pa.intervals[2].slope == Approx(250.0 / 16).epsilon(0.02));
  CHECK(pa.phase.delta_II == Approx(4.0));
  // The steepest interval, [2, 4] m, loses the same s/16 at its upper end: s_ref = 15 s/16.
  CHECK(pa.phase.reference_slope == Approx(250.0 * 15 / 16).epsilon(0.01));
}
