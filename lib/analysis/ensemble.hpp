// ridgedem/analysis/ensemble.hpp — grouping runs: one set of repeats (Appendix A of Muchow & Polojärvi 2024 works
// on the mean record of one set) or a thickness ensemble (Fig. 7: F̄_II/L of each individual run against h).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/phases.hpp"
#include "analysis/records.hpp"

namespace ridgedem::analysis {

/// Throws InputError when the records carry different set labels or different scale factors λ (an ensemble of
/// repeats must be one set at one scale; upscale first or analyse a thickness ensemble).
void require_single_set(const std::vector<ForceRecord>& records);

struct ThicknessPoint {
  std::string set, source, commit;
  std::uint64_t seed = 0;
  double lambda = 1;                 ///< [-]
  double h = 0, L = 0;               ///< [m]
  double delta_II = 0;               ///< phase II start used [m]
  double F_II = 0, F_II_std = 0;     ///< mean and std of F over phase II [N]
  double q = 0;                      ///< F_II / L [N/m]
  bool synthetic = false;
};

/// Phase analysis of one run alone (or with opt.fixed_start) → its F̄_II/L. Throws InputError when h or L is
/// unknown (≤ 0) or no phase change is found.
ThicknessPoint thickness_point(const ForceRecord& r, const PhaseOptions& opt);

}  // namespace ridgedem::analysis
