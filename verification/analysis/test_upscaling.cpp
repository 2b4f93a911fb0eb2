// Rung `analysis` — Cauchy–Froude upscaling of a lab record (Muchow & Polojärvi 2024, Eqs. 2–3).
//
// Claim: upscale(r, λ) multiplies δ, h, L by λ and F by λ³ — exactly: each value is one correctly rounded
// multiplication by the factor (λ·λ·λ formed once), so the comparison is bit-for-bit with the same expression;
// for λ = 8 (a power of two) scaling is exact in binary and upscale(upscale(r, 8), 1/8) returns r bit-for-bit.
// F/L scales with λ² (ratio of two correctly rounded products: relative round-off ≤ 2 ulp → 1e-15).
#include <catch2/catch.hpp>

#include "analysis/synthetic.hpp"
#include "analysis/upscaling.hpp"
#include "core/error.hpp"

using namespace ridgedem::analysis;

TEST_CASE("upscaling is Eq. 3 exactly", "[analysis][upscaling]") {
  synthetic::ForceSpec s;
  s.noise = 13.0;
  s.meta.h = 0.095;
  s.meta.L = 6.0;
  s.meta.rigid_thickness = 0.38;
  const auto lab = synthetic::force_record(s);
  const double lambda = 10.0, l3 = lambda * lambda * lambda;
  const auto fs = upscale(lab, lambda);
  REQUIRE(fs.F.size() == lab.F.size());
  for (std::size_t i = 0; i < lab.F.size(); ++i) {
    CHECK(fs.F[i] == lab.F[i] * l3);
    CHECK(fs.delta[i] == lab.delta[i] * lambda);
  }
  CHECK(fs.meta.h == 0.095 * 10.0);
  CHECK(fs.meta.L == 60.0);
  CHECK(fs.meta.lambda == 10.0);
  CHECK(fs.meta.rigid_thickness == 0.38 * 10.0);
  CHECK(fs.F[500] / fs.meta.L == Approx(lab.F[500] / lab.meta.L * 100.0).epsilon(1e-15));

  const auto up = upscale(lab, 8.0), back = upscale(up, 0.125);
  for (std::size_t i = 0; i < lab.F.size(); ++i) {
    CHECK(up.F[i] == lab.F[i] * 512.0);
    CHECK(back.F[i] == lab.F[i]);
    CHECK(back.delta[i] == lab.delta[i]);
  }
}

TEST_CASE("profiles and failures scale as lengths", "[analysis][upscaling]") {
  synthetic::ProfileSpec ps;
  const auto p = synthetic::profile(ps);
  const auto q = upscale(p, 10.0);
  CHECK(q.delta == p.delta * 10.0);
  CHECK(q.x[3] == p.x[3] * 10.0);
  CHECK(q.bottom[1][7] == p.bottom[1][7] * 10.0);
}

TEST_CASE("a non-positive scale factor is refused", "[analysis][upscaling]") {
  ForceRecord r;
  CHECK_THROWS_AS(upscale(r, 0.0), ridgedem::InputError);
  CHECK_THROWS_WITH(upscale(r, -1.0), Catch::Contains("scale factor must be positive"));
}
