// ridgedem/contact/volume_linear_law.cpp — "volume_linear": |f_e| = k_V V along n = S/|S|.
// Hopkins-type volume law as in Yade's Law2_PolyhedraGeom_PolyhedraPhys_Volumetric with volumePower = 1
// (MODEL.md §4.3). Not the gradient of a potential of V when A_c varies (rotating or non-flat contacts), so
// it is not exactly conservative; energy() is the flat-contact estimate k_V V^2 / (2 A_c).
// g = k_V V / A_c; flat-contact stiffness dF/ddelta = k_V A_c.
#include <memory>

#include "contact/force_law.hpp"

namespace ridgedem::contact {
namespace {
class VolumeLinearLaw final : public ForceLaw {
 public:
  explicit VolumeLinearLaw(double k_v) : k_v_(k_v) {}
  std::string name() const override { return "volume_linear"; }
  double pressure(double v_e, double a_c, double) const override { return a_c > 0.0 ? k_v_ * v_e / a_c : 0.0; }
  double normal_stiffness(double, double a_c, double) const override { return k_v_ * a_c; }
  double energy(double v_e, double a_c, double) const override {
    return a_c > 0.0 ? 0.5 * k_v_ * v_e * v_e / a_c : 0.0;
  }
  double volume_for_force(double f_n, double, double) const override { return f_n / k_v_; }

 private:
  double k_v_;
};
}  // namespace

void register_volume_linear_law() {
  register_force_law("volume_linear",
                     [](const ContactParams& p) { return std::make_unique<VolumeLinearLaw>(p.k_v); });
}

}  // namespace ridgedem::contact
