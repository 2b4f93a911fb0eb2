// Rung `beam` — first bending frequency of a cantilever chain of rigid particles.
//
// Claim: a cantilever of N box particles (segment length Le = L/N, the tip particle half a segment; each
// particle carries the mass rho b h Le of its segment and the inertia of its box) joined by co-rotational beams
// has a first (vertical) bending frequency that converges to the Euler-Bernoulli value
//   omega_1 = (1.87510407)^2 sqrt(E I / (rho A L^4))   (Timoshenko, Young & Weaver 1974)
// at second order in 1/N (lumped mass and block rotary inertia are O(Le^2) perturbations).
// Method: the linearised stiffness is the central-difference tangent of the beam loads (through the full
// co-rotational kernel) and the mass matrix is the particles' (m, m, m, I1, I2, I3); the generalised
// eigenproblem K phi = omega^2 M phi is solved densely.
// Reference choice: slender (L/h = 200) so that the Timoshenko corrections (shear, section rotary inertia)
// are ~ 5e-5 relative, below the discretisation error at the finest N used (~ 1e-3).
// Tolerances: observed order 2 +- 0.15 on the pairs (4, 8), (8, 16); ceiling 3e-3 at N = 16 (measured error
// 2.5e-3, i.e. ~0.65/N^2: the lumped half tip mass and the block rotary inertia); FD tangent error ~ 1e-8.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include "beam_fixtures.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

TEST_CASE("first bending frequency of a cantilever chain converges to Euler-Bernoulli", "[beam][frequency]") {
  const double h = 0.01, b = 0.03, L = 200 * h, rho = 900.0;
  const auto mat = test_material();
  const auto sec = bonds::BeamSection::rectangle(b, h);
  const double beta1 = 1.87510407;
  const double w_ref = beta1 * beta1 * std::sqrt(mat.E * sec.I2 / (rho * sec.A * L * L * L * L));
  std::vector<double> errs;
  for (int n : {4, 8, 16}) {
    Chain c = straight_chain(n, L / n, b, h, mat, rho, true);
    bonds::BeamSet set(c.beams, c.s, elastic_options());
    const Eigen::MatrixXd K = fd_tangent(set, c.s, 1e-7 * L / n, 1e-7);
    // Free DOFs: particles 1..n.
    const int nf = 6 * n;
    const Eigen::MatrixXd Kf = 0.5 * (K.bottomRightCorner(nf, nf) + K.bottomRightCorner(nf, nf).transpose());
    Eigen::VectorXd Md(nf);
    for (int p = 1; p <= n; ++p) {
      Md.segment<3>(6 * (p - 1)).setConstant(c.s.mass[p]);
      Md.segment<3>(6 * (p - 1) + 3) = c.s.inertia[p];  // body frames aligned with the world here
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kf, Eigen::MatrixXd(Md.asDiagonal()));
    const double w1 = std::sqrt(es.eigenvalues()[0]);
    // The mode is vertical bending: its largest translational component is along z.
    const Eigen::VectorXd phi = es.eigenvectors().col(0);
    CHECK(std::abs(phi[6 * (n - 1) + 2]) > 10 * std::abs(phi[6 * (n - 1) + 1]));
    const double err = std::abs(w1 - w_ref) / w_ref;
    INFO("N = " << n << " omega_1 = " << w1 << " reference " << w_ref << " rel err " << err);
    CHECK(err < 0.05);
    errs.push_back(err);
  }
  for (std::size_t k = 1; k < errs.size(); ++k)
    CHECK(observed_order(errs[k - 1], errs[k]) == Approx(2.0).margin(0.15));
  CHECK(errs.back() < 3e-3);
}
