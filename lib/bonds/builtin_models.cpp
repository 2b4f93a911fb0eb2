// ridgedem/bonds/builtin_models.cpp — the registries of beam models and the list of built-in model files.
// Adding a model: write its file with a register_<key>() function and add one line here (see registry.hpp for
// why static self-registration is not used in a static library).
#include "bonds/beam_damping.hpp"
#include "bonds/failure_criterion.hpp"
#include "bonds/softening_law.hpp"

namespace ridgedem::bonds {

void register_stiffness_proportional(Registry<BeamDamping>&);
void register_modal(Registry<BeamDamping>&);
void register_none(Registry<BeamDamping>&);
void register_schreyer_parabola(Registry<FailureCriterion>&);
void register_elliptic(Registry<FailureCriterion>&);
void register_linear_cohesive(Registry<SofteningLaw>&);
void register_brittle(Registry<SofteningLaw>&);

Registry<BeamDamping>& damping_registry() {
  static Registry<BeamDamping> r = [] {
    Registry<BeamDamping> reg("beam damping");
    register_stiffness_proportional(reg);
    register_modal(reg);
    register_none(reg);
    return reg;
  }();
  return r;
}

Registry<FailureCriterion>& criterion_registry() {
  static Registry<FailureCriterion> r = [] {
    Registry<FailureCriterion> reg("beam failure criterion");
    register_schreyer_parabola(reg);
    register_elliptic(reg);
    return reg;
  }();
  return r;
}

Registry<SofteningLaw>& softening_registry() {
  static Registry<SofteningLaw> r = [] {
    Registry<SofteningLaw> reg("beam softening law");
    register_linear_cohesive(reg);
    register_brittle(reg);
    return reg;
  }();
  return r;
}

}  // namespace ridgedem::bonds
