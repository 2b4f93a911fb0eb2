// Rung `analysis` — bad inputs are refused with a clear one-line message (InputError naming what is wrong).
// Claim: records of unequal series length, non-monotone δ, non-finite values, repeats without a common δ range,
// mixed sets or scales in one ensemble of repeats, and runs without h or L in a thickness ensemble are refused;
// the message names the offending file and the reason. (The reader's refusals: test_result_reader.)
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/ensemble.hpp"
#include "analysis/phases.hpp"
#include "analysis/synthetic.hpp"
#include "core/error.hpp"

using namespace ridgedem::analysis;

namespace {
ForceRecord rec(const std::string& set, double lambda = 1.0, double lo = 0, double hi = 10) {
  ForceRecord r;
  r.meta.set = set;
  r.meta.lambda = lambda;
  r.meta.source = set + ".csv";
  for (int i = 0; i <= 100; ++i) { r.delta.push_back(lo + (hi - lo) * i / 100.0); r.F.push_back(i); }
  return r;
}
}  // namespace

TEST_CASE("malformed records are refused", "[analysis][input]") {
  auto a = rec("S1");
  a.F.pop_back();
  CHECK_THROWS_WITH(analyse_phases({a}, paper_phase_options(0.1)), Catch::Contains("equal length") && Catch::Contains("S1.csv"));
  auto b = rec("S1");
  std::swap(b.delta[3], b.delta[4]);
  CHECK_THROWS_WITH(analyse_phases({b}, paper_phase_options(0.1)), Catch::Contains("non-decreasing"));
  auto c = rec("S1");
  c.F[7] = std::nan("");
  CHECK_THROWS_WITH(analyse_phases({c}, paper_phase_options(0.1)), Catch::Contains("non-finite"));
  CHECK_THROWS_WITH(analyse_phases({rec("S1", 1, 0, 4), rec("S1", 1, 5, 9)}, paper_phase_options(0.1)),
                    Catch::Contains("no common delta range"));
  CHECK_THROWS_WITH(analyse_phases({}, paper_phase_options(0.1)), Catch::Contains("no force record"));
  PhaseOptions o = paper_phase_options(0.1);
  o.running_window = 0;
  CHECK_THROWS_WITH(analyse_phases({rec("S1")}, o), Catch::Contains("running window"));
  CHECK_THROWS_WITH(parse_phase_criterion("steepest"), Catch::Contains("initial_slope or relative_change"));
}

TEST_CASE("mixed sets or scales in one ensemble are refused", "[analysis][input]") {
  CHECK_NOTHROW(require_single_set({rec("S1"), rec("S1")}));
  CHECK_THROWS_WITH(require_single_set({rec("S1"), rec("S4")}), Catch::Contains("mixed sets") && Catch::Contains("S4.csv"));
  CHECK_THROWS_WITH(require_single_set({rec("S1"), rec("S1", 10.0)}), Catch::Contains("different scales"));
}

TEST_CASE("thickness points need h, L and a phase change", "[analysis][input]") {
  synthetic::ForceSpec s;
  s.noise = 0;
  auto r = synthetic::force_record(s);
  CHECK_THROWS_WITH(thickness_point(r, paper_phase_options(0.1)), Catch::Contains("ice thickness unknown"));
  r.meta.h = 0.095;
  CHECK_THROWS_WITH(thickness_point(r, paper_phase_options(0.1)), Catch::Contains("ridge length unknown"));
  r.meta.L = 6;
  const auto p = thickness_point(r, paper_phase_options(0.1));
  CHECK(p.delta_II == Approx(4.0));
  CHECK(p.q == Approx(1000.0 / 6.0).epsilon(1e-12));
  auto ramp = rec("S1");
  ramp.meta.h = 0.1;
  ramp.meta.L = 6;
  CHECK_THROWS_WITH(thickness_point(ramp, paper_phase_options(0.1)), Catch::Contains("no phase change"));
}
