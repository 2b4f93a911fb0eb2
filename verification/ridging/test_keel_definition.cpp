// Rung `ridging` — D and W have one definition (scene/keel_geometry.hpp), shared by the probe and the analysis.
//
// Claims:
//  (1) On the same snapshot the probe's D, W, D_max (scene/ridge_probe, recorded in the series and /profiles)
//      equal the analysis's (analysis/ridge_profile, reported in keel.csv) bit for bit: both call the same
//      functions on the same bins, in the same order.
//  (2) The definition is the paper's (§3.1) with our stated choices: a keel present on one line only gives
//      D = mean over the three lines < D_max = that line's depth, and two deep spots far apart on one line give
//      W = the connected width around the deepest spot (averaged over lines), not the span between the spots.
//      Before issue 12 the probe took D as the maximum over lines and W from the first to the last deep bin of
//      any line; both checks fail on that definition.
//  (3) After a real push (0.5 m, rubble under the rigid floe) (1) still holds.
// The scene is verification/ridging/ridging_fixture.hpp's small S1 floe; the crafted keel is two ice cells
// lowered by 1 m (d ≈ 0.7 m ≫ 2h = 0.19 m) at x 0.7 m apart near the first profile line.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/ridge_profile.hpp"
#include "ridging_fixture.hpp"

using namespace ridgedem;

namespace {

analysis::ProfileSnapshot as_snapshot(const scene::RidgeProfile& p) {
  analysis::ProfileSnapshot s;
  s.delta = p.delta;
  s.x = p.x;
  for (int l = 0; l < 3; ++l) {
    s.top.push_back(p.top[l]);
    s.bottom.push_back(p.bottom[l]);
  }
  return s;
}

void check_same(const scene::RidgeProfile& prof, const scene::RidgingParams& p) {
  const analysis::ProfileSnapshot snap = as_snapshot(prof);
  analysis::ProfileOptions opt;
  opt.h = p.h;
  opt.rigid_thickness = p.rigid_thickness;
  opt.water_level = p.water_level;
  const analysis::KeelSize k = analysis::keel_size({&snap}, opt);
  INFO("probe D " << prof.D << " W " << prof.W << " D_max " << prof.D_max << "; analysis D " << k.D << " W " << k.W
                  << " D_max " << k.D_max);
  CHECK(k.lines == 3);
  CHECK(k.D == prof.D);
  CHECK(k.W == prof.W);
  CHECK(k.D_max == prof.D_max);
}

}  // namespace

TEST_CASE("probe and analysis give the same D and W; D is the mean over lines, W the connected width",
          "[ridging][analysis]") {
  const auto p = verify::small_ridging_params(0.2);
  integrate::System sys = verify::empty_system();
  const scene::RidgingScene rs = scene::build_ridging(p, sys);
  const scene::RidgeProbe probe(rs);

  // (2) Two ice cells near line 0 (y = W/4), 0.7 m apart in x, lowered by 1 m.
  const double y0 = p.floe_width / 4.0;
  const double xa = rs.rigid_front_x - 0.85, xb = rs.rigid_front_x - 0.15;
  auto nearest = [&](double x) {
    std::int32_t best = -1;
    double dbest = INFINITY;
    for (std::int32_t id : rs.floe) {
      const Vec3& c = sys.state.x[id];
      const double d = std::hypot(c.x() - x, c.y() - y0);
      if (d < dbest) { dbest = d; best = id; }
    }
    return best;
  };
  const std::int32_t a = nearest(xa), b = nearest(xb);
  REQUIRE(a != b);
  ParticleState moved = sys.state;
  moved.x[a].z() -= 1.0;
  moved.x[b].z() -= 1.0;
  geometry::PosedShapes ps = *sys.shapes;
  ps.update(moved);
  const scene::RidgeProfile prof = probe.profile(moved, ps, 0.0);
  check_same(prof, p);
  const double separation = sys.state.x[b].x() - sys.state.x[a].x();
  INFO("D " << prof.D << " D_max " << prof.D_max << " W " << prof.W << "; deep cells " << separation << " m apart");
  CHECK(prof.D_max > 2.0 * p.h);
  CHECK(prof.D < prof.D_max - p.h);      // only one line is deep: the mean over lines is far below its depth
  CHECK(prof.W > 0.0);
  CHECK(prof.W < 0.5 * separation / 3);  // one cell's stretch on one line of three, not the span between the cells

  // (3) After a real push.
  auto run = verify::start_ridging(p, 0.5);
  integrate::Simulation& sim = *run->sim;
  while (sim.time() < 0.5 / p.velocity) sim.step();
  const scene::RidgeProfile pushed = run->probe->profile(sim.system().state, *sim.system().shapes, sim.time());
  INFO("after 0.5 m: D " << pushed.D << " W " << pushed.W << " D_max " << pushed.D_max);
  CHECK(pushed.D_max >= pushed.D);
  check_same(pushed, p);
}
