// ridgedem/contact/contact_params.hpp — the parameters of the polyhedral contact model (MODEL.md §4).
//
// Plain data; the [contact] section of a case maps onto it (io/ does the mapping). Units are SI. validate()
// throws InputError naming the offending key. Defaults are those of MODEL.md §10 where the paper is silent.
#pragma once
#include <string>

namespace ridgedem::contact {

struct ContactParams {
  /// Force law registry key ("volume_potential" = W(V) = k_V V^2/(2 A_ref), energy conserving;
  /// "volume_linear" = |f_e| = k_V V along S/|S|, Hopkins/Yade-type).
  std::string law = "volume_potential";
  double k_v = 0.0;               ///< volumetric stiffness k_V [N/m^3] (= E / l_c, MODEL.md §4.3)
  double a_ref = 0.0;             ///< reference area A_ref [m^2] of the potential law; <= 0: |S| at contact opening
  double damping_ratio = 0.0;     ///< zeta_c [-] of the normal (and tangential) contact mode
  double plastic_limit = 0.0;     ///< sigma_p [Pa]: cap f_n <= sigma_p A_c; <= 0: no cap
  double friction = 0.0;          ///< Coulomb coefficient mu [-]
  double tangential_ratio = 0.5;  ///< alpha_t [-]: k_t = alpha_t * (normal stiffness dF_n/ddelta)
  /// Lever of the elastic force: "exact" (torque = -W'(V) dV/dtheta, energy conserving) or "centroid"
  /// (elastic force applied at the overlap centroid, the paper's choice).
  std::string torque = "exact";
  double skin = 0.0;              ///< Verlet skin [m]: AABBs inflated by skin/2; rebuild when a vertex moved > skin/2
  /// A body whose AABB extent exceeds this many times the median extent is tested against all others instead
  /// of being binned (walls, the rigid floe) [-].
  double large_body_factor = 4.0;
  /// Skip the narrow phase of pairs proven apart until their bodies can have closed the gap (apart_certificate.hpp).
  /// Exact: the same bits either way; off only to check that (verification/contact/test_apart_skip.cpp).
  bool skip_apart = true;

  /// Throws InputError if a value is out of range (k_v <= 0, negative ratios, unknown torque option, skin < 0).
  void validate() const;
};

}  // namespace ridgedem::contact
