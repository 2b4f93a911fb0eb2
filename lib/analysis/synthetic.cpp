// ridgedem/analysis/synthetic.cpp — SYNTHETIC placeholder records (closed forms; see synthetic.hpp).
#include "analysis/synthetic.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace ridgedem::analysis::synthetic {

double gaussian(Rng& rng) {
  // Box–Muller; 1 − u keeps the logarithm finite.
  const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

ForceRecord force_record(const ForceSpec& s) {
  if (!(s.step > 0) || !(s.delta_end > s.step) || !(s.delta_I > 0))
    throw InputError("synthetic force", "spec", "need step > 0, delta_end > step, delta_I > 0");
  Rng rng(s.seed);
  ForceRecord r;
  r.meta = s.meta;
  r.meta.synthetic = true;
  r.meta.seed = s.seed;
  const std::size_t n = static_cast<std::size_t>(std::floor(s.delta_end / s.step + 1e-9)) + 1;
  const int m = std::max(1, s.noise_corr);
  std::vector<double> white(n + static_cast<std::size_t>(m));
  for (double& w : white) w = gaussian(rng);
  const double renorm = std::sqrt(static_cast<double>(m));  // keeps the std of a mean of m deviates at 1
  r.delta.resize(n);
  r.F.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = static_cast<double>(i) * s.step;
    double e = 0;
    for (int k = 0; k < m; ++k) e += white[i + static_cast<std::size_t>(k)];
    e = e / m * renorm;
    const double dd = d - s.delta_gap;
    const double base = dd <= 0 ? 0.0 : s.F_II * std::min(dd / (s.delta_I - s.delta_gap), 1.0);
    r.delta[i] = d;
    r.F[i] = dd <= 0 ? 0.0 : base + s.noise * e;
  }
  return r;
}

ProfileSnapshot profile(const ProfileSpec& s) {
  Rng rng(s.seed);
  ProfileSnapshot p;
  p.delta = s.delta;
  const std::size_t nb = static_cast<std::size_t>(std::floor((s.x_max - s.x_min) / s.step + 1e-9)) + 1;
  for (std::size_t i = 0; i < nb; ++i) p.x.push_back(s.x_min + static_cast<double>(i) * s.step);
  for (int l = 0; l < s.lines; ++l) {
    // Jitter by whole bins keeps the deepest point on a bin centre (D exact on the grid).
    const double shift = s.jitter > 0 ? std::round(s.jitter * (2 * rng.uniform() - 1) / s.step) * s.step : 0.0;
    const double Dl = s.D * (1.0 + (s.jitter > 0 ? s.jitter * (2 * rng.uniform() - 1) : 0.0));
    const double xc = s.x0 + shift;
    const double half = (Dl - s.level) / s.slope;
    std::vector<double> top(nb), bottom(nb);
    for (std::size_t i = 0; i < nb; ++i) {
      const double a = std::abs(p.x[i] - xc);
      const double d = std::max(s.level, Dl - s.slope * a);
      bottom[i] = -(d + s.rigid_thickness);
      top[i] = 0.02 + s.sail * std::max(0.0, 1.0 - a / half);
    }
    p.top.push_back(top);
    p.bottom.push_back(bottom);
  }
  return p;
}

double keel_width(const ProfileSpec& s, double threshold) { return 2.0 * (s.D - threshold) / s.slope; }

FailureRecord failures(const FailureSpec& s) {
  Rng rng(s.seed);
  FailureRecord f;
  const double span = s.delta_max - s.delta_min;
  const int clusters = static_cast<int>(std::round(s.events_per_m * span / std::max(1, s.per_cluster)));
  for (int c = 0; c < clusters; ++c) {
    const double d0 = s.delta_min + span * rng.uniform();
    const double y0 = (s.L - std::min(s.cluster_length, s.L)) * rng.uniform();
    for (int k = 0; k < s.per_cluster; ++k) {
      f.delta.push_back(std::clamp(d0 + s.cluster_spread * (rng.uniform() - 0.5), s.delta_min, s.delta_max));
      f.y.push_back(y0 + std::min(s.cluster_length, s.L) * (s.per_cluster > 1 ? (k + rng.uniform()) / s.per_cluster : rng.uniform()));
      f.x.push_back(-1.0 * rng.uniform());
      f.z.push_back(-0.5 * rng.uniform());
      f.mode.push_back(static_cast<int>(rng.below(3)));
    }
  }
  // Order by δ, as a run would record them.
  std::vector<std::size_t> idx(f.delta.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) { return f.delta[a] < f.delta[b]; });
  FailureRecord o;
  for (auto i : idx) {
    o.delta.push_back(f.delta[i]);
    o.x.push_back(f.x[i]);
    o.y.push_back(f.y[i]);
    o.z.push_back(f.z[i]);
    o.mode.push_back(f.mode[i]);
  }
  return o;
}

void thickness_points(const std::vector<double>& h, double c, double p, double sigma_rel, std::uint64_t seed,
                      std::vector<double>& q) {
  Rng rng(seed);
  q.clear();
  for (double hv : h) q.push_back(c * std::pow(hv, p) * (1.0 + sigma_rel * gaussian(rng)));
}

namespace {
Polygon rect(int kind, double cu, double cv, double a, double b, double angle) {
  Polygon P;
  P.kind = kind;
  const double c = std::cos(angle), s = std::sin(angle);
  const double du[4] = {-a, a, a, -a}, dv[4] = {-b, -b, b, b};
  for (int k = 0; k < 4; ++k) {
    P.u.push_back(cu + c * du[k] * 0.5 - s * dv[k] * 0.5);
    P.v.push_back(cv + s * du[k] * 0.5 + c * dv[k] * 0.5);
  }
  return P;
}
}  // namespace

void snapshot_views(double h, double L, double delta, std::uint64_t seed, std::vector<Polygon>& top,
                    std::vector<Polygon>& side) {
  Rng rng(seed);
  top.clear();
  side.clear();
  const double tr = std::min(4 * h, 2.0 * std::max(1.0, h));  // rigid floe thickness, FS cap 2 m (model §7.1)
  const double ramp = tr / std::tan(M_PI / 6);
  // Keel of cross-section ≈ h·δ (all pushed ice ends up in the ridge), triangular, depth/width ratio 1/2.
  const double area = h * delta;
  const double D = std::sqrt(area / 2.0), W = 4.0 * D;
  const double front = -0.5 * W;  // intact sheet ends here; rigid floe edge at x = 0
  // Rigid floe: top view rectangle, side view ramp polygon.
  {
    Polygon P;
    P.kind = 1;
    P.u = {0, 40, 40, 0};
    P.v = {0, 0, L, L};
    top.push_back(P);
    Polygon S;
    S.kind = 1;
    S.u = {0, 40, 40, ramp};
    S.v = {0.07 * tr, 0.07 * tr, -0.93 * tr, -0.93 * tr};
    side.push_back(S);
  }
  // Intact sheet: blocks 2h long in x with an uneven front (top), one slab (side).
  const double bl = 2 * h;
  const int ny = static_cast<int>(std::ceil(L / bl));
  for (int j = 0; j < ny; ++j) {
    const double yc = (j + 0.5) * L / ny;
    const double fj = front - bl * rng.uniform();
    Polygon P;
    P.kind = 0;
    P.u = {front - 60, fj, fj, front - 60};
    P.v = {yc - 0.5 * L / ny, yc - 0.5 * L / ny, yc + 0.5 * L / ny, yc + 0.5 * L / ny};
    top.push_back(P);
  }
  {
    Polygon S;
    S.kind = 0;
    S.u = {front - 60, front, front, front - 60};
    S.v = {0.07 * h, 0.07 * h, -0.93 * h, -0.93 * h};
    side.push_back(S);
  }
  // Rubble: rotated blocks filling the triangular keel (side) and its plan (top).
  const int nside = static_cast<int>(std::ceil(area / (bl * h) * 1.3));
  for (int k = 0; k < nside; ++k) {
    double x, z;
    do {
      x = front + W * rng.uniform();
      z = -D * rng.uniform();
    } while (-z > D * (1 - std::abs(x - (front + 0.5 * W)) / (0.5 * W)) || (x > 0 && z > -0.93 * tr - 0.5 * h));
    side.push_back(rect(0, x, z, bl, h, M_PI * (rng.uniform() - 0.5)));
  }
  for (int k = 0; k < nside / 2; ++k)  // sail
    side.push_back(rect(0, front + 0.5 * W * rng.uniform(), 0.5 * h * rng.uniform(), bl, h, M_PI * (rng.uniform() - 0.5)));
  const int ntop = static_cast<int>(0.6 * (0.5 * W) * L / (bl * bl));
  for (int k = 0; k < ntop; ++k)
    top.push_back(rect(0, front + 0.5 * W * rng.uniform(), L * rng.uniform(), bl, bl * (0.5 + rng.uniform()),
                       M_PI * rng.uniform()));
}

}  // namespace ridgedem::analysis::synthetic
