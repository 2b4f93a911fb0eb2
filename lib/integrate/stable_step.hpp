// ridgedem/integrate/stable_step.hpp — the stable time step of explicit central differences.
//
// Estimate: every force term reports its most restrictive mode (omega, zeta) (core/force_term.hpp); the
// central-difference limit of a damped mode with damping evaluated at the lagged velocity is
//   dt_crit = (2/omega) (sqrt(1 + zeta^2) − zeta)
// (Belytschko, Liu & Moran 2000, Nonlinear Finite Elements, §6.2; the amplification matrix of
// v^{n+½} = v^{n−½} + dt(−omega² x^n − 2 zeta omega v^{n−½}), x^{n+1} = x^n + dt v^{n+½} has spectral radius 1
// exactly there). The estimate is the minimum over all terms (buoyancy contributes each body's heave mode).
//
// Measurement (verification): the force function is linearised by central finite differences about a state
// (K = −∂F/∂q, C = −∂F/∂q̇ over the 6 rigid-body dofs of each free particle, rotations as small world-frame
// rotation vectors, generalised mass diag(m, R J Rᵀ)); omega_max² is the largest eigenvalue of M⁻¹K by power
// iteration, and dt_crit is found by bisection on the spectral radius of the linearised step operator
//   [x; dt v]^{n+1} = A(dt) [x; dt v]^n  (dense eigenvalues; small systems only).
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
