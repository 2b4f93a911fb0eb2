// ridgedem/bonds/dynamic_relaxation.hpp — quasi-static equilibrium of a beam lattice by dynamic relaxation.
//
// Method: explicit pseudo-dynamics with fictitious masses and kinetic damping (Cundall 1976; Underwood 1983;
// Barnes 1999): unit pseudo time step, per-particle translational and rotational fictitious masses
// m = safety * (1/4) * sum of Gershgorin row bounds of the incident beams' linear stiffness (so the undamped
// pseudo dynamics is stable, lambda_max(M^-1 K) <= 4 / safety), and every time the fictitious kinetic energy
// drops the velocities are reset to zero (the system is then near a kinetic-energy peak, i.e. a potential
// minimum along its path). Beam damping is switched off during relaxation (it does not change the equilibrium);
// the failure history IS updated, so softening and breaking under quasi-static load are allowed.
//
// Convergence criterion: || r || <= tolerance * max(|| f_ref ||, force_floor), where r collects the residual
// force and moment/length_scale on every free DOF (beam loads + applied loads) and f_ref collects the applied
// loads together with the reactions on the fixed DOFs (so displacement-controlled problems have a reference
// too). length_scale (default: mean L0) converts moments to forces. The residual cannot drop below the round-off
// of the beam forces, ~ eps |x| k per particle (positions are absolute), so a relaxation also counts as converged
// when || r || <= roundoff_floor = eps/2 max|x| sqrt(sum_p S_p^2), S_p the Gershgorin stiffness bound of
// particle p (reported in the result; use loads well above it, or a coarser tolerance, to make it irrelevant).
//
// Fixed DOFs: particles that are not Motion::free are fixed entirely; `fixed` optionally adds per-particle world
// DOF masks (bits 0..2: translation x, y, z; bits 3..5: rotation about x, y, z). Prescribed displacements are
// imposed by moving fixed particles before the call. Limits: conservative loads only (dead forces and torques).
#pragma once
#include <cstdint>
#include <vector>

#include "bonds/beam_set.hpp"
#include "core/particle_state.hpp"

namespace ridgedem::bonds {

struct RelaxationProblem {
  std::vector<Vec3> force;            ///< applied force per particle [N] (empty: none)
  std::vector<Vec3> torque;           ///< applied torque per particle [N m] (empty: none)
  std::vector<std::uint8_t> fixed;    ///< extra fixed-DOF masks per particle (empty: none)
};

struct RelaxationOptions {
  double tolerance = 1e-10;           ///< relative residual
  double force_floor = 1e-300;        ///< [N] lower bound of the reference norm
  std::int64_t max_iterations = 5'000'000;
  double mass_safety = 2.0;           ///< > 1; margin for geometric stiffness under large loads
  double length_scale = 0.0;          ///< [m]; 0 = mean beam length
};

struct RelaxationResult {
  bool converged = false;
  std::int64_t iterations = 0;
  double residual = 0.0;   ///< final || r || [N]
  double reference = 0.0;  ///< final || f_ref || [N]
  double roundoff_floor = 0.0;  ///< estimated round-off level of || r || [N]
  bool at_roundoff = false;     ///< converged on the round-off floor rather than on tolerance
};

/// Relaxes `state` (positions and orientations of free DOFs) to equilibrium with the beams and the loads.
/// Velocities in `state` are left untouched. Throws InstabilityError if the pseudo dynamics goes non-finite.
RelaxationResult relax(ParticleState& state, BeamSet& beams, const RelaxationProblem& problem,
                       const RelaxationOptions& options = {});

}  // namespace ridgedem::bonds
