// needs: overlap
// Rung `contact` — characterisation (not a correctness claim of a desired behaviour): the "exact" elastic torque
// of the volume potential has a NEGATIVE twist stiffness for a face-to-face contact twisted about its normal.
//
// Set-up: two unit cubes (side a = 1 m) face to face, overlapping by a slab of depth delta = 1e-3 m; the upper
// cube B is rotated by theta about the contact normal (z) through its centroid. Closed form (elementary
// geometry): for 0 <= theta <= pi/4 the rotated square cuts one right triangle off each corner of the other, with
// legs s (1 - tan(theta/2)) and s (cos theta + sin theta - 1)/cos theta (s = a/2), so
//   A(theta) = a^2 - 2 s^2 (1 - tan(theta/2)) (cos theta + sin theta - 1) / cos theta,   V = delta A(|theta|),
// with A'(0+) = -a^2/2: V has a kink (a maximum) at the aligned position. The exact torque on B is
// tau_B = -W'(V) dV/dtheta_B (MODEL.md §4.3), so tau_Bz = +g delta a^2/2 sign(theta) (1 + O(theta)): it turns B
// FURTHER away from alignment (the potential W(V) is largest when aligned), a destabilising torque of lever
// delta/2 times the elastic force, which jumps by g delta a^2 across theta = 0. With the "centroid" lever the
// elastic force acts along the normal through the overlap centroid, so its twist torque is zero. Neither law
// resists twist elastically (the tangential spring acts at one point, the centroid, which a twist about the
// normal through it does not move), so the twist mode is neutral (centroid) or weakly unstable (exact).
// This test pins those facts down so that a future change of the law is a conscious one:
//  1. V and the elastic torque against the closed form (tolerances: V to 1e-9 relative, the overlap's acceptance;
//     dV/dtheta from the closed form by a central difference of step 1e-6 rad on the exact formula (truncation
//     ~1e-12), torque to 1e-6 of g |S| a, the round-off scale of the overlap moments (test_overlap.cpp));
//  2. sign(tau_Bz) = sign(theta) and the secant twist stiffness -(tau(h) - tau(-h))/(2h) is negative;
//  3. the centroid option gives |tau_Bz| <= 1e-12 g |S| a (round-off only).
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/force_law.hpp"
#include "contact/pair_force.hpp"
#include "geometry/overlap.hpp"

using namespace ridgedem;
using namespace ridgedem::contact;

namespace {
constexpr double kA = 1.0, kDelta = 1e-3;

double area_closed(double theta) {  // intersection of a square of side kA with its copy rotated by |theta|
  const double t = std::abs(theta), s = 0.5 * kA;
  return kA * kA - 2.0 * s * s * (1.0 - std::tan(0.5 * t)) * (std::cos(t) + std::sin(t) - 1.0) / std::cos(t);
}

struct Twist {
  geometry::Overlap ov;
  PairForce out;
  double g = 0.0;
};

Twist twist(double theta, const std::string& torque) {
  const auto cube = geometry::ConvexPolyhedron::box(Vec3::Constant(0.5 * kA));
  const Vec3 xa(0, 0, -0.5 * kA), xb(0, 0, 0.5 * kA - kDelta);
  const auto a = cube.transformed(Pose{xa, Quat::Identity()});
  const auto b = cube.transformed(Pose{xb, Quat(Eigen::AngleAxisd(theta, Vec3::UnitZ()))});
  Twist t;
  geometry::overlap(a, b, t.ov);
  ContactParams p;
  p.law = "volume_potential";
  p.k_v = 1e8;
  p.torque = torque;
  const auto law = make_force_law(p);
  const PairSettings ps = PairSettings::from(p, *law);
  PairKinematics kin;
  kin.x_i = xa;
  kin.x_j = xb;
  kin.m_eff = 1.0;
  ContactRecord rec;
  rec.key = pair_key(0, 1);
  evaluate_pair(ps, t.ov, kin, 1e-4, rec, t.out);
  t.g = law->pressure(t.ov.volume, t.ov.area_vector.norm(), rec.a_ref);
  return t;
}
}  // namespace

TEST_CASE("exact elastic torque: negative twist stiffness of a face-to-face contact", "[contact][twist]") {
  for (double theta : {-0.1, -0.03, -0.01, -1e-3, 1e-3, 0.01, 0.03, 0.1}) {
    INFO("theta " << theta);
    const Twist t = twist(theta, "exact");
    REQUIRE(std::abs(t.ov.volume - kDelta * area_closed(theta)) <= 1e-9 * t.ov.volume);
    const double h = 1e-6;
    const double dV = kDelta * (area_closed(theta + h) - area_closed(theta - h)) / (2 * h);  // dV/dtheta_B
    const double S = t.ov.area_vector.norm();
    CHECK(std::abs(t.out.torque_j.z() - (-t.g * dV)) <= 1e-6 * t.g * S * kA);
    CHECK(std::signbit(t.out.torque_j.z()) == std::signbit(theta));  // turns B further from alignment
    CHECK(std::abs(t.out.torque_j.z()) >= 0.4 * t.g * kDelta * kA * kA);  // ~ g delta a^2 / 2, not round-off
  }
  for (double h : {1e-3, 1e-2}) {
    const double k_twist = -(twist(h, "exact").out.torque_j.z() - twist(-h, "exact").out.torque_j.z()) / (2 * h);
    INFO("secant twist stiffness over +-" << h << " rad: " << k_twist << " N m/rad");
    CHECK(k_twist < 0.0);
  }
}

TEST_CASE("centroid lever: no elastic twist torque", "[contact][twist]") {
  for (double theta : {-0.05, 0.01, 0.05}) {
    const Twist t = twist(theta, "centroid");
    const double S = t.ov.area_vector.norm();
    CHECK(std::abs(t.out.torque_j.z()) <= 1e-12 * t.g * S * kA);
  }
}
