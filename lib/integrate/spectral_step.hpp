// ridgedem/integrate/spectral_step.hpp — the stable step from the spectrum of the assembled system: the largest
// eigenvalue of the mass-scaled stiffness M^-1/2 K M^-1/2 of the force terms' linearisation (core/force_term.hpp
// Linearisation: beams, touching contacts) by the Lanczos iteration, and the damping ratio of that mode from the
// Rayleigh quotient of the damping matrix. dt_crit = (2/omega)(sqrt(1 + zeta^2) - zeta) for that mode (Belytschko
// et al. 2000 §6.2). lib/MODEL.md §6.2.
//
// Why Lanczos: the per-particle lattice bound (BeamSet::stability) bounds omega_max from above by summing each
// beam's worst mode at a particle; on tessellated floes it sits at 0.53-0.58 of the measured limit. The extreme
// Ritz value of a Krylov space converges to omega_max^2 from below in tens of iterations even when the top of
// the spectrum is clustered (Parlett 1998, The Symmetric Eigenvalue Problem, ch. 13); adding the Ritz pair's
// residual norm |r| (some eigenvalue lies within |r| of the Ritz value, ibid. ch. 4) keeps the estimate on the
// safe side of what the iteration has not resolved.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/force_term.hpp"
#include "core/particle_state.hpp"

namespace ridgedem::integrate {

struct SpectralStep {
  double omega = 0.0;      ///< sqrt(theta + |r|) of the top Ritz pair [rad/s]; 0 when nothing is linearised
  double zeta = 0.0;       ///< damping ratio of that mode: y^T M^-1/2 C M^-1/2 y / (2 omega) [-]
  double dt_crit = std::numeric_limits<double>::infinity();  ///< [s]
  int iterations = 0;      ///< Lanczos steps taken
  double residual = 0.0;   ///< |r| / theta of the top Ritz pair [-]
  std::int32_t particle = -1;  ///< particle with the largest share of the mode
  double rotation_share = 0.0; ///< share of the mode in rotational dofs [-]
  int origin = -1;         ///< Linearisation::origin of the blocks holding most of the mode's strain energy
  double origin_share = 0.0;
};

struct SpectralOptions {
  int max_iterations = 300;      ///< Lanczos steps at most
  double tolerance = 1e-6;       ///< stop when |r| / theta or the change of theta over 10 steps is below this
};

/// The stable step of the free particles of `state` under `lin` (blocks touching only non-free particles are
/// ignored). Deterministic for any thread count (fixed start vector, per-block products gathered per particle in
/// a fixed order).
SpectralStep spectral_stable_step(const ParticleState& state, const Linearisation& lin,
                                  const SpectralOptions& options = {});

}  // namespace ridgedem::integrate
