// ridgedem/bonds/beam_damping.hpp — how the paper's damping ratio (zeta = 0.75, [P Table 2]) becomes the per-beam
// viscous coefficients, chosen by name.
//
// Every model sets the four stiffness-proportional coefficients beta_g [s] of a beam (g = axial, torsion,
// bending about e2, bending about e3); the damping natural forces are beta_g K_g d'_g (beam.hpp), so each
// eigenmode of a group has the damping ratio zeta = beta_g omega / 2. The mapping of zeta to coefficients in
// A3D-DEM is not published (MODEL.md §2.4 [I]); the registered models are:
//   "stiffness_proportional" (default): beta = 2 zeta / omega_axial for all groups, omega_axial = sqrt(k_ax/m*),
//       m* = m_i m_j/(m_i + m_j): the two-particle axial mode has exactly zeta; slower modes get less.
//   "modal": beta_g = 2 zeta / omega_g per group, omega_g the highest two-particle mode of the group: every
//       group's highest two-particle mode has exactly zeta.
//   "none": undamped.
// Parameter: "zeta" (default 0.75). Damping never enters the failure criterion (elastic forces only).
#pragma once
#include <memory>
#include <string>

#include "bonds/beam.hpp"
#include "bonds/registry.hpp"

namespace ridgedem::bonds {

class BeamDamping {
 public:
  virtual ~BeamDamping() = default;
  virtual std::string key() const = 0;
  /// Sets bm.beta from the beam and the current masses and inertias of its two particles.
  virtual void configure(Beam& bm, const ParticleState& state) const = 0;
};

/// The registry of damping models ("stiffness_proportional", "modal", "none", and any added at run time).
Registry<BeamDamping>& damping_registry();

}  // namespace ridgedem::bonds
