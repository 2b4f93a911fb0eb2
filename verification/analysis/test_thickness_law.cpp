// Rung `analysis` — the thickness law F̄_II/L against h (Muchow & Polojärvi 2024 §4, Fig. 7).
//
// Claims and references:
// (1) Pearson r against its closed form: for y = a x + b + e with e orthogonal to 1 and x (constructed by
//     Gram–Schmidt), r = a·S_x / sqrt(a² S_x² + S_e²) with S_x² = Σ(x − x̄)², S_e² = Σe² (exact algebra);
//     tolerance 1e-13 (round-off of O(10)-term sums).
// (2) Exact data recover exact fits: q = a h → origin fit a to round-off and r = 1; q = a h + b → both; q = c h^p
//     → power fit c, p to the solver tolerance (1e-12 rel. steps; we allow 1e-8).
// (3) A SYNTHETIC ensemble with known exponent p (multiplicative Gaussian scatter σ_rel = 3 %, 12 runs over
//     h = 0.5…3 m) is recovered: p lies inside the fitted 95 % interval and the interval is narrow enough to
//     exclude the competing law (1 vs 3/2); the verdict names the right law. Checked for p = 1 and p = 1.5 and for
//     several seeds — coverage failures would appear with probability 5 % per seed; the seeds used are fixed.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/synthetic.hpp"
#include "analysis/thickness_law.hpp"
#include "core/error.hpp"

using namespace ridgedem::analysis;

TEST_CASE("Pearson r equals its closed form", "[analysis][fit]") {
  const int n = 9;
  std::vector<double> x(n), e(n), y(n);
  for (int i = 0; i < n; ++i) { x[i] = 0.3 + 0.7 * i; e[i] = std::sin(1.7 * i + 0.3); }
  // Gram–Schmidt: make e orthogonal to 1 and to x.
  double xm = 0, em = 0;
  for (int i = 0; i < n; ++i) { xm += x[i] / n; em += e[i] / n; }
  double sxx = 0, sxe = 0;
  for (int i = 0; i < n; ++i) { sxx += (x[i] - xm) * (x[i] - xm); sxe += (x[i] - xm) * (e[i] - em); }
  double see = 0;
  for (int i = 0; i < n; ++i) { e[i] = e[i] - em - sxe / sxx * (x[i] - xm); see += e[i] * e[i]; }
  const double a = 2.5, b = -1.0;
  for (int i = 0; i < n; ++i) y[i] = a * x[i] + b + e[i];
  const double r_ref = a * std::sqrt(sxx) / std::sqrt(a * a * sxx + see);
  CHECK(std::abs(pearson_r(x, y) - r_ref) < 1e-13);
  for (int i = 0; i < n; ++i) y[i] = -a * x[i] + e[i];
  CHECK(std::abs(pearson_r(x, y) + r_ref) < 1e-13);
}

TEST_CASE("exact data give exact fits", "[analysis][fit]") {
  std::vector<double> h{0.5, 0.95, 1.4, 2.0, 2.6, 3.1}, q1, q2, q3;
  for (double v : h) {
    q1.push_back(5.0e4 * v);
    q2.push_back(4.0e4 * v + 9.0e3);
    q3.push_back(3.0e4 * std::pow(v, 1.3));
  }
  const auto f1 = fit_thickness_law(h, q1);
  CHECK(f1.origin.a == Approx(5.0e4).epsilon(1e-13));
  CHECK(f1.origin.r == Approx(1.0).epsilon(1e-13));
  CHECK(f1.power.exponent == Approx(1.0).epsilon(1e-8));
  const auto f2 = fit_thickness_law(h, q2);
  CHECK(f2.linear.a == Approx(4.0e4).epsilon(1e-12));
  CHECK(f2.linear.b == Approx(9.0e3).epsilon(1e-11));
  CHECK(f2.linear.r == Approx(1.0).epsilon(1e-13));
  const auto f3 = fit_thickness_law(h, q3);
  CHECK(f3.power.exponent == Approx(1.3).epsilon(1e-8));
  CHECK(f3.power.a == Approx(3.0e4).epsilon(1e-8));
  CHECK(f3.power_loglog.exponent == Approx(1.3).epsilon(1e-12));
  CHECK(f3.power.converged);
}

TEST_CASE("a synthetic ensemble with a known exponent is recovered within its interval", "[analysis][fit]") {
  std::vector<double> h;
  for (int i = 0; i < 12; ++i) h.push_back(0.5 + 2.5 * i / 11.0);
  for (double p : {1.0, 1.5})
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
      std::vector<double> q;
      synthetic::thickness_points(h, 4.0e4, p, 0.03, seed, q);
      const auto f = fit_thickness_law(h, q, 0.95);
      INFO("p = " << p << " seed " << seed << ": " << f.verdict);
      CHECK(f.power.exponent_lo <= p);
      CHECK(f.power.exponent_hi >= p);
      CHECK(f.power_loglog.exponent_lo <= p);
      CHECK(f.power_loglog.exponent_hi >= p);
      const double other = p == 1.0 ? 1.5 : 1.0;
      CHECK_FALSE((f.power.exponent_lo <= other && other <= f.power.exponent_hi));
      CHECK_THAT(f.verdict, Catch::Contains(p == 1.0 ? "support F_II/L proportional to h (linear)"
                                                     : "support F_II/L proportional to h^(3/2)"));
      CHECK(f.power.r > 0.98);
    }
}

TEST_CASE("too few or invalid points are refused", "[analysis][fit]") {
  CHECK_THROWS_WITH(fit_thickness_law({1, 2}, {1, 2}), Catch::Contains("need at least 3 runs"));
  CHECK_THROWS_WITH(fit_thickness_law({1, 2, 3}, {1, -2, 3}), Catch::Contains("must be positive"));
  CHECK_THROWS_WITH(fit_thickness_law({1, 1, 1}, {1, 2, 3}), Catch::Contains("same thickness"));
  CHECK_THROWS_AS(pearson_r({1, 1, 1}, {1, 2, 3}), ridgedem::InputError);
}
