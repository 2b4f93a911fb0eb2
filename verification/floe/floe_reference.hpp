// verification/floe/floe_reference.hpp — the effective elastic constants of the tessellated floe lattice, as
// measured by test_floe_moduli.cpp (which asserts that they stay there) and used by the other floe rungs.
//
// Lattice: CVT prisms (geometry/floe_tessellation.hpp) with mean neighbour distance dbar = 1.5 h (the paper's
// lab-scale ratio), beams b x h Timoshenko with input E, nu = 0.3 (MODEL.md §2). Strip 24 dbar x 8 dbar, seeds
// 1..5, free-free, dynamic relaxation to a relative residual 1e-9.
#pragma once

namespace ridgedem::verify::floe {

/// In-plane: E_eff / E (uniaxial traction over the strip section W h / fitted mid-strip strain). Independent of
/// h / dbar (the in-plane lattice is scale-free). Seeds 1..5: 0.768 0.772 0.743 0.787 0.768 (sigma 0.016).
inline constexpr double kYoungRatio = 0.768;
/// In-plane Poisson ratio of the lattice (seeds 1..5: 0.260 0.260 0.279 0.245 0.255).
inline constexpr double kPoissonInPlane = 0.260;
/// Out-of-plane: plate rigidity D_eff / D, D = E h^3 / (12 (1 - nu^2)) with the input nu = 0.3, and
/// D_eff = E_b h^3 / (12 (1 - nu_b^2)), E_b = 12 EI_eff / (W h^3), nu_b the anticlastic ratio; dbar = 1.5 h.
/// Seeds 1..5: 0.8233 0.8256 0.8189 0.8263 0.8245 (sigma 0.003).
inline constexpr double kPlateRigidityRatio = 0.824;
/// Strip bending: EI_eff / (E W h^3 / 12), dbar = 1.5 h (seeds 1..5: 0.892 0.895 0.887 0.896 0.894).
inline constexpr double kStripBendingRatio = 0.893;
/// Anticlastic (bending) Poisson ratio nu_b = -kappa_yy / kappa_xx, dbar = 1.5 h (0.118 0.117 0.119 0.114 0.115).
inline constexpr double kPoissonBending = 0.117;

}  // namespace ridgedem::verify::floe
