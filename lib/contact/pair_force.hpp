// ridgedem/contact/pair_force.hpp — the force of one contact from its overlap: elastic part by the law,
// viscous part tied to the law's stiffness, no-tension clamp, plastic cap, incremental tangential spring with
// Coulomb limit, exact or centroid torque, and the step's dissipation. Model: MODEL.md §4.3.
// Lagged velocities v^{n−½}; allocation-free, thread-safe (const law).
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

/// The record of a pair found apart (V <= 0): its history is reset; the pair exerts nothing (evaluate_pair with
/// such an overlap does exactly this and returns a zero PairForce).
void evaluate_apart(ContactRecord& rec);

/// Evaluates one contact and updates its record (history and last-evaluation fields). `ov.volume <= 0`
/// means apart: the history is reset and nothing is exerted. dt [s] is the step.
void evaluate_pair(const PairSettings& s, const geometry::Overlap& ov, const PairKinematics& kin, double dt,
                   ContactRecord& rec, PairForce& out);

}  // namespace ridgedem::contact
