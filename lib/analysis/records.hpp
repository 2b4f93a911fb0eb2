// ridgedem/analysis/records.hpp — the plain data the analysis works on: force records, ridge profiles and beam
// failure events of one run, with the run's provenance. No I/O here: io/ (result_reader) or cli/ fill these.
//
// Muchow & Polojärvi (2024), §2.2.1: F is the sum of the horizontal contact forces on the rigid floe, δ the
// distance the ice has been pushed; profiles are taken along three equally spaced lines across the ridge.
// Units: SI throughout (m, N, s). A record is "lab scale" or "full scale" only through meta.lambda (the case's
// scale factor, 1 = not scaled; see io/result_layout.hpp /meta lambda).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ridgedem::analysis {

/// Provenance and the few parameters the analysis needs.
struct RecordMeta {
  std::string set;            ///< set label, e.g. "S1" (free form)
  std::uint64_t seed = 0;     ///< the run's seed
  std::string commit;         ///< ridgedem commit that produced the run
  double lambda = 1.0;        ///< scale factor of the case relative to lab scale [-] (1 = lab scale)
  double h = 0.0;             ///< deformable ice thickness [m]
  double L = 0.0;             ///< ridge length = floe width [m]
  double rigid_thickness = 0; ///< rigid floe thickness [m] (0 = unknown)
  std::string source;         ///< file the record came from ("" for in-memory / synthetic)
  bool synthetic = false;     ///< true for generated placeholder data (never a simulation)
};

/// F–δ record of one run. delta is non-decreasing; delta.size() == F.size().
struct ForceRecord {
  RecordMeta meta;
  std::vector<double> delta;  ///< distance pushed δ [m], n
  std::vector<double> F;      ///< ridging force F [N], n
};

/// Ridge profile of one run at one δ: `lines` profile lines across the ridge (usually 3), common x bins.
struct ProfileSnapshot {
  double delta = 0;                         ///< δ at which the profile was taken [m]
  std::vector<double> x;                    ///< bin centres along the pushing direction [m], nb
  std::vector<std::vector<double>> top;     ///< highest ice surface z per line and bin [m], lines × nb
  std::vector<std::vector<double>> bottom;  ///< lowest ice surface z per line and bin [m], lines × nb (NaN = no ice)
};

/// Beam failure events of one run (io layout /failures).
struct FailureRecord {
  std::vector<double> delta;  ///< δ at failure [m]
  std::vector<double> x, y, z;///< failure location [m]; y runs along the ridge length
  std::vector<int> mode;      ///< 0 tension, 1 shear, 2 mixed
};

/// Everything analysable from one run.
struct RunRecord {
  ForceRecord force;
  std::vector<ProfileSnapshot> profiles;
  FailureRecord failures;
};

}  // namespace ridgedem::analysis
