// ridgedem/run/series_table.cpp — the columns every run writes (see series_table.hpp).
#include "run/series_table.hpp"

namespace ridgedem::run {

std::vector<Column> base_columns() {
  using L = const EnergyLedger&;
  auto energy = [](const char* name, double (*get)(L)) {
    return Column{name, "J", [get](const Sample& s) { return get(s.ledger()); }};
  };
  return {
      {"time", "s", [](const Sample& s) { return s.sim.time(); }},
      {"step", "1", [](const Sample& s) { return static_cast<double>(s.sim.step_index()); }},
      energy("E_kinetic", [](L e) { return e.kinetic; }),
      energy("E_gravity_potential", [](L e) { return e.gravity_potential; }),
      energy("E_buoyancy_potential", [](L e) { return e.buoyancy_potential; }),
      energy("E_beam_elastic", [](L e) { return e.beam_elastic; }),
      energy("E_contact_elastic", [](L e) { return e.contact_elastic; }),
      energy("E_work_in", [](L e) { return e.work_in; }),
      energy("E_beam_damping", [](L e) { return e.beam_damping; }),
      energy("E_fracture", [](L e) { return e.fracture; }),
      energy("E_contact_viscous", [](L e) { return e.contact_viscous; }),
      energy("E_contact_plastic", [](L e) { return e.contact_plastic; }),
      energy("E_contact_friction", [](L e) { return e.contact_friction; }),
      energy("E_drag", [](L e) { return e.drag; }),
      energy("E_stored", [](L e) { return e.stored(); }),
      energy("E_dissipated", [](L e) { return e.dissipated(); }),
      energy("E_balance", [](L e) { return e.stored() + e.dissipated() - e.work_in; }),
  };
}

}  // namespace ridgedem::run
