// Rung `beam` (floe level) — effective Young's modulus and bending stiffness of the tessellated floe lattice.
//
// Claim: the CVT beam lattice of scene/floe_builder.hpp (MODEL.md §1.2, §2) behaves, away from its ends, like an
// isotropic plate with E_eff = 0.768 E (in-plane) and plate rigidity D_eff = 0.824 D, D = E h^3/(12(1 - nu^2)),
// nu = 0.3 input (out-of-plane), for dbar = 1.5 h. These need not be 1: MODEL.md §2.1 notes that a triangular
// lattice of axial springs alone has E_eff = 2/3 E and that beam bending/shear raise it; Lilja et al. (2019b)
// measured such factors but their numbers were not retrievable, so this rung MEASURES them (values in
// floe_reference.hpp, used by test_floe_plate and test_floe_cantilever) and asserts that they stay there.
//
// Method (floe_fixtures.hpp): strip 24 dbar x 8 dbar (222 cells), free-free, self-equilibrated end loads spread
// over the x = 0 and x = L edge cells by edge length, one centre cell pinned (zero reaction) against rigid motion,
// dynamic relaxation (bonds/dynamic_relaxation.hpp) to a relative residual 1e-9; strains and curvatures are
// least-squares fits on the cells in the middle half of the strip (outside the end boundary layers):
//   tension: E_eff = (F / (W h)) / eps_xx, nu_eff = -eps_yy / eps_xx;
//   bending (end moment M about y): kappa_xx, kappa_yy from w = a + b x + c y + kxx x^2/2 + kxy x y + kyy y^2/2;
//     EI_eff = M / kappa_xx, E_b = 12 EI_eff / (W h^3), nu_b = -kappa_yy / kappa_xx, D_eff = E_b h^3/(12(1-nu_b^2))
//     (free edges: the anticlastic curvature is unrestrained, so M/W = E_b h^3/12 kappa_xx for a Kirchhoff plate).
// Reference values (seeds 1..5): E_eff/E = 0.768 0.772 0.743 0.787 0.768 (mean 0.768, sigma 0.016 = 2.1 %),
//   nu_eff = 0.26 +- 0.012; D_eff/D = 0.8233 0.8256 0.8189 0.8263 0.8245 (mean 0.824, sigma 0.003 = 0.35 %),
//   EI_eff/(E W h^3/12) = 0.893, nu_b = 0.117 +- 0.002. In-plane values are independent of h/dbar (checked:
//   identical to 4 digits at dbar = h); at dbar = h, D_eff/D = 0.78 (more shear flexibility, Phi ~ 3).
// Width dependence (seed 1, documented, hidden test case "[.width]"): E_eff/E = 0.779, 0.768, 0.756 and
//   D_eff/D = 0.826, 0.823, 0.820 for W = 6, 8, 12 dbar: the clipped straight free edges are slightly stiffer
//   than the bulk (~ +0.29 dbar/W in E_eff/E), so the bulk E_eff/E is ~0.73 and the bulk D_eff/D ~0.815.
//   The strip values are what floe_reference.hpp records; the plate rung's tolerance covers the ~1 % in D.
// Tolerances: the runs are deterministic for a fixed seed, so the bands guard against physics changes while
//   allowing for tessellation randomness: each of the 3 seeds tested must lie within 3 sigma_seed of the 5-seed
//   mean (E: +-6.5 %, D: +-1.2 %, nu: +-0.04 / +-0.008) and the 3-seed mean within 3 sigma/sqrt(3) (E: +-3.7 %,
//   D: +-0.7 %). Linearity: loads give strains ~1e-4 (tension) and curvature radii ~1e4 h, so geometric
//   nonlinearity is < 1e-4 relative. The relaxation residual 1e-9 moves the fitted slopes by < 1e-6.
// Can it fail? Dropping the in-plane beam bending (axial springs only) gives ~2/3 E (-13 %), dropping torsion
//   or the Timoshenko shear term moves D by far more than 1 %.
#include <catch2/catch.hpp>
#include <cstdio>

#include "floe/floe_fixtures.hpp"
#include "floe/floe_reference.hpp"

using namespace ridgedem;
using namespace ridgedem::verify::floe;

namespace {
constexpr double kH = 1.0, kDbar = 1.5;
bonds::BeamMaterial material() {
  bonds::BeamMaterial m;
  m.E = 1.0e9;
  m.nu = 0.3;
  return m;
}
double plate_D(const bonds::BeamMaterial& m, double h) { return m.E * h * h * h / (12.0 * (1.0 - m.nu * m.nu)); }
}  // namespace

TEST_CASE("floe lattice: effective Young's modulus and plate rigidity (3 seeds)", "[beam][floe]") {
  const auto mat = material();
  double sumE = 0.0, sumD = 0.0;
  for (std::uint64_t seed : {1, 2, 3}) {
    Patch p = make_patch(24 * kDbar, 8 * kDbar, kH, kDbar, seed, mat, -0.5 * kH);
    const TensionResult t = measure_tension(p, 1.0e5);  // eps ~ 1.3e-4
    const BendingResult b = measure_bending(p, 1.0e3);  // kappa ~ 1e-6 / m
    const double rE = t.E_eff / mat.E, rD = b.D_eff / plate_D(mat, kH);
    const double rEI = b.EI_eff / (mat.E * p.W * kH * kH * kH / 12.0);
    std::printf("seed %llu: cells %zu beams %zu  E_eff/E = %.4f nu_eff = %.3f (DR %lld it)  D_eff/D = %.4f "
                "EI_eff/EI = %.4f nu_b = %.4f (DR %lld it)\n",
                static_cast<unsigned long long>(seed), p.sys.state.size(), p.floe.beams.size(), rE, t.nu_eff,
                static_cast<long long>(t.dr.iterations), rD, rEI, b.nu_b, static_cast<long long>(b.dr.iterations));
    REQUIRE(t.dr.converged);
    REQUIRE(b.dr.converged);
    CHECK(std::abs(rE / kYoungRatio - 1.0) < 0.065);
    CHECK(std::abs(t.nu_eff - kPoissonInPlane) < 0.04);
    CHECK(std::abs(rD / kPlateRigidityRatio - 1.0) < 0.012);
    CHECK(std::abs(rEI / kStripBendingRatio - 1.0) < 0.012);
    CHECK(std::abs(b.nu_b - kPoissonBending) < 0.008);
    sumE += rE;
    sumD += rD;
  }
  std::printf("3-seed means: E_eff/E = %.4f  D_eff/D = %.4f\n", sumE / 3, sumD / 3);
  CHECK(std::abs(sumE / 3 / kYoungRatio - 1.0) < 0.037);
  CHECK(std::abs(sumD / 3 / kPlateRigidityRatio - 1.0) < 0.007);
}

TEST_CASE("floe lattice: width dependence of the strip moduli (documentation)", "[.width]") {
  const auto mat = material();
  for (double wc : {6.0, 8.0, 12.0}) {
    Patch p = make_patch(3 * wc * kDbar, wc * kDbar, kH, kDbar, 1, mat, -0.5 * kH);
    const TensionResult t = measure_tension(p, 1.0e5);
    const BendingResult b = measure_bending(p, 1.0e3);
    std::printf("W = %g dbar: E_eff/E = %.4f  D_eff/D = %.4f\n", wc, t.E_eff / mat.E, b.D_eff / plate_D(mat, kH));
  }
}
