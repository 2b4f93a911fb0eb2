// ridgedem/integrate/stable_step.hpp — the stable step of explicit central differences: each force term's most
// restrictive mode (omega, zeta) gives dt_crit = (2/omega)(sqrt(1 + zeta^2) - zeta) (Belytschko et al. 2000 §6.2);
// the estimate is their minimum. measure_stable_step() linearises the forces and bisects on the spectral radius of
// the step operator (verification, small systems). lib/MODEL.md §6.
#pragma once
#include <functional>
#include <limits>
#include <span>
#include <string>

#include "core/force_term.hpp"
#include "core/particle_state.hpp"

namespace ridgedem::integrate {

/// dt_crit of one damped mode [s]; +inf when omega = 0.
double critical_step(double omega, double zeta);

/// Which estimate sets dt_crit: the spectrum of the assembled system (spectral_step.hpp) with the hints of what it
/// cannot see, or the terms' hints alone (the per-particle lattice bound; the estimate of ridgedem <= 0.4).
enum class StepEstimate { spectral, bound };

struct StableStep {
  double dt_crit = std::numeric_limits<double>::infinity();  ///< the estimate in force [s]
  double omega = 0.0;                                        ///< of the limiting mode [rad/s]
  double zeta = 0.0;
  std::string where = "no stiffness";                        ///< origin of the limiting mode
  StepEstimate method = StepEstimate::spectral;
  // Both estimates, whichever is in force:
  double dt_spectral = std::numeric_limits<double>::infinity();  ///< min(spectral, uncovered hints) [s]
  std::string where_spectral = "no stiffness";
  double dt_bound = std::numeric_limits<double>::infinity();     ///< min over all hints [s]
  std::string where_bound = "no stiffness";
  int lanczos_iterations = 0;
};

/// The stable step at the given state: the terms' hints (stability()) and the spectral estimate of their
/// linearisations (add_linearisation()); `method` picks which one is dt_crit.
StableStep estimate_stable_step(const ParticleState& state, std::span<const ForceTerm* const> terms,
                                StepEstimate method = StepEstimate::spectral);

/// Adds the forces and torques at state's x, q, v, omega into state.force / state.torque (which the caller
/// zeroes); must be stateless (no history updates), e.g. gravity + buoyancy or test springs.
using ForceFunction = std::function<void(ParticleState&)>;

struct MeasuredStableStep {
  double omega_max = 0.0;  ///< sqrt of the largest eigenvalue of M⁻¹K by power iteration [rad/s]
  double dt_crit = std::numeric_limits<double>::infinity();  ///< bisection on rho(A(dt)) = 1 [s]
  int dofs = 0;            ///< number of free dofs linearised (6 per free particle)
};

/// Measures the stability limit at `state` (free particles only). `dq` is the finite-difference step for
/// positions [m] (rotations use dq / body size), `dv` for velocities [m/s]. Cost O((6N)^3); N ≲ 20.
MeasuredStableStep measure_stable_step(const ParticleState& state, const ForceFunction& forces, double dq,
                                       double dv, double dt_upper);

}  // namespace ridgedem::integrate
