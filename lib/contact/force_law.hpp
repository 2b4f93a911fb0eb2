// ridgedem/contact/force_law.hpp — the elastic part of a contact force law, and the name -> factory registry.
//
// A law maps the elastic overlap volume V_e = V - V_p [m^3], the contact area A_c = |S| [m^2] and the pair's
// reference area A_ref [m^2] to the elastic "pressure" g [Pa] with elastic force on body i  F_i = -g S (S points
// from i into j, S = dV/dx_i; MODEL.md §4.2-4.3). For a law that derives from a potential W(V), g = W'(V).
// The viscous, plastic and tangential parts are common to all laws (pair_force.hpp); a law also supplies
// its normal stiffness dF_n/ddelta (for the damping coefficient, the tangential spring and the stable step)
// and the inverse map force -> V_e (for the plastic update).
//
// Alternatives are new files: each law file defines a factory and a register function; the registry maps
// lower-snake-case names (identical to case-file keys) to factories. Nothing switches on names.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "contact/contact_params.hpp"

namespace ridgedem::contact {

class ForceLaw {
 public:
  virtual ~ForceLaw() = default;
  virtual std::string name() const = 0;
  /// g [Pa] such that the elastic force on i is -g S; the normal elastic force is g A_c.
  virtual double pressure(double v_e, double a_c, double a_ref) const = 0;
  /// Normal stiffness dF_n/ddelta [N/m] for a flat contact of area a_c (dV = a_c ddelta).
  virtual double normal_stiffness(double v_e, double a_c, double a_ref) const = 0;
  /// Stored elastic energy [J] (exact potential for conservative laws; the flat-contact estimate otherwise).
  virtual double energy(double v_e, double a_c, double a_ref) const = 0;
  /// The elastic volume V_e >= 0 [m^3] at which the normal elastic force g A_c equals f_n >= 0 [N].
  virtual double volume_for_force(double f_n, double a_c, double a_ref) const = 0;
};

using ForceLawFactory = std::function<std::unique_ptr<ForceLaw>(const ContactParams&)>;

/// Registers (or replaces) a law under `name`.
void register_force_law(const std::string& name, ForceLawFactory factory);
/// Builds the law named params.law; throws InputError("contact.law", ...) listing the known names.
std::unique_ptr<ForceLaw> make_force_law(const ContactParams& params);
/// Registered names, sorted.
std::vector<std::string> force_law_names();

}  // namespace ridgedem::contact
