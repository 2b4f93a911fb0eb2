// ridgedem/core/energy_ledger.hpp — the energy ledger: stored energies and cumulative dissipation [J].
// Balance: work_in + initial total = kinetic + potentials + stored elastic + all dissipation (+ round-off).
#pragma once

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

}  // namespace ridgedem
