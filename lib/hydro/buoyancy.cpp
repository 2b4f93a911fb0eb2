// ridgedem/hydro/buoyancy.cpp — hydrostatic buoyancy of the part below the water plane (see buoyancy.hpp).
#include "hydro/buoyancy.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/plane_clip.hpp"

namespace ridgedem::hydro {

constexpr std::size_t kParallelMin = kParallelMinParticles;  // core/particle_owners.hpp

Buoyancy::Buoyancy(const geometry::PosedShapes* shapes, const ParticleState* state, const WaterParams& water,
                   double g)
    : shapes_(shapes), state_(state), water_(water), g_(g) {}

void Buoyancy::prepare() const {
  // The shape table is fixed after set-up; the cache is filled once, serially.
  if (faces_.size() != shapes_->body.size()) {
    faces_.resize(shapes_->body.size());
    for (std::size_t k = 0; k < shapes_->body.size(); ++k) faces_[k] = shape_faces(shapes_->body[k]);
  }
}

Buoyancy::Submerged Buoyancy::part(const ParticleState& state, std::size_t i, Vec3& lever) const {
  Submerged s;
  lever.setZero();
  const geometry::Aabb& box = shapes_->aabb[i];
  const double zw = water_.level;
  if (box.lo.z() >= zw) return s;  // dry
  const int shape = state.shape[i];
  if (box.hi.z() <= zw) {
    // Body frame = principal frame with the origin at the centroid, so c_b = x and V_s = V exactly.
    s.volume = faces_[shape].volume;
    s.centre = state.x[i];
    return s;
  }
  // The plane z = z_w in the body frame: n_b = R^T e_z (third row of R), n_b . r = z_w - x_z.
  const Mat3 R = state.q[i].toRotationMatrix();
  const Vec3 nb = R.row(2).transpose();
  const BodyPartBelow b = part_below(shapes_->body[shape], faces_[shape], nb, zw - state.x[i].z());
  s.volume = b.volume;
  s.waterplane_area = b.section_area;
  if (b.volume > 0.0) lever = R * b.centroid;
  s.centre = state.x[i] + lever;
  return s;
}

Buoyancy::Submerged Buoyancy::submerged(std::size_t i) const {
  prepare();
  Vec3 lever;
  return part(*state_, i, lever);
}

Buoyancy::Load Buoyancy::load(const ParticleState& state, std::size_t i) const {
  Load L;
  Vec3 lever;
  const Submerged s = part(state, i, lever);
  if (s.volume <= 0.0) return L;
  const double rg = water_.rho_w * g_;
  L.wet = true;
  L.force = Vec3(0.0, 0.0, rg * s.volume);
  L.torque = lever.cross(L.force);
  L.potential = rg * s.volume * (water_.level - s.centre.z());
  return L;
}

Buoyancy::Load Buoyancy::load(std::size_t i) const {
  prepare();
  return load(*state_, i);
}

void Buoyancy::accumulate(const ForceContext& ctx, ParticleState& state) {
  const std::size_t n = state.size();
  prepare();  // before the parallel loop
  // The integrator's particle lists, not a dynamic schedule: each particle stays with one thread in every loop
  // of the step (core/particle_owners.hpp) but near the cuts, which follow measured time (core/adaptive_split.hpp:
  // a cell the waterline cuts costs a clip, a submerged one a closed form).
  for_each_adaptive(ctx.owners, split_, n, kParallelMin, [&](std::size_t i) {
    if (!state.is_free(i)) return;
    const Load L = load(state, i);
    if (!L.wet) return;
    state.force[i] += L.force;
    state.torque[i] += L.torque;
  });
}

void Buoyancy::add_to_ledger(EnergyLedger& ledger) const {
  // Recomputed from the posed shapes (no state kept between steps, so restarts need nothing). The ledger is
  // evaluated at output/guard intervals only, so the extra clips are cheap. Dry particles contribute 0.
  const std::size_t n = std::min(shapes_->world.size(), state_->size());
  potential_.assign(n, 0.0);
  prepare();
#pragma omp parallel for schedule(dynamic, 64) if (n >= kParallelMin)
  for (std::size_t i = 0; i < n; ++i)
    if (state_->is_free(i)) potential_[i] = load(*state_, i).potential;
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
