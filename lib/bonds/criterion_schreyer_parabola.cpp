// ridgedem/bonds/criterion_schreyer_parabola.cpp — "schreyer_parabola": F = (tau/tau_f)^2 + sigma/sigma_f - 1
// (MODEL.md §3.3, after Schreyer et al. 2006; form recalled, not verified against the source).
#include <cmath>

#include "bonds/failure_criterion.hpp"

namespace ridgedem::bonds {
namespace {
class SchreyerParabola final : public FailureCriterion {
 public:
  std::string key() const override { return "schreyer_parabola"; }
  double ratio(double sn, double tn) const override {
    // Root of s^2 - sn s - tn^2 = 0; written to avoid cancellation when sn < 0.
    const double r = std::sqrt(sn * sn + 4.0 * tn * tn);
    if (sn >= 0.0) return 0.5 * (sn + r);
    return r - sn > 0.0 ? 2.0 * tn * tn / (r - sn) : 0.0;
  }
  ModeShares shares(double sn, double tn) const override {
    const double s = ratio(sn, tn);
    if (!(s > 0.0)) return {0.0, 0.0};
    return {sn / s, tn * tn / (s * s)};
  }
};
}  // namespace

void register_schreyer_parabola(Registry<FailureCriterion>& r) {
  r.add("schreyer_parabola", [](const ParameterMap& p) {
    check_parameters(p, {"with_torsion"}, "schreyer_parabola");
    auto c = std::make_unique<SchreyerParabola>();
    c->with_torsion = parameter(p, "with_torsion", 0.0) != 0.0;
    return c;
  });
}

}  // namespace ridgedem::bonds
