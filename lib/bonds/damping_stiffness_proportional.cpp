// ridgedem/bonds/damping_stiffness_proportional.cpp — "stiffness_proportional": beta = 2 zeta / omega_axial
// (MODEL.md §2.4; the form of BeamNonlin's Rayleigh beta damping, with beta tuned per beam so that the
// two-particle axial mode has damping ratio zeta).
#include "bonds/beam_damping.hpp"

namespace ridgedem::bonds {
namespace {
class StiffnessProportional final : public BeamDamping {
 public:
  explicit StiffnessProportional(double zeta) : zeta_(zeta) {}
  std::string key() const override { return "stiffness_proportional"; }
  void configure(Beam& bm, const ParticleState& s) const override {
    const double w = beam_modes(bm, s)[0].omega;
    const double beta = w > 0.0 ? 2.0 * zeta_ / w : 0.0;
    bm.beta = {beta, beta, beta, beta};
  }

 private:
  double zeta_;
};
}  // namespace

void register_stiffness_proportional(Registry<BeamDamping>& r) {
  r.add("stiffness_proportional", [](const ParameterMap& p) {
    check_parameters(p, {"zeta"}, "stiffness_proportional");
    const double zeta = parameter(p, "zeta", 0.75);
    if (!(zeta >= 0.0)) throw InputError("stiffness_proportional.zeta", std::to_string(zeta), "need zeta >= 0");
    return std::make_unique<StiffnessProportional>(zeta);
  });
}

}  // namespace ridgedem::bonds
