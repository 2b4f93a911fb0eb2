// Rung `buoyancy` — the ridging scene's floe particles take the closed-form buoyancy (MODEL.md §5).
//
// Claim: every free particle that scene::build_ridging makes from the floe tessellation (main floe and side
// floes) is recognised as a right prism from its body-frame shape (geometry::right_prism, nothing passed from
// the builder), and at its set-up pose (upright, at the floating level) the water plane meets only its lateral
// faces, so hydro::part_below takes the closed form; its volume below equals the clip's to kAccumulated and
// sums to the floe's displaced volume. Guards the speed-up against a builder change that would make the cells
// fail the recognition silently (the results would stay right, only slower).
#include <catch2/catch.hpp>

#include "../ridging/ridging_fixture.hpp"
#include "common/tolerance.hpp"
#include "geometry/right_prism.hpp"
#include "hydro/prism_part_below.hpp"

using namespace ridgedem;

TEST_CASE("the ridging scene's floe cells are right prisms and float in the closed form", "[buoyancy][prism]") {
  auto sys = verify::empty_system();
  const auto p = verify::small_ridging_params(0.2);
  scene::build_ridging(p, sys);
  const auto& s = sys.state;
  const auto& bodies = sys.shapes->body;
  int free = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.is_free(i)) continue;
    ++free;
    const auto& body = bodies[s.shape[i]];
    const hydro::ShapeFaces sf = hydro::shape_faces(body);
    REQUIRE(sf.prism.has_value());
    REQUIRE(std::abs(sf.prism->length - p.h) <= verify::kAccumulated * p.h);
    const Vec3 n = s.q[i].toRotationMatrix().row(2).transpose();
    const double d = p.water_level - s.x[i].z();
    hydro::BodyPartBelow cf;
    REQUIRE(hydro::prism_part_below(*sf.prism, n, d, cf));
    const auto ref = hydro::part_below_clipped(body, sf, n, d);
    REQUIRE(verify::rel_diff(cf.volume, ref.volume) <= verify::kAccumulated);
    // Floating level: draft rho_i/rho_w h (MODEL.md §1.2 item 4), so V_s = (rho_i/rho_w) V.
    REQUIRE(verify::rel_diff(cf.volume, p.ice_density / p.water_density * sf.volume) <= verify::kAccumulated);
  }
  WARN(free << " free particles, all right prisms in the closed form");
  REQUIRE(free > 80);  // the 1 m x 2 m floe at 1.5 h = 0.14 m cells and its side floes: 106 particles
}
