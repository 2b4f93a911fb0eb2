// ridgedem/core/energy_ledger.hpp — the energy ledger: stored energies and cumulative dissipation [J].
// Balance: work_in + initial total = kinetic + potentials + stored elastic + all dissipation (+ round-off).
#pragma once
#include <cmath>
#include <limits>

namespace ridgedem {

struct EnergyLedger {
  // Input
  double work_in = 0.0;            ///< work done on the system by prescribed (kinematic) bodies
  // Stored
  double kinetic = 0.0;            ///< translational + rotational kinetic energy of free bodies
  double gravity_potential = 0.0;  ///< m g z (relative to z = 0)
  double buoyancy_potential = 0.0; ///< potential of the hydrostatic force (rho_w g ∫ submerged (−z) dV, sign per hydro/)
  double beam_elastic = 0.0;       ///< strain energy in intact/softening beams
  double contact_elastic = 0.0;    ///< stored contact potential W(V - V_p)
  // Dissipated (cumulative)
  double beam_damping = 0.0;
  double fracture = 0.0;
  double contact_viscous = 0.0;
  double contact_plastic = 0.0;
  double contact_friction = 0.0;
  double drag = 0.0;

  double stored() const {
    return kinetic + gravity_potential + buoyancy_potential + beam_elastic + contact_elastic;
  }
  double dissipated() const {
    return beam_damping + fracture + contact_viscous + contact_plastic + contact_friction + drag;
  }
};

/// Where the ledger's closure is measured from: H0 = stored + dissipated − work_in, the work put in so far W0, and
/// S0 = kinetic + beam and contact elastic energy, all at the start (of the run, or of a changed step).
struct LedgerStart {
  double H0 = 0.0, W0 = 0.0, S0 = 0.0;  ///< [J]
  static LedgerStart of(const EnergyLedger& e) {
    return {e.stored() + e.dissipated() - e.work_in, e.work_in,
            std::abs(e.kinetic) + std::abs(e.beam_elastic) + std::abs(e.contact_elastic)};
  }
};

/// The closure (H − H0)/(work_in − W0 + S0) of the ledger `now` since `start` (lib/MODEL.md §6): the share of the
/// energy put in that the scheme made up. NaN while the energy put in is below the round-off floor, 1e-9 of the
/// potentials (their datum is arbitrary, their round-off is not), or when H0 is not finite.
inline double ledger_closure(const LedgerStart& start, const EnergyLedger& now) {
  const double put_in = now.work_in - start.W0 + start.S0;
  const double floor = 1e-9 * (std::abs(now.gravity_potential) + std::abs(now.buoyancy_potential));
  if (!std::isfinite(start.H0) || !(put_in > floor)) return std::numeric_limits<double>::quiet_NaN();
  return (now.stored() + now.dissipated() - now.work_in - start.H0) / put_in;
}

}  // namespace ridgedem
