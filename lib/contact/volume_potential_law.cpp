// ridgedem/contact/volume_potential_law.cpp — "volume_potential": the energy-conserving default law.
// W(V) = k_V V^2 / (2 A_ref) (Feng et al. 2012; Feng 2021: contact energy as a function of the overlap volume;
// quadratic potential chosen in MODEL.md §4.3 so that a flat contact of area A_ref is a spring E A / l_c).
// g = W'(V) = k_V V / A_ref; normal force k_V V A_c / A_ref; flat-contact stiffness k_V A_c^2 / A_ref.
// A_ref is a constant of the contact's life, so the elastic force is exactly conservative.
#include <memory>

#include "contact/force_law.hpp"

namespace ridgedem::contact {
namespace {
class VolumePotentialLaw final : public ForceLaw {
 public:
  explicit VolumePotentialLaw(double k_v) : k_v_(k_v) {}
  std::string name() const override { return "volume_potential"; }
  double pressure(double v_e, double, double a_ref) const override { return k_v_ * v_e / a_ref; }
  double normal_stiffness(double, double a_c, double a_ref) const override { return k_v_ * a_c * a_c / a_ref; }
  double energy(double v_e, double, double a_ref) const override { return 0.5 * k_v_ * v_e * v_e / a_ref; }
  double volume_for_force(double f_n, double a_c, double a_ref) const override {
    return a_c > 0.0 ? f_n * a_ref / (k_v_ * a_c) : 0.0;
  }

 private:
  double k_v_;
};
}  // namespace

void register_volume_potential_law() {
  register_force_law("volume_potential",
                     [](const ContactParams& p) { return std::make_unique<VolumePotentialLaw>(p.k_v); });
}

}  // namespace ridgedem::contact
