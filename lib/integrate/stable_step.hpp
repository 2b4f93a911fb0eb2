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

struct StableStep {
  double dt_crit = std::numeric_limits<double>::infinity();  ///< [s]
  double omega = 0.0;                                        ///< of the limiting mode [rad/s]
  double zeta = 0.0;
  std::string where = "no stiffness";                        ///< origin of the limiting mode
};

/// Minimum of the terms' critical steps at the given state.
StableStep estimate_stable_step(const ParticleState& state, std::span<const ForceTerm* const> terms);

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
