// ridgedem/analysis/synthetic.hpp — SYNTHETIC placeholder records with known properties, for the analysis rung
// and for the paper's figures until real runs exist. Nothing here is a simulation: every record is flagged
// meta.synthetic = true and its shape is a closed form chosen to test the analysis.
//
//   force      F(δ) = F_II · min(δ/δ_I, 1) (ramp to a plateau at δ_I), plus Gaussian noise of std σ smoothed
//              by a moving average over `noise_corr` samples (re-scaled to keep σ); zero before δ_gap.
//   profile    trapezoidal keel: d(x) = min(D, s·(b − |x − x0|)) … written as bottom = −(d + t_r), clamped at
//              the level-ice draft; top = small sail. D and W are closed forms (see keel_width()).
//   failures   events along the ridge length: n_clusters clusters per unit δ, each failing a stretch of the
//              ridge of length `cluster_length` (cluster_length = L gives simultaneous, 2D-like failure).
//   thickness  F_II/L = c·h^p·(1 + ε), ε ~ N(0, σ_rel).
// Gaussian deviates by Box–Muller from ridgedem::Rng (portable stream).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/records.hpp"
#include "core/rng.hpp"

namespace ridgedem::analysis::synthetic {

struct ForceSpec {
  double delta_end = 10.0;   ///< [m]
  double step = 0.01;        ///< sample spacing [m]
  double delta_gap = 0.0;    ///< F = 0 before contact [m]
  double delta_I = 4.0;      ///< end of the ramp (phase I) [m]
  double F_II = 1000.0;      ///< plateau [N]
  double noise = 50.0;       ///< std of the noise [N]
  int noise_corr = 1;        ///< moving-average length of the noise [samples] (1 = white)
  std::uint64_t seed = 1;
  RecordMeta meta;
};
ForceRecord force_record(const ForceSpec& s);

struct ProfileSpec {
  double x_min = -10, x_max = 10, step = 0.05;  ///< bins [m]
  int lines = 3;
  double x0 = 0;           ///< deepest point [m]
  double D = 0.8;          ///< keel depth after removing t_r [m]
  double slope = 0.6;      ///< flank slope |dd/dx| [-]
  double level = -0.1;     ///< keel depth far from the keel (after removing t_r) [m]
  double rigid_thickness = 0.38;
  double sail = 0.2;       ///< sail height above the water line [m]
  double jitter = 0.0;     ///< per-line random shift of x0 and ±jitter relative change of D [m, -]
  double delta = 10.0;
  std::uint64_t seed = 1;
};
ProfileSnapshot profile(const ProfileSpec& s);
/// Width of the synthetic keel deeper than `threshold` (exact, for level < threshold < D).
double keel_width(const ProfileSpec& s, double threshold);

struct FailureSpec {
  double delta_min = 0, delta_max = 10;  ///< [m]
  double L = 6;                          ///< ridge length [m], y ∈ [0, L)
  double events_per_m = 200;             ///< failures per metre pushed
  double cluster_length = 0.5;           ///< length of ridge failing together [m]
  int per_cluster = 5;                   ///< events per cluster
  double cluster_spread = 0.002;         ///< δ spread within a cluster [m]
  std::uint64_t seed = 1;
};
FailureRecord failures(const FailureSpec& s);

/// (h, F_II/L) pairs: q = c h^p (1 + σ_rel ε).
void thickness_points(const std::vector<double>& h, double c, double p, double sigma_rel, std::uint64_t seed,
                      std::vector<double>& q_out);

/// A polygon of a snapshot view (kind 0 deformable ice, 1 rigid floe), 2D vertices in order.
struct Polygon {
  int kind = 0;
  std::vector<double> u, v;  ///< [m]
};
/// Top (x, y) and side (x, z) views of a schematic ridge after pushing δ: level ice blocks, broken rubble blocks
/// near the rigid floe (rotated), the rigid floe. h = ice thickness, L = ridge length.
void snapshot_views(double h, double L, double delta, std::uint64_t seed, std::vector<Polygon>& top,
                    std::vector<Polygon>& side);

/// A standard normal deviate (Box–Muller).
double gaussian(Rng& rng);

}  // namespace ridgedem::analysis::synthetic
