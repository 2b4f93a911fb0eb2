// verification/common/tolerance.hpp — the ladder's named tolerances and convergence helpers.
// Every tolerance used by a rung is named here or beside its use with a one-line reason.
#pragma once
#include <cmath>
#include <limits>
#include <vector>

namespace ridgedem::verify {

/// Round-off for O(10)-operation closed forms in double precision: a few hundred ulps of the result.
inline constexpr double kRoundoff = 1e-13;
/// Round-off after accumulating over O(100) terms (face fans, tetrahedral sums, rigid transforms).
inline constexpr double kAccumulated = 1e-12;

/// Relative difference |a-b| / max(|b|, floor).
inline double rel_diff(double a, double b, double floor = std::numeric_limits<double>::min()) {
  return std::abs(a - b) / std::max(std::abs(b), floor);
}

/// Observed order of convergence from errors e1 (step h) and e2 (step h/r).
inline double observed_order(double e1, double e2, double r = 2.0) { return std::log(e1 / e2) / std::log(r); }

/// Least-squares slope of log(e) against log(h): the observed order over a refinement sequence.
inline double fitted_order(const std::vector<double>& h, const std::vector<double>& e) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double x = std::log(h[i]), y = std::log(e[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace ridgedem::verify
