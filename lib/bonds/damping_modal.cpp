// ridgedem/bonds/damping_modal.cpp — "modal": one stiffness-proportional coefficient per mode group,
// beta_g = 2 zeta / omega_g, so the highest two-particle mode of every group (axial, torsion, two bending planes)
// has damping ratio zeta (the mode-wise dashpot alternative of MODEL.md §2.4).
#include "bonds/beam_damping.hpp"

namespace ridgedem::bonds {
namespace {
class Modal final : public BeamDamping {
 public:
  explicit Modal(double zeta) : zeta_(zeta) {}
  std::string key() const override { return "modal"; }
  void configure(Beam& bm, const ParticleState& s) const override {
    const auto modes = beam_modes(bm, s);
    for (int g = 0; g < 4; ++g) bm.beta[g] = modes[g].omega > 0.0 ? 2.0 * zeta_ / modes[g].omega : 0.0;
  }

 private:
  double zeta_;
};
}  // namespace

void register_modal(Registry<BeamDamping>& r) {
  r.add("modal", [](const ParameterMap& p) {
    check_parameters(p, {"zeta"}, "modal");
    const double zeta = parameter(p, "zeta", 0.75);
    if (!(zeta >= 0.0)) throw InputError("modal.zeta", std::to_string(zeta), "need zeta >= 0");
    return std::make_unique<Modal>(zeta);
  });
}

}  // namespace ridgedem::bonds
