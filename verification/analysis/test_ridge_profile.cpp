// Rung `analysis` — ridge depth D, width W and mean profiles (Muchow & Polojärvi 2024 §3.1, Figs. 4–5).
//
// Claim: for a SYNTHETIC triangular keel d(x) = max(level, D − s|x − x0|) (after removing the rigid-floe
// thickness t_r) sampled on bins that contain x0, the analysis returns D exactly and W = 2(D − 2h)/s exactly:
// the deepest point is a bin centre and both threshold crossings lie on linear flanks, where linear
// interpolation is exact. Tolerance: round-off of a few operations on O(1) m numbers (kRoundoff·scale).
// Sensitivity: forgetting t_r shifts D by t_r; a nearest-bin W would be off by up to one bin (0.05 m ≫ 1e-12);
// counting all bins deeper than 2h instead of the connected stretch would double W for a two-keel profile.
// Mean profile: lines with their deepest points shifted by whole bins are re-centred, so the mean depth at
// x_c = 0 is the mean of the line depths and the std at x_c = 0 is their sample std (exact up to round-off).
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/ridge_profile.hpp"
#include "analysis/synthetic.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem::analysis;
using ridgedem::verify::kRoundoff;

TEST_CASE("synthetic keel gives D and W exactly", "[analysis][profile]") {
  synthetic::ProfileSpec s;
  s.D = 0.9;
  s.slope = 0.55;
  s.level = -0.2;
  s.rigid_thickness = 0.38;
  s.x0 = 1.25;
  const double h = 0.095;
  const auto p = synthetic::profile(s);
  ProfileOptions opt;
  opt.h = h;
  opt.rigid_thickness = s.rigid_thickness;
  for (const auto& b : p.bottom) {
    const auto g = line_geometry(p.x, keel_depth(b, opt.rigid_thickness), 2 * h);
    CHECK(std::abs(g.D - s.D) < kRoundoff * 10);
    CHECK(std::abs(g.x_deepest - s.x0) < kRoundoff * 10);
    CHECK(std::abs(g.W - synthetic::keel_width(s, 2 * h)) < kRoundoff * 10);
    CHECK(std::abs(g.x_left - (s.x0 - (s.D - 2 * h) / s.slope)) < kRoundoff * 10);
  }
  const auto k = keel_size({&p}, opt);
  CHECK(k.D_star == Approx(s.D / h).epsilon(1e-13));
  CHECK(k.W_star == Approx(synthetic::keel_width(s, 2 * h) / h).epsilon(1e-13));
  CHECK(k.D_std < 1e-13);
  CHECK(k.lines == 3);
}

TEST_CASE("W is the connected stretch around the deepest point", "[analysis][profile]") {
  // Two keels: the deeper one (D = 1) and a second one also deeper than 2h; only the first counts.
  std::vector<double> x, d;
  for (int i = 0; i <= 400; ++i) {
    x.push_back(-10 + 0.05 * i);
    const double a = std::max(0.0, 1.0 - 0.5 * std::abs(x.back() + 4));
    const double b = std::max(0.0, 0.8 - 0.5 * std::abs(x.back() - 4));
    d.push_back(std::max(a, b));
  }
  const auto g = line_geometry(x, d, 0.2);
  CHECK(g.W == Approx(2 * (1.0 - 0.2) / 0.5).epsilon(1e-12));
  CHECK(g.x_deepest == Approx(-4.0).margin(1e-12));
}

TEST_CASE("keel shallower than 2h has W = 0", "[analysis][profile]") {
  synthetic::ProfileSpec s;
  s.D = 0.15;
  const auto p = synthetic::profile(s);
  ProfileOptions opt{0.095, s.rigid_thickness, 2.0};
  CHECK(keel_size({&p}, opt).W == 0.0);
}

TEST_CASE("mean profile centred on the deepest point: mean and std over lines and repeats", "[analysis][profile]") {
  std::vector<ProfileSnapshot> runs;
  std::vector<double> depths;
  ProfileOptions opt{0.095, 0.38, 2.0};
  for (int r = 0; r < 5; ++r) {
    synthetic::ProfileSpec s;
    s.jitter = 0.2;
    s.seed = 7 + r;
    runs.push_back(synthetic::profile(s));
    for (const auto& b : runs.back().bottom)
      depths.push_back(line_geometry(runs.back().x, keel_depth(b, opt.rigid_thickness), 0.19).D);
  }
  std::vector<const ProfileSnapshot*> ptr;
  for (const auto& r : runs) ptr.push_back(&r);
  const auto m = mean_profile(ptr, opt);
  std::size_t i0 = 0;
  while (i0 < m.xc.size() && std::abs(m.xc[i0]) > 1e-9) ++i0;
  REQUIRE(i0 < m.xc.size());
  CHECK(m.count[i0] == 15);
  double mu = 0;
  for (double v : depths) mu += v;
  mu /= depths.size();
  double var = 0;
  for (double v : depths) var += (v - mu) * (v - mu);
  CHECK(m.depth[i0] == Approx(mu).epsilon(1e-12));
  CHECK(m.depth_std[i0] == Approx(std::sqrt(var / (depths.size() - 1))).epsilon(1e-10));
  // Symmetric keels: the mean profile is symmetric about 0 where all lines contribute.
  for (std::size_t k = 1; k < 40; ++k) CHECK(m.depth[i0 + k] == Approx(m.depth[i0 - k]).epsilon(1e-12));
}

TEST_CASE("keel evolution groups snapshot k of every run", "[analysis][profile]") {
  std::vector<RunRecord> runs(3);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) {
      synthetic::ProfileSpec s;
      s.D = 0.3 + 0.2 * k;
      s.delta = 2.0 * (k + 1);
      runs[r].profiles.push_back(synthetic::profile(s));
    }
  const double h = 0.05;
  const auto ev = keel_evolution(runs, ProfileOptions{h, 0.38, 2.0});
  REQUIRE(ev.size() == 4);
  for (int k = 0; k < 4; ++k) {
    CHECK(ev[k].delta == Approx(2.0 * (k + 1)));
    CHECK(ev[k].D_star == Approx((0.3 + 0.2 * k) / h).epsilon(1e-12));
    CHECK(ev[k].lines == 9);
  }
}
