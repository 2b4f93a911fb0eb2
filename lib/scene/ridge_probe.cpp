// ridgedem/scene/ridge_probe.cpp
#include "scene/ridge_probe.hpp"

#include <cmath>
#include <limits>

namespace ridgedem::scene {

RidgeProbe::RidgeProbe(const RidgingScene& scene, double bin, double band) : scene_(scene) {
  const auto& p = scene.params;
  bin_ = bin > 0.0 ? bin : 0.5 * p.cell_size;
  band_ = band > 0.0 ? band : 0.5 * p.cell_size;
  x0_ = scene.rigid_front_x - 0.5 * p.floe_length;
  x1_ = scene.rigid_front_x + p.rigid_length;
  nbins_ = std::max(1, static_cast<int>(std::ceil((x1_ - x0_) / bin_)));
}

double RidgeProbe::pusher_force(const ParticleState& s) const {
  double f = 0.0;
  for (std::int32_t id : scene_.pusher) f -= s.force[id].x();
  return f;
}

RidgeProfile RidgeProbe::profile(const ParticleState& s, const geometry::PosedShapes& shapes, double time) const {
  const auto& p = scene_.params;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RidgeProfile r;
  r.delta = delta(time);
  r.x.resize(nbins_);
  for (int b = 0; b < nbins_; ++b) r.x[b] = x0_ + (b + 0.5) * bin_;
  for (int l = 0; l < 3; ++l) {
    r.line_y[l] = p.floe_width * (l + 1) / 4.0;
    r.top[l].assign(nbins_, nan);
    r.bottom[l].assign(nbins_, nan);
  }
  // Does the y-range [lo, hi] meet the band of the line at y? With the periodic lateral boundary particles are
  // not wrapped, so the box is first moved by whole periods to put its centre in [0, W) and then tested with its
  // neighbouring images too (a box straddling the seam meets lines on both sides).
  const double W = p.floe_width;
  auto meets = [&](double lo, double hi, double y) {
    if (!p.periodic_y) return !(hi < y - band_ || lo > y + band_);
    const double s = std::floor(0.5 * (lo + hi) / W) * W;
    for (int k = -1; k <= 1; ++k) {
      const double o = s + k * W;
      if (!(hi - o < y - band_ || lo - o > y + band_)) return true;
    }
    return false;
  };
  for (std::int32_t id : scene_.floe) {
    const auto& bb = shapes.aabb[id];
    const int b0 = std::max(0, static_cast<int>(std::floor((bb.lo.x() - x0_) / bin_)));
    const int b1 = std::min(nbins_ - 1, static_cast<int>(std::floor((bb.hi.x() - x0_) / bin_)));
    if (b1 < b0) continue;
    for (int l = 0; l < 3; ++l) {
      if (!meets(bb.lo.y(), bb.hi.y(), r.line_y[l])) continue;
      for (int b = b0; b <= b1; ++b) {
        double& t = r.top[l][b];
        double& u = r.bottom[l][b];
        t = std::isnan(t) ? bb.hi.z() : std::max(t, bb.hi.z());
        u = std::isnan(u) ? bb.lo.z() : std::min(u, bb.lo.z());
      }
    }
  }
  // Keel depth with the rigid floe's thickness removed from the entire profile, as the paper does (§3.1: "the
  // thickness of the rigid floe is subtracted from the entire profile"; D is the deepest keel point with it
  // subtracted). The stored bottom stays the raw lowest ice point (the analysis subtracts t_r itself).
  double first = std::numeric_limits<double>::infinity(), last = -first;
  double dmax = -std::numeric_limits<double>::infinity();
  const double tr = p.rigid_thickness;
  for (int b = 0; b < nbins_; ++b) {
    const double xc = r.x[b];
    for (int l = 0; l < 3; ++l) {
      const double u = r.bottom[l][b];
      if (std::isnan(u)) continue;
      const double depth = p.water_level - u - tr;
      dmax = std::max(dmax, depth);
      if (depth > 2.0 * p.h) {
        first = std::min(first, xc - 0.5 * bin_);
        last = std::max(last, xc + 0.5 * bin_);
      }
    }
  }
  r.D = std::isfinite(dmax) ? dmax : 0.0;
  r.W = last > first ? last - first : 0.0;
  return r;
}

}  // namespace ridgedem::scene
