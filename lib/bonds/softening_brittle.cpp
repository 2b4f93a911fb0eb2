// ridgedem/bonds/softening_brittle.cpp — "brittle": the beam is removed at onset (D = 1 at kappa >= 1) and its
// whole stored strain energy is dissipated (Gamma = kappa^2 beyond onset, so U0/kappa^2 Gamma = U0).
#include "bonds/softening_law.hpp"

namespace ridgedem::bonds {
namespace {
class Brittle final : public SofteningLaw {
 public:
  std::string key() const override { return "brittle"; }
  void configure(Beam& bm) const override { bm.w_c = 0.0; }
  double damage(const Beam&, double kappa) const override { return kappa >= 1.0 ? 1.0 : 0.0; }
  double dissipation_integral(const Beam&, double kappa) const override { return kappa >= 1.0 ? kappa * kappa : 0.0; }
};
}  // namespace

void register_brittle(Registry<SofteningLaw>& r) {
  r.add("brittle", [](const ParameterMap& p) {
    check_parameters(p, {}, "brittle");
    return std::make_unique<Brittle>();
  });
}

}  // namespace ridgedem::bonds
