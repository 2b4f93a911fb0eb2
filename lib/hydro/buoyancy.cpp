// ridgedem/hydro/buoyancy.cpp — hydrostatic buoyancy by clipping at the water plane (see buoyancy.hpp).
#include "hydro/buoyancy.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/mass_properties.hpp"
#include "geometry/plane_clip.hpp"

namespace ridgedem::hydro {

/// Below this many particles the loops run serially: thread start-up costs more than the work (and on an
/// oversubscribed machine far more).
constexpr std::size_t kParallelMin = 256;

Buoyancy::Buoyancy(const geometry::PosedShapes* shapes, const ParticleState* state, const WaterParams& water,
                   double g)
    : shapes_(shapes), state_(state), water_(water), g_(g) {}

double Buoyancy::shape_volume(int shape) const {
  // The shape table is fixed after set-up; the cache is filled once (serially, from accumulate's prologue).
  if (shape_volume_.size() != shapes_->body.size()) {
    shape_volume_.resize(shapes_->body.size());
    for (std::size_t k = 0; k < shapes_->body.size(); ++k) shape_volume_[k] = geometry::volume(shapes_->body[k]);
  }
  return shape_volume_[shape];
}

namespace {
/// Clip-based submerged part; `fully` is set (and nothing computed) when the shape lies entirely below z_w.
Buoyancy::Submerged clip_part(const geometry::ConvexPolyhedron& world, const geometry::Aabb& box, double zw,
                              bool& fully) {
  Buoyancy::Submerged s;
  fully = false;
  if (box.lo.z() >= zw) return s;  // dry
  if (box.hi.z() <= zw) {
    fully = true;
    return s;
  }
  geometry::PlaneClip clip;
  geometry::clip_by_plane(world, Vec3::UnitZ(), zw, clip);
  s.volume = clip.volume_below;
  s.centre = clip.centroid_below;
  s.waterplane_area = clip.cut_area;
  return s;
}
}  // namespace

Buoyancy::Submerged Buoyancy::submerged(std::size_t i) const {
  bool fully = false;
  Submerged s = clip_part(shapes_->world[i], shapes_->aabb[i], water_.level, fully);
  if (fully) {
    // Body frame = principal frame with the origin at the centroid, so c_b = x and V_s = V exactly.
    s.volume = shape_volume(state_->shape[i]);
    s.centre = state_->x[i];
  }
  return s;
}

void Buoyancy::accumulate(const ForceContext&, ParticleState& state) {
  const std::size_t n = state.size();
  if (!shapes_->body.empty()) shape_volume(0);  // fill the cache before the parallel loop
  const double rg = water_.rho_w * g_;
  const double zw = water_.level;
#pragma omp parallel for schedule(dynamic, 64) if (n >= kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    if (!state.is_free(i)) continue;
    bool fully = false;
    Submerged s = clip_part(shapes_->world[i], shapes_->aabb[i], zw, fully);
    if (fully) {
      // Body frame = principal frame with the origin at the centroid, so c_b = x and V_s = V exactly.
      s.volume = shape_volume_[state.shape[i]];
      s.centre = state.x[i];
    }
    if (s.volume <= 0.0) continue;
    const Vec3 f(0.0, 0.0, rg * s.volume);
    state.force[i] += f;
    state.torque[i] += (s.centre - state.x[i]).cross(f);
  }
}

void Buoyancy::add_to_ledger(EnergyLedger& ledger) const {
  // Recomputed from the posed shapes (no state kept between steps, so restarts need nothing). The ledger is
  // evaluated at output/guard intervals only, so the extra clips are cheap. Dry particles contribute 0.
  const std::size_t n = std::min(shapes_->world.size(), state_->size());
  potential_.assign(n, 0.0);
  if (!shapes_->body.empty()) shape_volume(0);
  const double rg = water_.rho_w * g_;
  const double zw = water_.level;
#pragma omp parallel for schedule(dynamic, 64) if (n >= kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    if (!state_->is_free(i)) continue;
    const Submerged s = submerged(i);
    potential_[i] = rg * s.volume * (zw - s.centre.z());
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += potential_[i];  // fixed order: deterministic
  ledger.buoyancy_potential += sum;
}

StabilityHint Buoyancy::stability(const ParticleState& state) const {
  StabilityHint h;
  const double rg = water_.rho_w * g_;
  for (std::size_t i = 0; i < state.size() && i < shapes_->world.size(); ++i) {
    if (!state.is_free(i) || state.mass[i] <= 0.0) continue;
    const auto& box = shapes_->aabb[i];
    double a_wp = 0.0;
    if (box.lo.z() < water_.level && box.hi.z() > water_.level) {
      geometry::PlaneClip clip;
      geometry::clip_by_plane(shapes_->world[i], Vec3::UnitZ(), water_.level, clip);
      a_wp = clip.cut_area;
    } else {
      a_wp = (box.hi.x() - box.lo.x()) * (box.hi.y() - box.lo.y());
    }
    const double omega = std::sqrt(rg * a_wp / state.mass[i]);
    if (omega > h.omega) {
      h.omega = omega;
      h.zeta = 0.0;
      h.where = "buoyancy heave of particle " + std::to_string(i);
    }
  }
  return h;
}

}  // namespace ridgedem::hydro
