// ridgedem/analysis/phases.hpp — the two phases of the ridging force record (Muchow & Polojärvi 2024, App. A).
//
// Procedure of the paper: (1) the set-mean F–δ record (here: every repeat resampled by linear interpolation onto
// a common uniform δ grid over the δ range all repeats cover, then averaged); (2) a running mean with a window of
// 10 m (full scale); (3) the slope ΔF/Δδ of the running mean on consecutive 20 m intervals; (4) phase I ends where
// the slope becomes "negligibly small" (δ = 40 m FS, ≈ 4 m LS); (5) F̄_II = mean F in phase II.
//
// The paper does not state what "negligible" means. Criterion used here (an option, see PhaseCriterion):
//   reference slope s_ref = the largest interval slope of the record (the steepest rise of phase I);
//   phase I ends at the start of the first interval AFTER the steepest one whose slope magnitude
//     initial_slope:    |s_k| < fraction · s_ref                      (default, fraction = 0.15), or
//     relative_change:  |s_k| · Δ < fraction · mean running mean on the interval (the force changes by less
//                       than `fraction` of its level over one interval).
// A ramp that ends inside an interval makes that interval non-negligible, so the detected δ_II lies within one
// slope interval after the true end of the rise (never before it).
// Why 0.15: the running mean (window w) rounds the kink at the end of a ramp of slope s; the first flat interval
// then still shows a slope s·w/(8Δ) = s/16 for the paper's w = Δ/2, i.e. 0.0625 s_ref without any noise. A
// threshold of 0.1 would leave a margin of only 0.04 s_ref for the fluctuations; 0.15 leaves 0.09 s_ref.
// Windows are lengths at the record's own scale: lab scale uses the full-scale values divided by λ (1 m, 2 m).
// Running mean: centred, the window truncated at the ends of the record.
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "analysis/records.hpp"

namespace ridgedem::analysis {

enum class PhaseCriterion { initial_slope, relative_change };

struct PhaseOptions {
  double running_window = 10.0;  ///< running-mean window [m] (FS paper value 10 m)
  double slope_interval = 20.0;  ///< slope interval Δ [m] (FS paper value 20 m)
  double grid_step = 0.0;        ///< common δ grid step [m]; 0 = the finest median sample spacing of the repeats
  PhaseCriterion criterion = PhaseCriterion::initial_slope;
  double fraction = 0.15;  ///< threshold fraction of the criterion [-] (see above)
  double fixed_start = std::numeric_limits<double>::quiet_NaN();  ///< if finite: impose δ_II [m], skip detection
};

/// The paper's windows (10 m, 20 m at full scale) for a record whose lengths are `length_scale` times full
/// scale (lab record with λ = 10: length_scale = 0.1 → 1 m and 2 m).
PhaseOptions paper_phase_options(double length_scale);

/// "initial_slope" / "relative_change"; parse throws InputError on anything else.
std::string to_string(PhaseCriterion c);
PhaseCriterion parse_phase_criterion(const std::string& s);

/// Set mean on a common uniform grid. std is the sample standard deviation over repeats (0 for one repeat).
struct SetMean {
  std::vector<double> delta;  ///< [m]
  std::vector<double> mean;   ///< [N]
  std::vector<double> std;    ///< [N]
  std::size_t repeats = 0;
};
SetMean set_mean(const std::vector<ForceRecord>& repeats, double grid_step);

/// Centred running mean of F over |δ_j − δ_i| ≤ window/2 (truncated at the ends). [N]
std::vector<double> running_mean(const std::vector<double>& delta, const std::vector<double>& F, double window);

/// Centred sliding slope (R(δ+Δ/2) − R(δ−Δ/2))/Δ [N/m]; NaN where the interval leaves the record. For plots.
std::vector<double> sliding_slope(const std::vector<double>& delta, const std::vector<double>& R, double interval);

struct SlopeInterval {
  double start = 0, end = 0;  ///< [m]
  double slope = 0;           ///< (R(end) − R(start))/Δ [N/m]
  double level = 0;           ///< mean running mean over the interval [N]
  bool negligible = false;    ///< meets the criterion (only evaluated after the steepest interval)
};

struct PhaseResult {
  bool found = false;             ///< a phase change was found (or imposed)
  bool imposed = false;           ///< δ_II came from PhaseOptions::fixed_start
  double delta_II = std::numeric_limits<double>::quiet_NaN();  ///< start of phase II [m]
  double reference_slope = 0;     ///< s_ref [N/m]
  std::string criterion_text;     ///< the criterion in words, with numbers
  double F_II = std::numeric_limits<double>::quiet_NaN();           ///< mean of the set-mean F over δ ≥ δ_II [N]
  double F_II_std_delta = std::numeric_limits<double>::quiet_NaN(); ///< its std over δ [N]
  std::vector<double> repeat_mean;  ///< per repeat: mean F over δ ≥ δ_II [N]
  std::vector<double> repeat_std;   ///< per repeat: std of F over δ ≥ δ_II [N]
  double F_II_std_repeats = std::numeric_limits<double>::quiet_NaN();  ///< std over repeats of repeat_mean [N]
  double F_std_II_mean = std::numeric_limits<double>::quiet_NaN();     ///< mean over repeats of repeat_std [N]
};

struct PhaseAnalysis {
  PhaseOptions options;
  SetMean mean;
  std::vector<double> running;  ///< running mean of mean.mean [N]
  std::vector<double> slope;    ///< sliding slope of `running` [N/m]
  std::vector<SlopeInterval> intervals;
  PhaseResult phase;
};

/// The whole Appendix A procedure for one set of repeats (one repeat is allowed). Throws InputError on empty,
/// non-monotone or non-overlapping records, or non-positive windows.
PhaseAnalysis analyse_phases(const std::vector<ForceRecord>& repeats, const PhaseOptions& opt);

/// Linear interpolation of (xs, ys) at x; xs non-decreasing; clamps outside the range.
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x);
/// Sample mean and sample standard deviation (n−1; 0 for n = 1).
double mean_of(const std::vector<double>& v);
double std_of(const std::vector<double>& v);

}  // namespace ridgedem::analysis
