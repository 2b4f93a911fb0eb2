// ridgedem/io/result_layout.hpp — the HDF5 result-file layout, shared by the writer and the reader.
// Bump kLayoutVersion when a name or meaning changes; readers refuse other versions with a clear message.
//
//   /meta            attributes: layout_version (int), ridgedem_version, commit, seed, threads, wall_time_s,
//                    case_text (the full resolved case TOML), case_name, lambda (scale factor of the case, 1 if
//                    not scaled), set (free-form set label, e.g. "S1")
//   /series/<name>   1-D float64 datasets of equal length, one per scalar time series; always: time [s];
//                    ridging runs add delta [m], F [N], pusher_force [N], energies (E_<ledger field>) [J],
//                    counts (n_contacts, n_broken)
//                    each dataset has a string attribute "unit"
//   /snapshots/<k>   groups 0,1,...: attribute time; datasets x (N×3), q (N×4 w,x,y,z), v (N×3), omega (N×3)
//   /shapes          vertices (M×3, body frame), faces (flat index list), face_offsets, shape_of_body (N)
//   /profiles/<k>    ridge profiles at requested delta (see scene/ridging): attribute delta; datasets x, top, bottom
//                    (lines × bins), D, W
//   /failures        datasets time, delta, beam, x, y, z, mode (0 tension, 1 shear, 2 mixed)
#pragma once

namespace ridgedem::io::layout {
inline constexpr int kLayoutVersion = 1;
inline constexpr const char* kMeta = "/meta";
inline constexpr const char* kSeries = "/series";
inline constexpr const char* kSnapshots = "/snapshots";
inline constexpr const char* kShapes = "/shapes";
inline constexpr const char* kProfiles = "/profiles";
inline constexpr const char* kFailures = "/failures";
}  // namespace ridgedem::io::layout
