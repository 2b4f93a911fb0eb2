// ridgedem/bonds/softening_law.hpp — post-onset softening of a beam, chosen by name (MODEL.md §3.4).
//
// A law is a scalar damage D(kappa) in [0, 1] of the history variable kappa = max over time of the
// stress-to-strength ratio s (irreversible); D = 0 for kappa <= 1, the beam is removed when D reaches 1.
// (1 - D) multiplies the elastic and the damping forces. Dissipation: for a damage model the stored energy is
// (1 - D) U0 (U0 the undamaged strain energy), so the dissipation rate is U0 dD. Along any proportional load
// path U0 = U0(s=1) s^2, hence the dissipation from kappa_a to kappa_b is exactly
//   (U0 / kappa^2) [Gamma(kappa_b) - Gamma(kappa_a)],  Gamma(kappa) = integral_1^kappa k^2 D'(k) dk,
// which BeamSet books to the ledger with the current U0 and kappa (exact for any step size on proportional
// paths such as a quasi-static pull; a first-order estimate otherwise, and never negative).
// Registered laws:
//   "linear_cohesive" (default) — see softening_linear_cohesive.cpp;
//   "brittle" — D jumps to 1 at onset and the whole stored energy is dissipated.
#pragma once
#include <string>

#include "bonds/beam.hpp"
#include "bonds/registry.hpp"

namespace ridgedem::bonds {

class SofteningLaw {
 public:
  virtual ~SofteningLaw() = default;
  virtual std::string key() const = 0;
  /// Sets the law's per-beam parameters (bm.w_c) from bm.sigma_f, bm.G_f, bm.u0; throws InputError if the
  /// beam cannot follow the law (e.g. a fracture energy below the elastic energy at onset).
  virtual void configure(Beam& bm) const = 0;
  /// D(kappa) in [0, 1].
  virtual double damage(const Beam& bm, double kappa) const = 0;
  /// Gamma(kappa) = integral_1^kappa k^2 D'(k) dk (0 for kappa <= 1) [-].
  virtual double dissipation_integral(const Beam& bm, double kappa) const = 0;
};

Registry<SofteningLaw>& softening_registry();

}  // namespace ridgedem::bonds
