// ridgedem/analysis/thickness_law.hpp — the dependence of the second-phase ridging force on ice thickness.
//
// Muchow & Polojärvi (2024) §4, Fig. 7: F̄_II/L against h over the full-scale runs; a linear fit has Pearson
// r = 0.99 and a h^{3/2} fit (Hopkins 1998) differs only in the third decimal of r. Fits made here (GSL):
//   origin       q = a h                       (gsl_fit_mul)
//   linear       q = a h + b                   (gsl_fit_linear)
//   three_halves q = a h^{3/2}                 (gsl_fit_mul on x = h^{3/2})
//   power        q = c h^p, p free            (gsl_multifit_nlinear, trust region, unweighted in q);
//                the interval of p is p ± t_{n−2} σ_p with σ_p from the covariance scaled by χ²/(n−2)
//   power_loglog ln q = ln c + p ln h          (gsl_fit_linear on the logarithms; same interval formula)
// r of each fit = Pearson correlation between the data q and the fitted values q̂ (for the two straight lines
// this equals Pearson r(h, q)); r2 = 1 − SS_res/SS_tot about the mean of q.
// q = F̄_II/L [N/m], h [m]; a of "origin"/"linear" in N m⁻², b in N m⁻¹, a of three_halves in N m^{-5/2},
// c of the power law in N m^{-1-p}.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace ridgedem::analysis {

struct FitResult {
  std::string name;      ///< origin, linear, three_halves, power, power_loglog
  std::string formula;   ///< e.g. "q = a*h"
  double a = 0, a_se = 0, a_lo = 0, a_hi = 0;   ///< coefficient (c of the power law), std error, interval
  double b = 0, b_se = 0;                       ///< intercept of "linear" (0 otherwise) [N/m]
  double exponent = 1, exponent_se = 0, exponent_lo = 1, exponent_hi = 1;  ///< fixed for the first three
  double r = 0, r2 = 0, sumsq = 0;              ///< Pearson r(q, q̂), coefficient of determination, SS_res
  bool converged = true;
};

struct ThicknessLawFit {
  std::size_t n = 0;
  double confidence = 0.95;
  FitResult origin, linear, three_halves, power, power_loglog;
  std::string verdict;  ///< a plain statement of which law the data support
};

/// Pearson correlation coefficient (GSL gsl_stats_correlation). Throws InputError for n < 2 or zero variance.
double pearson_r(const std::vector<double>& x, const std::vector<double>& y);

/// All fits. Needs n ≥ 3 points with h > 0 and q > 0 (logarithms); throws InputError otherwise.
ThicknessLawFit fit_thickness_law(const std::vector<double>& h, const std::vector<double>& q, double confidence = 0.95);

}  // namespace ridgedem::analysis
