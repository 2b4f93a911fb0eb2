// ridgedem/bonds/dynamic_relaxation.hpp — quasi-static equilibrium of a beam lattice by dynamic relaxation
// (Cundall 1976; Underwood 1983; Barnes 1999): fictitious masses from Gershgorin bounds, kinetic damping, beam
// damping off, failure history updated. Conservative (dead) loads only; for verification (MODEL.md §6).
#pragma once
#include <cstdint>
#include <vector>

#include "bonds/beam_set.hpp"
#include "core/particle_state.hpp"

namespace ridgedem::bonds {

// Convergence: || r || <= tolerance · max(|| f_ref ||, force_floor), r the residual forces and moments/length_scale
// on the free DOFs, f_ref the applied loads and the reactions on fixed DOFs (length_scale default: mean L0); or
// || r || <= roundoff_floor = eps/2 max|x| sqrt(Σ_p S_p²) (S_p the particle's Gershgorin bound), the floor of the
// beam forces' round-off. Non-free particles are fixed; `fixed` adds per-particle DOF masks (bits 0–2
// translation x, y, z; 3–5 rotation). Prescribed displacements: move fixed particles before the call.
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
