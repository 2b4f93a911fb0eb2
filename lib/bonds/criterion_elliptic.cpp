// ridgedem/bonds/criterion_elliptic.cpp — "elliptic": (sigma_+/sigma_f)^2 + (tau/tau_f)^2 = 1, sigma_+ = max(sigma, 0)
// (the drop-in alternative of MODEL.md §3.3; compression neither helps nor fails).
#include <algorithm>
#include <cmath>

#include "bonds/failure_criterion.hpp"

namespace ridgedem::bonds {
namespace {
class Elliptic final : public FailureCriterion {
 public:
  std::string key() const override { return "elliptic"; }
  double ratio(double sn, double tn) const override {
    const double p = std::max(sn, 0.0);
    return std::sqrt(p * p + tn * tn);
  }
  ModeShares shares(double sn, double tn) const override {
    const double p = std::max(sn, 0.0);
    const double s2 = p * p + tn * tn;
    if (!(s2 > 0.0)) return {0.0, 0.0};
    return {p * p / s2, tn * tn / s2};
  }
};
}  // namespace

void register_elliptic(Registry<FailureCriterion>& r) {
  r.add("elliptic", [](const ParameterMap& p) {
    check_parameters(p, {"with_torsion"}, "elliptic");
    auto c = std::make_unique<Elliptic>();
    c->with_torsion = parameter(p, "with_torsion", 0.0) != 0.0;
    return c;
  });
}

}  // namespace ridgedem::bonds
