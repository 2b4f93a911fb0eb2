// Rung `beam` — patch tests: uniform axial strain, uniform twist and pure bending of straight chains, and the
// tangent stiffness of one beam in its undeformed state.
//
// Claim: a chain of co-rotational Timoshenko beams reproduces the uniform states exactly:
//   axial strain eps:   N = E A eps on every beam (u = (l^2 - L0^2)/(l + L0) = L0 eps exactly);
//   uniform twist:      T = G J theta' (local rotations from asin of the triad projections are exact for a
//                       rotation about e1);
//   pure bending:       M = E I kappa, kappa = (rotation increment per element)/L0, chord length kept at L0
//                       (the local rotations are -+ kappa L0 / 2 exactly, so the Timoshenko natural moments are
//                       -+ E I kappa for any shear parameter and the end shear vanishes),
// with zero net load on interior particles. The FD tangent at the undeformed state is symmetric, has exactly six
// zero eigenvalues (rigid modes) and equals T K_l T^T, K_l the closed-form 12x12 Timoshenko matrix
// (Przemieniecki 1968, with Phi = 12 E I/(kappa G A L^2)).
// Tolerances: the uniform states are exact up to round-off. Positions and rotations carry an absolute error of a
// few ulps, i.e. a strain/rotation error ~1e-16 whatever the deformation, so loads are compared to the beam's own
// scales (EA for forces, EI/L0 and GJ/L0 for moments: the load of a unit strain or rotation) with kAccumulated. FD tangent: central differences with h = 1e-6 (L0 or rad) have
// truncation ~h^2 |K'''| ~ 1e-12 relative and round-off ~ eps |F| / (h |K|) ~ 1e-10: we allow 1e-7 of the
// largest entry (rotational DOFs scaled by L0 so all entries have units N/m). Zero eigenvalues: |lambda| <
// 1e-7 lambda_max, nonzero ones above 1e-3 lambda_max for this section.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include "beam_fixtures.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
constexpr double kFdTol = 1e-7;
const Vec3 kDir = Vec3(1.0, 2.0, 0.5).normalized();  // a generic, non-axis-aligned chain direction
const Quat kQ0 = Quat(Eigen::AngleAxisd(0.7, Vec3(0.3, -0.4, 0.8).normalized()));
}  // namespace

TEST_CASE("uniform axial strain: N = E A eps exactly", "[beam][patch]") {
  for (double eps : {1e-4, -2e-3, 0.2}) {
    const int n = 5;
    Chain c = straight_chain(n, 0.3, 0.2, 0.1, test_material(), 900, false, kDir, kQ0);
    bonds::BeamSet set(c.beams, c.s, elastic_options());
    for (int k = 0; k <= n; ++k) c.s.x[k] = c.s.x[0] + k * 0.3 * (1.0 + eps) * kDir;
    beam_loads(set, c.s);
    const double EA = c.beams[0].E * c.beams[0].sec.A, EAe = EA * eps;
    const double tol = kAccumulated * EA;
    for (std::size_t b = 0; b < set.size(); ++b) {
      const Vec3 f1 = set.loads(b).f1;  // +N e1 on node 1
      CHECK(std::abs(f1.dot(kDir) - EAe) < tol);
    }
    CHECK((c.s.force[0] - EAe * kDir).norm() < tol);
    CHECK((c.s.force[n] + EAe * kDir).norm() < tol);
    for (int k = 1; k < n; ++k) CHECK(c.s.force[k].norm() < tol);
    for (int k = 0; k <= n; ++k) CHECK(c.s.torque[k].norm() < tol * 0.3);
  }
}

TEST_CASE("uniform twist: T = G J theta' exactly", "[beam][patch]") {
  for (double tw : {1e-3, -0.5, 3.0}) {  // rad/m; 3 rad/m * 0.3 m = 0.9 rad per element
    const int n = 4;
    const double Le = 0.3;
    Chain c = straight_chain(n, Le, 0.2, 0.1, test_material(), 900, false, kDir, kQ0);
    bonds::BeamSet set(c.beams, c.s, elastic_options());
    for (int k = 0; k <= n; ++k) c.s.q[k] = Quat(Eigen::AngleAxisd(k * Le * tw, kDir)) * c.s.q[k];
    beam_loads(set, c.s);
    const double T = c.beams[0].G * c.beams[0].sec.J * tw;
    const double tol = kAccumulated * c.beams[0].k2_d;  // the largest moment of a unit rotation
    CHECK((c.s.torque[0] - T * kDir).norm() < tol);
    CHECK((c.s.torque[n] + T * kDir).norm() < tol);
    for (int k = 1; k < n; ++k) CHECK(c.s.torque[k].norm() < tol);
    for (int k = 0; k <= n; ++k) CHECK(c.s.force[k].norm() * Le < tol);
  }
}

TEST_CASE("pure bending: M = E I kappa exactly in both planes", "[beam][patch]") {
  const Vec3 e3 = (Vec3::UnitZ() - Vec3::UnitZ().dot(kDir) * kDir).normalized();
  const Vec3 e2 = e3.cross(kDir);
  for (int plane = 2; plane <= 3; ++plane) {
    for (double kap : {1e-3, 0.5, -2.0}) {  // 1/m; up to 0.6 rad per element
      const int n = 5;
      const double Le = 0.3;
      Chain c = straight_chain(n, Le, 0.2, 0.1, test_material(), 900, false, kDir, kQ0);
      bonds::BeamSet set(c.beams, c.s, elastic_options());
      const Vec3 axis = plane == 2 ? e2 : e3;
      const double dphi = kap * Le;
      for (int k = 0; k <= n; ++k) {
        c.s.q[k] = Quat(Eigen::AngleAxisd(k * dphi, axis)) * c.s.q[k];
        if (k > 0)
          c.s.x[k] = c.s.x[k - 1] + Le * (Quat(Eigen::AngleAxisd((k - 0.5) * dphi, axis)) * kDir);
      }
      beam_loads(set, c.s);
      const double I = plane == 2 ? c.beams[0].sec.I2 : c.beams[0].sec.I3;
      const double M = c.beams[0].E * I * kap;
      // Unit-rotation moment scale; the force check also covers the axial stiffness (chord error ~ ulps).
      const double tol = kAccumulated * std::max(c.beams[0].k2_d, c.beams[0].k3_d);
      CHECK((c.s.torque[0] - M * axis).norm() < tol);
      CHECK((c.s.torque[n] + M * axis).norm() < tol);
      for (int k = 1; k < n; ++k) CHECK(c.s.torque[k].norm() < tol);
      for (int k = 0; k <= n; ++k) CHECK(c.s.force[k].norm() < kAccumulated * c.beams[0].k_ax * Le);
    }
  }
}

TEST_CASE("undeformed tangent: symmetric, six rigid modes, equals the Timoshenko matrix", "[beam][patch]") {
  // A stubby beam (L0 = 1.5 h) so that Phi ~ 1.4 and the shear terms of K_l are tested, not only Euler-Bernoulli.
  for (int orient = 0; orient < 2; ++orient) {
    const Vec3 dir = orient ? kDir : Vec3::UnitX();
    const Quat q0 = orient ? kQ0 : Quat::Identity();
    const double L0 = 0.15, b = 0.12, h = 0.1;
    Chain c = straight_chain(1, L0, b, h, test_material(), 900, false, dir, q0);
    bonds::BeamSet set(c.beams, c.s, elastic_options());
    const Eigen::MatrixXd K = fd_tangent(set, c.s, 1e-6 * L0, 1e-6);
    // Closed form in world coordinates: T K_l T^T with T = blockdiag(E0, E0, E0, E0).
    const auto& bm = c.beams[0];
    const auto k0 = bonds::beam_kinematics(bm, c.s.x[0], c.s.q[0], c.s.x[1], c.s.q[1]);
    Eigen::Matrix<double, 12, 12> T = Eigen::Matrix<double, 12, 12>::Zero();
    for (int blk = 0; blk < 4; ++blk) T.block<3, 3>(3 * blk, 3 * blk) = k0.E;
    const Eigen::MatrixXd Kc = T * bonds::local_stiffness(bm) * T.transpose();
    Eigen::VectorXd sc(12);
    for (int i = 0; i < 12; ++i) sc[i] = (i % 6) < 3 ? 1.0 : 1.0 / L0;
    const Eigen::MatrixXd Ks = sc.asDiagonal() * K * sc.asDiagonal();
    const Eigen::MatrixXd Kcs = sc.asDiagonal() * Kc * sc.asDiagonal();
    const double kmax = Kcs.cwiseAbs().maxCoeff();
    CHECK((Ks - Ks.transpose()).cwiseAbs().maxCoeff() / kmax < kFdTol);
    CHECK((Ks - Kcs).cwiseAbs().maxCoeff() / kmax < kFdTol);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Ks + Ks.transpose()));
    const Eigen::VectorXd lam = es.eigenvalues();  // ascending
    const double lmax = lam.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i) CHECK(std::abs(lam[i]) / lmax < kFdTol);
    CHECK(lam[6] / lmax > 1e-3);
    // Phi of vertical bending is ~1.4 here: the shear part of K_l is really exercised.
    CHECK(bm.phi2 > 1.0);
  }
}
