// Rung `analysis` — how simultaneous the failures along the ridge length are (Muchow & Polojärvi 2024 §4).
//
// Claim: the measures separate the two limits the paper contrasts. SYNTHETIC events (analysis/synthetic.hpp):
//   2D-like: every failure cluster spans the whole ridge length L → each active δ window sees all bins fail
//            (fraction = 1 exactly: 12 events per cluster spread evenly over 12 bins) and the bins' count series
//            are perfectly correlated (ρ ≡ 1, correlation length = L, unbounded).
//   3D-like: clusters of length L/12 at random y → fraction ≈ (clusters per window)/12, well below 1/2, and the
//            correlation drops below 1/e within ~2 bins (ℓ < L/4).
// Exactness: the 2D-like values are exact (counting); the 3D-like bands are wide (factor 2) since they depend on
//   the random cluster placement.
#include <catch2/catch.hpp>

#include "analysis/failure_simultaneity.hpp"
#include "analysis/synthetic.hpp"

using namespace ridgedem::analysis;

TEST_CASE("simultaneous failure along the whole length", "[analysis][failures]") {
  synthetic::FailureSpec s;
  s.L = 6;
  s.cluster_length = 6;
  s.per_cluster = 12;
  s.events_per_m = 24;  // 2 clusters per metre
  s.cluster_spread = 0.0;
  const auto f = synthetic::failures(s);
  FailureOptions o;
  o.window = 0.05;
  o.bins = 12;
  o.y_min = 0;
  o.y_max = 6;
  const auto m = failure_map(f, o);
  const auto sim = simultaneity(m);
  CHECK(sim.events == static_cast<int>(f.delta.size()));
  CHECK(sim.mean_fraction == Approx(1.0));
  CHECK(sim.max_fraction == Approx(1.0));
  CHECK_FALSE(sim.correlation_length_bounded);
  CHECK(sim.correlation_length == Approx(6.0));
  CHECK(sim.correlation[5] == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("localised, independent failures", "[analysis][failures]") {
  synthetic::FailureSpec s;
  s.L = 60;
  s.cluster_length = 5;
  s.per_cluster = 6;
  s.events_per_m = 12;  // 2 clusters per metre
  s.delta_max = 100;
  const auto f = synthetic::failures(s);
  FailureOptions o;
  o.window = 0.25;
  o.bins = 12;
  o.y_min = 0;
  o.y_max = 60;
  const auto sim = simultaneity(failure_map(f, o));
  INFO("mean fraction " << sim.mean_fraction << ", correlation length " << sim.correlation_length);
  CHECK(sim.mean_fraction < 0.3);
  CHECK(sim.mean_fraction > 1.0 / 12 - 1e-12);
  CHECK(sim.correlation_length_bounded);
  CHECK(sim.correlation_length < 15.0);
}

TEST_CASE("phase-II restriction and bad options", "[analysis][failures]") {
  synthetic::FailureSpec s;
  const auto f = synthetic::failures(s);
  FailureOptions o;
  o.window = 0.1;
  o.delta_min = 5.0;
  const auto m = failure_map(f, o);
  CHECK(m.delta0 == 5.0);
  int n = 0;
  for (double d : f.delta) n += d >= 5.0;
  CHECK(simultaneity(m).events == n);
  o.window = 0;
  CHECK_THROWS_WITH(failure_map(f, o), Catch::Contains("must be positive"));
}
