// ridgedem/analysis/failure_simultaneity.hpp — how simultaneous the ice fails along the ridge length.
//
// Muchow & Polojärvi (2024) §4: in 3D the floe "never failed across the whole length of the ridge at once, but
// through seemingly independent smaller failure processes at distinct locations"; a 2D model fails across the
// whole length at once. Measures defined here (the paper gives none numerically):
//   failure map   counts of beam failures in (δ window of width w) × (y bin of the ridge length)
//   fraction      per δ window with any failure: the fraction of the y bins that see a failure in it; its mean
//                 and maximum over active windows. Simultaneous (2D-like) failure → 1; localised → 1/bins.
//   correlation   ρ(k) = mean over bin pairs (j, j+k) of the Pearson correlation of their count series over the
//                 windows; correlation length ℓ = separation where ρ first drops below 1/e (linear interpolation
//                 between bins); ℓ = the y range when it never does (fully correlated).
// The standard deviation of F in phase II, the other measure of the paper, is PhaseResult::repeat_std.
#pragma once
#include <limits>
#include <vector>

#include "analysis/records.hpp"

namespace ridgedem::analysis {

struct FailureOptions {
  double window = 0;  ///< δ window w [m] (> 0)
  int bins = 12;      ///< y bins along the ridge length
  double y_min = std::numeric_limits<double>::quiet_NaN();  ///< ridge-length range [m]; NaN = data range
  double y_max = std::numeric_limits<double>::quiet_NaN();
  double delta_min = -std::numeric_limits<double>::infinity();  ///< use events with δ ≥ delta_min [m] (phase II)
};

struct FailureMap {
  double delta0 = 0, window = 0;    ///< window i is [delta0 + i·w, delta0 + (i+1)·w) [m]
  double y_min = 0, y_max = 0;      ///< [m]
  std::vector<std::vector<int>> count;  ///< windows × bins
};

struct Simultaneity {
  int events = 0;
  int active_windows = 0;
  double mean_fraction = 0, max_fraction = 0;  ///< [-]
  std::vector<double> correlation;             ///< ρ(k), k = 0..bins−1 [-]
  double correlation_length = 0;               ///< ℓ [m]
  bool correlation_length_bounded = false;     ///< false: ρ never fell below 1/e (ℓ = y range)
  std::vector<double> window_fraction;         ///< per window (0 for empty windows) [-]
};

FailureMap failure_map(const FailureRecord& f, const FailureOptions& opt);
Simultaneity simultaneity(const FailureMap& m);

}  // namespace ridgedem::analysis
