// ridgedem/analysis/ridge_profile.cpp — D, W and mean profiles (definitions in ridge_profile.hpp).
#include "analysis/ridge_profile.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/phases.hpp"
#include "core/error.hpp"

namespace ridgedem::analysis {
namespace {
void check_snapshot(const ProfileSnapshot& s) {
  if (s.x.size() < 2) throw InputError("profile", std::to_string(s.x.size()) + " bins", "need at least 2 x bins");
  if (s.bottom.empty()) throw InputError("profile", "0 lines", "a profile needs at least one line");
  for (const auto& b : s.bottom)
    if (b.size() != s.x.size()) throw InputError("profile", "line size", "bottom must have one value per x bin");
  for (const auto& t : s.top)
    if (t.size() != s.x.size()) throw InputError("profile", "line size", "top must have one value per x bin");
}
}  // namespace

KeelSize keel_size(const std::vector<const ProfileSnapshot*>& snaps, const ProfileOptions& opt) {
  if (!(opt.h > 0)) throw InputError("h", std::to_string(opt.h), "ice thickness must be positive to normalise D and W");
  std::vector<double> D, W, dl;
  KeelSize k;
  k.D_max = -INFINITY;
  for (const auto* s : snaps) {
    check_snapshot(*s);
    dl.push_back(s->delta);
    const scene::KeelGeometry g =
        scene::keel_geometry(s->x, s->bottom, opt.water_level, opt.rigid_thickness, opt.h, opt.depth_factor);
    for (const auto& l : g.lines) {
      D.push_back(l.D);
      W.push_back(l.W);
    }
    k.D_max = std::max(k.D_max, g.D_max);
  }
  k.delta = mean_of(dl);
  k.D = mean_of(D);
  k.D_std = std_of(D);
  k.W = mean_of(W);
  k.W_std = std_of(W);
  k.D_star = k.D / opt.h;
  k.D_star_std = k.D_std / opt.h;
  k.W_star = k.W / opt.h;
  k.W_star_std = k.W_std / opt.h;
  k.lines = static_cast<int>(D.size());
  return k;
}

std::vector<KeelSize> keel_evolution(const std::vector<RunRecord>& runs, const ProfileOptions& opt) {
  std::size_t n = runs.empty() ? 0 : runs.front().profiles.size();
  for (const auto& r : runs) n = std::min(n, r.profiles.size());
  std::vector<KeelSize> out;
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<const ProfileSnapshot*> s;
    for (const auto& r : runs) s.push_back(&r.profiles[k]);
    out.push_back(keel_size(s, opt));
  }
  return out;
}

MeanProfile mean_profile(const std::vector<const ProfileSnapshot*>& snaps, const ProfileOptions& opt) {
  if (snaps.empty()) throw InputError("profiles", "0", "no profile to average");
  for (const auto* s : snaps) check_snapshot(*s);
  const double step = snaps.front()->x[1] - snaps.front()->x[0];
  if (!(step > 0)) throw InputError("profile", "x", "bins must increase");
  struct Line { std::vector<double> xc, d, top; };
  std::vector<Line> lines;
  double lo = 0, hi = 0;
  for (const auto* s : snaps)
    for (std::size_t l = 0; l < s->bottom.size(); ++l) {
      Line ln;
      ln.d = keel_depth(s->bottom[l], opt.rigid_thickness, opt.water_level);
      const auto g = line_geometry(s->x, ln.d, opt.depth_factor * opt.h);
      for (double xv : s->x) ln.xc.push_back(xv - g.x_deepest);
      ln.top = l < s->top.size() ? s->top[l] : std::vector<double>(s->x.size(), std::nan(""));
      lo = std::min(lo, ln.xc.front());
      hi = std::max(hi, ln.xc.back());
      lines.push_back(std::move(ln));
    }
  MeanProfile m;
  const long i0 = static_cast<long>(std::ceil(lo / step - 1e-9)), i1 = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long i = i0; i <= i1; ++i) {
    const double xc = static_cast<double>(i) * step;
    std::vector<double> d, t;
    for (const auto& ln : lines) {
      if (xc < ln.xc.front() - 1e-9 * step || xc > ln.xc.back() + 1e-9 * step) continue;
      d.push_back(interpolate(ln.xc, ln.d, xc));
      const double tv = interpolate(ln.xc, ln.top, xc);
      if (std::isfinite(tv)) t.push_back(tv);
    }
    if (d.empty()) continue;
    m.xc.push_back(xc);
    m.depth.push_back(mean_of(d));
    m.depth_std.push_back(std_of(d));
    m.top.push_back(t.empty() ? std::nan("") : mean_of(t));
    m.top_std.push_back(t.empty() ? std::nan("") : std_of(t));
    m.count.push_back(static_cast<int>(d.size()));
  }
  return m;
}

}  // namespace ridgedem::analysis
