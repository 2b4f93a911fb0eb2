// ridgedem/contact/pair_force.hpp — the force of one contact from its overlap: elastic (by the law), viscous,
// no-tension clamp, plastic cap and incremental tangential spring with Coulomb limit (model.md §4.3).
//
// Model (i < j, S = dV/dx_i points from i into j, n = S/|S|, A_c = |S|, x_c = overlap centroid):
//   V_e = max(0, V - V_p); elastic pressure g = law(V_e, A_c, A_ref); elastic normal force f_e = g A_c.
//   Relative velocity at x_c: v_r = v_i + w_i x (x_c - x_i) - v_j - w_j x (x_c - x_j); approach rate
//   ddelta/dt = (dV/dt)/A_c = n.v_r (Feng 2021; Hopkins 1992).
//   Viscous f_v = c_n ddelta/dt, c_n = 2 zeta_c sqrt(m* k_n), k_n = law's dF_n/ddelta, so the realised damping
//   ratio of the linearised contact is zeta_c.
//   f_n = clamp(f_e + f_v, 0, sigma_p A_c); when capped, V_p grows (never shrinks, never beyond V) so that
//   the elastic part alone is sigma_p A_c - f_v; plastic work = g * dV_p (the elastic force's work on dV_p).
//   Tangential: f_t rotated onto the current plane (projected, magnitude kept), f_t -= k_t v_t dt,
//   k_t = alpha_t k_n, |f_t| <= mu f_n; friction work = (|f_trial| - mu f_n) mu f_n / k_t (slip x force).
//   Force on i: -g S - (f_n - f_e) n + f_t; on j the opposite. Elastic torque: "exact" -g dV/dtheta
//   (overlap.hpp), or "centroid" lever (x_c - x). Viscous, plastic and tangential parts act at x_c.
//   With f_n = 0 (no-tension clamp) the contact exerts nothing; the released elastic energy is booked as
//   viscous dissipation.
// Known property of the "exact" elastic torque (verification/contact/test_twist.cpp): for a face-to-face contact
// twisted about its normal, V has a maximum (a kink, dV/dtheta = -/+ delta a^2/2 for squares of side a) at the
// aligned position, so tau = -W'(V) dV/dtheta turns the bodies further apart: a negative twist stiffness, with a
// torque of about f_e delta/2 (delta = V/A_c). It is conservative (the potential decreases) and small (lever
// delta/2), but nothing elastic resists twist: the centroid lever gives no twist torque at all, and the
// tangential spring acts at the centroid, which a twist about the normal through it does not move.
// Energies per step: viscous (f_n - f_e) ddelta/dt dt, plastic, friction. All >= 0 up to round-off.
// Velocities are the lagged v^{n-1/2} (standard explicit DEM). Allocation-free, thread-safe (const law).
#pragma once
#include "contact/contact_history.hpp"
#include "contact/contact_params.hpp"
#include "contact/force_law.hpp"
#include "geometry/overlap.hpp"

namespace ridgedem::contact {

/// The two bodies as seen by one contact.
struct PairKinematics {
  Vec3 x_i = Vec3::Zero(), x_j = Vec3::Zero();      ///< centroids [m]
  Vec3 v_i = Vec3::Zero(), v_j = Vec3::Zero();      ///< velocities [m/s]
  Vec3 w_i = Vec3::Zero(), w_j = Vec3::Zero();      ///< angular velocities, world [rad/s]
  double m_eff = 0.0;                               ///< m* [kg] (m_i against a body that does not move freely)
};

struct PairForce {
  Vec3 force_i = Vec3::Zero();   ///< on i [N]; j gets -force_i
  Vec3 torque_i = Vec3::Zero();  ///< on i about x_i [N m]
  Vec3 torque_j = Vec3::Zero();  ///< on j about x_j [N m]
  double d_viscous = 0.0, d_plastic = 0.0, d_friction = 0.0;  ///< dissipated this step [J]
  bool carrying = false;         ///< f_n > 0 or f_t != 0
};

/// Settings shared by all pairs of one model (resolved from ContactParams once).
struct PairSettings {
  const ForceLaw* law = nullptr;
  double a_ref = 0.0;            ///< <= 0: |S| at contact opening
  double zeta = 0.0, sigma_p = 0.0, mu = 0.0, alpha_t = 0.5;
  bool exact_torque = true;
  static PairSettings from(const ContactParams& p, const ForceLaw& law);
};

/// Evaluates one contact and updates its record (history and last-evaluation fields). `ov.volume <= 0`
/// means apart: the history is reset and nothing is exerted. dt [s] is the step.
void evaluate_pair(const PairSettings& s, const geometry::Overlap& ov, const PairKinematics& kin, double dt,
                   ContactRecord& rec, PairForce& out);

}  // namespace ridgedem::contact
