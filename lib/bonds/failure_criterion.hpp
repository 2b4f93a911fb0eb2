// ridgedem/bonds/failure_criterion.hpp — mixed-mode failure onset of a beam, chosen by name (MODEL.md §3.2-3.3).
//
// A criterion maps the normalised stress state (sn = sigma/sigma_f, tn = tau/tau_f; sigma tension positive,
// tau >= 0, the end stress measures of beam.hpp) to the stress-to-strength ratio s: the factor by which the
// strengths must be scaled for the state to lie on the failure surface (degree 1 in stress; onset at s = 1),
// and splits s into tension and shear shares for the failure log. Registered:
//   "schreyer_parabola" (default): F = tn^2 + sn - 1 (Schreyer et al. 2006 decohesion surface, form recalled,
//       unverified [K]); s = (sn + sqrt(sn^2 + 4 tn^2))/2; shares tension = sn/s, shear = tn^2/s^2 (they add to
//       1 because s^2 = sn s + tn^2); pure compression never fails.
//   "elliptic": sn_+^2 + tn^2 = 1 (sn_+ = max(sn, 0)); s = sqrt(sn_+^2 + tn^2); shares sn_+^2/s^2, tn^2/s^2.
// Parameter of both: "with_torsion" (0 default, 1: tau includes |T|/W_T).
#pragma once
#include <string>

#include "bonds/registry.hpp"

namespace ridgedem::bonds {

struct ModeShares {
  double tension = 0.0;  ///< share of s carried by the normal stress (negative under compression) [-]
  double shear = 0.0;    ///< share carried by the shear stress [-]
};

class FailureCriterion {
 public:
  virtual ~FailureCriterion() = default;
  virtual std::string key() const = 0;
  /// Stress-to-strength ratio s(sn, tn) >= 0.
  virtual double ratio(double sn, double tn) const = 0;
  virtual ModeShares shares(double sn, double tn) const = 0;
  bool with_torsion = false;  ///< whether tau includes the torsional shear |T|/W_T
};

Registry<FailureCriterion>& criterion_registry();

}  // namespace ridgedem::bonds
