// ridgedem/bonds/damping_none.cpp — "none": undamped beams (beta = 0), for energy-conservation checks.
#include "bonds/beam_damping.hpp"

namespace ridgedem::bonds {
namespace {
class NoDamping final : public BeamDamping {
 public:
  std::string key() const override { return "none"; }
  void configure(Beam& bm, const ParticleState&) const override { bm.beta = {0.0, 0.0, 0.0, 0.0}; }
};
}  // namespace

void register_none(Registry<BeamDamping>& r) {
  r.add("none", [](const ParameterMap& p) {
    check_parameters(p, {}, "none");
    return std::make_unique<NoDamping>();
  });
}

}  // namespace ridgedem::bonds
