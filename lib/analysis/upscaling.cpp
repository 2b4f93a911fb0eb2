// ridgedem/analysis/upscaling.cpp — Cauchy–Froude upscaling (Muchow & Polojärvi 2024, Eqs. 2–3).
#include "analysis/upscaling.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace ridgedem::analysis {
namespace {
void check_lambda(double lambda) {
  if (!(lambda > 0) || !std::isfinite(lambda))
    throw InputError("lambda", std::to_string(lambda), "the scale factor must be positive and finite");
}
void scale(std::vector<double>& v, double s) {
  for (double& x : v) x *= s;
}
}  // namespace

ForceRecord upscale(const ForceRecord& r, double lambda) {
  check_lambda(lambda);
  const double f3 = lambda * lambda * lambda;
  ForceRecord o = r;
  scale(o.delta, lambda);
  scale(o.F, f3);
  o.meta.h *= lambda;
  o.meta.L *= lambda;
  o.meta.rigid_thickness *= lambda;
  o.meta.lambda *= lambda;
  return o;
}

ProfileSnapshot upscale(const ProfileSnapshot& p, double lambda) {
  check_lambda(lambda);
  ProfileSnapshot o = p;
  o.delta *= lambda;
  scale(o.x, lambda);
  for (auto& l : o.top) scale(l, lambda);
  for (auto& l : o.bottom) scale(l, lambda);
  return o;
}

FailureRecord upscale(const FailureRecord& f, double lambda) {
  check_lambda(lambda);
  FailureRecord o = f;
  scale(o.delta, lambda);
  scale(o.x, lambda);
  scale(o.y, lambda);
  scale(o.z, lambda);
  return o;
}

RunRecord upscale(const RunRecord& r, double lambda) {
  RunRecord o;
  o.force = upscale(r.force, lambda);
  for (const auto& p : r.profiles) o.profiles.push_back(upscale(p, lambda));
  o.failures = upscale(r.failures, lambda);
  return o;
}

}  // namespace ridgedem::analysis
