// needs: overlap integrate
// Rung `contact` — energy conservation of undamped, unplastic impacts; linear and angular momentum.
//
// Claim (MODEL.md §4.3, Feng 2021): with W(V) = k_V V^2/(2 A_ref) the elastic contact force -W'(V) S and the
// exact torque -W'(V) dV/dtheta derive from a potential of the poses, so an impact without damping,
// plasticity or friction conserves kinetic + contact energy up to the time-integration error, which vanishes
// as dt -> 0. Measured: the relative kinetic-energy change across a whole impact (bodies apart before and
// after, so W = 0 at both ends) for
//   (a) two boxes face to face, head on (translation only; all variants are conservative here),
//   (b) a spinning cube hitting a fixed slab edge first, (c) the same vertex first.
// Expected: (a) the force is only C0 at the onset (f ~ delta): leapfrog's scattering error is O(dt^2); the
// fitted order over dt = 2e-4 .. 2.5e-5 s is asserted in [1.8, 2.2] with a ceiling at the finest step.
// (b), (c): the onset is smooth (edge: f ~ delta^3, vertex: f ~ delta^5), so the error of the symplectic
// scheme is at round-off for every dt tried (no order measurable); asserted < 1e-9.
// The volume_linear law (|f| = k_V V along n, not a gradient when A_c changes with the rotation) and the
// centroid lever arm (torque not = -dW/dtheta) are not conservative: in (b) and (c) their error is printed and
// asserted to exceed the conservative one by >= 1e3 and, for the linear law, not to shrink with dt (an O(1)
// drift: the two steps differ by < 20 %).
// Momentum (exact for the scheme, see below): sum m v^n and sum (x^n x m v^n + l^n) of two free spinning
// bodies colliding off-centre are conserved to round-off: 1e-12 relative to the momentum scale (the
// contact forces are equal and opposite per pair, the torques balance to the overlap's round-off
// moment_a + moment_b = 0).
#include <catch2/catch.hpp>
#include <cstdio>

#include "common/tolerance.hpp"
#include "contact_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
constexpr double kRho = 930.0;

contact::ContactParams conservative(const std::string& law, const std::string& torque, double a_ref) {
  contact::ContactParams p;
  p.law = law;
  p.torque = torque;
  p.k_v = 1e8;
  p.a_ref = a_ref;
  p.skin = 0.005;
  return p;
}

double kinetic(const integrate::Simulation& sim) { return sim.ledger().kinetic; }

// Runs until the bodies have separated again (contact made and broken, plus a few steps); returns the
// relative kinetic-energy change.
double impact_error(int scene, const contact::ContactParams& p, double dt) {
  integrate::System sys;
  sys.environment.gravity = Vec3::Zero();
  if (scene == 0) {  // two 1 x 0.5 x 0.5 boxes, head on along x, gap 1 cm
    add_body(sys, posed_box(Vec3(0.5, 0.25, 0.25), Vec3(-0.505, 0, 0)), kRho, Motion::free, Vec3(0.5, 0, 0));
    add_body(sys, posed_box(Vec3(0.5, 0.25, 0.25), Vec3(0.505, 0.1, 0.05)), kRho, Motion::free, Vec3(-0.5, 0, 0));
  } else {
    // A 0.4 m cube (isotropic inertia) above a fixed slab, rotated so that an edge (b) or a vertex (c) points
    // down, falling at 1 m/s with a spin about a horizontal axis, off the slab's centre.
    const Quat q = scene == 1 ? Quat(Eigen::AngleAxisd(M_PI / 4 + 0.1, Vec3::UnitX()))
                              : Quat(Eigen::AngleAxisd(0.6155, Vec3(1, -1, 0).normalized())) *
                                    Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()));
    const auto cube = geometry::ConvexPolyhedron::box(Vec3::Constant(0.2)).transformed(Pose{Vec3::Zero(), q});
    const double zmin = cube.aabb().lo.z();
    add_body(sys, cube.transformed(Pose{Vec3(0.1, 0.05, -zmin + 0.002), Quat::Identity()}), kRho, Motion::free,
             Vec3(0.1, 0, -1.0), Vec3(2.0, 3.0, 0.5));
    add_body(sys, posed_box(Vec3(1, 1, 0.25), Vec3(0, 0, -0.25)), kRho, Motion::fixed);
  }
  auto* cm = add_contact(sys, p);
  auto sp = sim_params(dt);
  sp.guard.enabled = false;  // the non-conservative variants drift by design; the test measures it
  integrate::Simulation sim(std::move(sys), sp);
  const double e0 = kinetic(sim);
  bool touched = false;
  int apart = 0;
  for (int k = 0; k < 2000000 && apart < 3; ++k) {
    sim.step();
    const bool now = cm->stored() > 0.0;
    touched = touched || now;
    apart = (touched && !now) ? apart + 1 : 0;
  }
  REQUIRE(touched);
  return (kinetic(sim) - e0) / e0;
}
}  // namespace

TEST_CASE("undamped impacts conserve energy; non-conservative variants drift", "[contact][energy]") {
  const char* names[] = {"face-face", "edge-face", "vertex-face"};
  for (int scene = 0; scene < 3; ++scene) {
    const double a_ref = scene == 0 ? 0.25 : 0.16;
    const double dt0 = scene == 0 ? 2e-4 : 1e-4;
    const int levels = scene == 0 ? 4 : 3;
    std::vector<double> hs, errs;
    for (int r = 0; r < levels; ++r) {
      const double dt = dt0 / std::pow(2.0, r);
      hs.push_back(dt);
      errs.push_back(std::abs(impact_error(scene, conservative("volume_potential", "exact", a_ref), dt)));
    }
    const double order = fitted_order(hs, errs);
    std::printf("contact energy %-11s volume_potential/exact: rel. error", names[scene]);
    for (double e : errs) std::printf(" %.3e", e);
    std::printf(" (dt %.2e halved), fitted order %.2f\n", dt0, order);
    if (scene == 0) {
      // Face contact: force C0 at the onset; leapfrog gives second order (observed 2.04, pairs 1.9-2.2).
      CHECK(order >= 1.8);
      CHECK(order <= 2.2);
      CHECK(errs.back() < 3e-5);  // observed 1.4e-5 at dt = 2.5e-5 s; 2x margin
    } else {
      // Edge (V ~ delta^2, f ~ delta^3) and vertex (f ~ delta^5) onsets are smooth: the symplectic scheme's
      // scattering error is then below round-off already at dt = 1e-4 s, so no order is measurable; assert
      // the round-off floor instead (1e-9: ~1e4 steps of 1e-13 accumulated error).
      for (double e : errs) CHECK(e < 1e-9);
      const double e_lin = std::abs(impact_error(scene, conservative("volume_linear", "exact", a_ref), hs[1]));
      const double e_cen = std::abs(impact_error(scene, conservative("volume_potential", "centroid", a_ref), hs[1]));
      const double e_lin2 = std::abs(impact_error(scene, conservative("volume_linear", "exact", a_ref), hs[0]));
      std::printf("contact energy %-11s at dt %.2e: volume_linear %.3e (%.3e at 2 dt), centroid lever %.3e, "
                  "exact %.3e\n", names[scene], hs[1], e_lin, e_lin2, e_cen, errs[1]);
      CHECK(e_lin > 1e3 * errs[1]);
      CHECK(e_cen > 1e3 * errs[1]);
      CHECK(std::abs(e_lin - e_lin2) < 0.2 * e_lin);  // an O(1) drift: it does not vanish with dt
    }
  }
}

TEST_CASE("linear and angular momentum are conserved to round-off", "[contact][momentum]") {
  for (const char* torque : {"exact", "centroid"}) {
    integrate::System sys;
    sys.environment.gravity = Vec3::Zero();
    const Quat qa(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
    const Quat qb(Eigen::AngleAxisd(1.1, Vec3(-2, 1, 0.5).normalized()));
    add_body(sys, posed_box(Vec3(0.3, 0.2, 0.15), Vec3(-0.36, 0.05, 0.02), qa), kRho, Motion::free,
             Vec3(0.8, 0.1, 0), Vec3(1, -2, 3));
    add_body(sys, posed_box(Vec3(0.25, 0.25, 0.1), Vec3(0.36, -0.05, 0), qb), kRho, Motion::free,
             Vec3(-0.6, 0, 0.05), Vec3(-2, 0.5, 1));
    auto p = conservative("volume_potential", torque, 0.05);
    p.damping_ratio = 0.3;   // dissipation does not matter for momentum
    p.friction = 0.5;
    p.plastic_limit = 2e5;
    auto* cm = add_contact(sys, p);
    integrate::Simulation sim(std::move(sys), sim_params(5e-5));
    auto momenta = [&](Vec3& P, Vec3& L, double& scale) {
      P.setZero();
      L.setZero();
      scale = 0;
      const auto& s = sim.system().state;
      for (std::size_t i = 0; i < 2; ++i) {
        const Vec3 mv = s.mass[i] * sim.velocity(i);
        P += mv;
        L += s.x[i].cross(mv) + sim.angular_momentum(i);
        scale += mv.norm() * (1.0 + s.x[i].norm()) + sim.angular_momentum(i).norm();
      }
    };
    Vec3 P0, L0, P, L;
    double scale;
    momenta(P0, L0, scale);
    int touching_steps = 0;
    for (int k = 0; k < 4000; ++k) {
      sim.step();
      touching_steps += cm->carrying_contacts() > 0 ? 1 : 0;
      momenta(P, L, scale);
      REQUIRE((P - P0).norm() <= kAccumulated * scale);
      REQUIRE((L - L0).norm() <= kAccumulated * scale);
    }
    INFO("torque option " << torque);
    REQUIRE(touching_steps > 100);
  }
}
