// Rung `buoyancy` — hydrostatic righting moment of a heeled box (static), small and large angles.
//
// Claim: at heel θ (about the long x axis) and the draft that keeps the displaced volume V_s = m/rho_w, the
// buoyancy torque about the centroid is the righting moment M = rho_w g V_s GZ(θ).
// References:
//  1. Small angles, metacentric formula (e.g. Rawson & Tupper, Basic Ship Theory, ch. 4):
//     GM = KB + BM − KG, KB = d/2, BM = I_wp / V_s = B²/(12 d), KG = h/2, M ≈ rho_w g V_s GM sin θ.
//     Its relative error is (BM/(2 GM)) tan²θ, so the observed order in θ is 2 (asserted in [1.9, 2.1]).
//  2. Wall-sided formula, exact while the deck edge is not immersed and the bilge not emerged
//     (tan θ ≤ min(h − d, d)/(B/2), here θ ≤ 5.3°): GZ = sin θ (GM + ½ BM tan²θ). Asserted to 1e-10 m.
//  3. Any angle 0..180°: an independent 2D computation in this test (the box is prismatic along x): the B × h
//     rectangle is rotated by θ, cut by a horizontal line found by bisection so that the area below is
//     (rho_i/rho_w) B h, and GZ = −(centroid of the part below)_y (Sutherland–Hodgman in 2D; shoelace
//     centroid). Asserted to 1e-9 m (both sides bisect the waterline to round-off).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "hydro/buoyancy.hpp"

using namespace ridgedem;

namespace {

constexpr double kRhoW = 1000.0, kRhoI = 930.0, kG = 9.81;
constexpr double kL = 2.0, kB = 1.5, kH = 1.0;

/// Righting arm GZ [m] from the 3D buoyancy term at heel theta, at the draft keeping V_s = m / rho_w.
double gz_3d(double theta, double* vs_out = nullptr) {
  geometry::PosedShapes shapes;
  shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(kL / 2, kB / 2, kH / 2)));
  ParticleState s;
  s.add(Vec3::Zero(), Quat(Eigen::AngleAxisd(theta, Vec3::UnitX())), 1.0, Vec3::Ones(), 0, Motion::free);
  hydro::WaterParams w;
  w.enabled = true;
  w.rho_w = kRhoW;
  const double target = kRhoI / kRhoW * kL * kB * kH;
  const double r = 0.5 * std::sqrt(kB * kB + kH * kH);
  double lo = -r, hi = r;  // centroid height; V_s decreases with it
  for (int it = 0; it < 200 && hi - lo > 0; ++it) {
    const double mid = 0.5 * (lo + hi);
    s.x[0].z() = mid;
    shapes.update(s);
    hydro::Buoyancy b(&shapes, &s, w, kG);
    (b.submerged(0).volume > target ? lo : hi) = mid;
    if (mid == lo && mid == hi) break;
  }
  s.x[0].z() = 0.5 * (lo + hi);
  shapes.update(s);
  hydro::Buoyancy b(&shapes, &s, w, kG);
  b.accumulate(ForceContext{}, s);
  if (vs_out) *vs_out = s.force[0].z() / (kRhoW * kG);
  return -s.torque[0].x() / s.force[0].z();
}

/// Independent 2D righting arm: rectangle B × h about its centroid, rotated by theta, clipped at the waterline.
double gz_2d(double theta) {
  const double c = std::cos(theta), sn = std::sin(theta);
  std::vector<Vec2> rect;
  for (auto [y, z] : {std::pair{-kB / 2, -kH / 2}, {kB / 2, -kH / 2}, {kB / 2, kH / 2}, {-kB / 2, kH / 2}})
    rect.emplace_back(y * c - z * sn, y * sn + z * c);
  auto below = [&](double level, double& area, Vec2& centroid) {
    std::vector<Vec2> p;
    for (std::size_t k = 0; k < rect.size(); ++k) {
      const Vec2 a = rect[k], b = rect[(k + 1) % rect.size()];
      if (a.y() <= level) p.push_back(a);
      if ((a.y() < level) != (b.y() < level)) p.push_back(a + (level - a.y()) / (b.y() - a.y()) * (b - a));
    }
    area = 0.0;
    centroid.setZero();
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec2 a = p[k], b = p[(k + 1) % p.size()];
      const double cr = a.x() * b.y() - b.x() * a.y();
      area += cr / 2;
      centroid += cr * (a + b) / 6;
    }
    if (area > 0) centroid /= area;
  };
  const double target = kRhoI / kRhoW * kB * kH;
  double lo = -kB - kH, hi = kB + kH, area;
  Vec2 cen;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    below(mid, area, cen);
    (area < target ? lo : hi) = mid;
    if (mid == lo && mid == hi) break;
  }
  below(0.5 * (lo + hi), area, cen);
  return -cen.x();
}

}  // namespace

TEST_CASE("righting moment: metacentric formula at small angles (order 2 in theta)", "[buoyancy][righting]") {
  const double d = kRhoI / kRhoW * kH, KB = d / 2, BM = kB * kB / (12 * d), KG = kH / 2, GM = KB + BM - KG;
  REQUIRE(GM > 0.1);
  std::vector<double> err;
  for (double deg : {1.0, 2.0, 4.0}) {
    const double th = deg * M_PI / 180;
    double vs;
    const double gz = gz_3d(th, &vs);
    REQUIRE(vs == Approx(kRhoI / kRhoW * kL * kB * kH).epsilon(1e-12));
    err.push_back(std::abs(gz / (GM * std::sin(th)) - 1));
    // Wall-sided: exact while tan θ <= (h − d)/(B/2).
    REQUIRE(std::abs(gz - std::sin(th) * (GM + 0.5 * BM * std::tan(th) * std::tan(th))) < 1e-10);
  }
  WARN("metacentric relative errors at 1, 2, 4 deg: " << err[0] << ", " << err[1] << ", " << err[2]);
  REQUIRE(verify::observed_order(err[1], err[0]) == Approx(2.0).margin(0.1));  // "h" = θ, coarse = larger
  REQUIRE(verify::observed_order(err[2], err[1]) == Approx(2.0).margin(0.1));
}

TEST_CASE("righting arm GZ(theta) at large angles against an independent 2D clip", "[buoyancy][righting]") {
  double worst = 0.0, gz_max = 0.0;
  for (int k = 0; k <= 24; ++k) {
    const double th = k * 7.5 * M_PI / 180;
    const double a = gz_3d(th), b = gz_2d(th);
    worst = std::max(worst, std::abs(a - b));
    gz_max = std::max(gz_max, std::abs(b));
  }
  WARN("max |GZ_3D − GZ_2D| over 0..180 deg: " << worst << " m (max |GZ| " << gz_max << " m)");
  REQUIRE(worst < 1e-9);
  REQUIRE(gz_max > 0.02);  // the full curve (max GZ ≈ 0.025 m at 7 % freeboard) was compared, not zeros
  REQUIRE(std::abs(gz_3d(M_PI / 2)) < 1e-9);  // on its side the section is symmetric again: GZ = 0
}
