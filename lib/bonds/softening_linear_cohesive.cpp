// ridgedem/bonds/softening_linear_cohesive.cpp — "linear_cohesive": linear traction-opening law
// sigma = sigma_f (1 - w/w_c) (MODEL.md §3.4, modelled on Paavilainen et al. 2009's cohesive softening).
//
// Onset elongation u0 = sigma_f L0 / E, opening beyond onset w = (kappa - 1) u0, and the scalar damage
// 1 - D = (1 - w/w_c)/(1 + w/u0) = (1 - w/w_c)/kappa, which reproduces the linear law exactly in pure tension.
// Then kappa^2 D'(kappa) = 1 + u0/w_c is constant, so Gamma(kappa) = (1 + u0/w_c)(kappa - 1) up to
// kappa_c = 1 + w_c/u0, and a beam pulled to failure dissipates U0(s=1) (1 + w_c/u0) = A sigma_f (u0 + w_c)/2.
// Critical opening (parameter "include_elastic", default 1): w_c = 2 G_f/sigma_f - u0, so the total energy
// dissipated by a beam pulled apart is exactly G_f A (requires G_f > sigma_f u0 / 2 = sigma_f^2 L0/(2E),
// otherwise the beam would snap back: InputError). With include_elastic = 0: w_c = 2 G_f/sigma_f (G_f is then the
// softening work only, the total is G_f A + sigma_f u0 A / 2 — the other reading of §3.4).
// No snap-back: w >= 0 is added on top of the elastic elongation, so the force-elongation curve of a beam is
// single-valued for every w_c > 0.
#include <algorithm>

#include "bonds/softening_law.hpp"

namespace ridgedem::bonds {
namespace {
class LinearCohesive final : public SofteningLaw {
 public:
  explicit LinearCohesive(bool include_elastic) : include_elastic_(include_elastic) {}
  std::string key() const override { return "linear_cohesive"; }
  void configure(Beam& bm) const override {
    if (!(bm.sigma_f > 0.0)) return;  // unbreakable beam
    bm.w_c = 2.0 * bm.G_f / bm.sigma_f - (include_elastic_ ? bm.u0 : 0.0);
    if (!(bm.w_c > 0.0))
      throw InputError("linear_cohesive.G_f", std::to_string(bm.G_f),
                       "fracture energy must exceed the elastic energy density at onset sigma_f^2 L0/(2E) = " +
                           std::to_string(0.5 * bm.sigma_f * bm.u0) + " J/m^2 for beam (" + std::to_string(bm.i) +
                           ", " + std::to_string(bm.j) + ")");
  }
  double damage(const Beam& bm, double kappa) const override {
    if (kappa <= 1.0) return 0.0;
    const double w = (kappa - 1.0) * bm.u0;
    if (w >= bm.w_c) return 1.0;
    return std::clamp(1.0 - (1.0 - w / bm.w_c) / kappa, 0.0, 1.0);
  }
  double dissipation_integral(const Beam& bm, double kappa) const override {
    if (kappa <= 1.0) return 0.0;
    const double kc = 1.0 + bm.w_c / bm.u0;
    return (1.0 + bm.u0 / bm.w_c) * (std::min(kappa, kc) - 1.0);
  }

 private:
  bool include_elastic_;
};
}  // namespace

void register_linear_cohesive(Registry<SofteningLaw>& r) {
  r.add("linear_cohesive", [](const ParameterMap& p) {
    check_parameters(p, {"include_elastic"}, "linear_cohesive");
    return std::make_unique<LinearCohesive>(parameter(p, "include_elastic", 1.0) != 0.0);
  });
}

}  // namespace ridgedem::bonds
