// ridgedem/hydro/drag.cpp — face-based quadratic drag on the wetted surface (see drag.hpp).
#include "hydro/drag.hpp"

#include <cstring>

#include "core/error.hpp"
#include "geometry/plane_clip.hpp"

namespace ridgedem::hydro {

/// Below this many particles the loops run serially: thread start-up costs more than the work (and on an
/// oversubscribed machine far more).
constexpr std::size_t kParallelMin = 256;

namespace {
/// Area [m^2] and centroid of face f of a convex polyhedron (triangle fan from the first vertex).
void face_area_centroid(const geometry::ConvexPolyhedron& p, int f, double& area, Vec3& centroid) {
  const int m = p.face_size(f);
  const Vec3& a = p.vertex(p.face_vertex(f, 0));
  const Vec3& n = p.normal(f);
  area = 0.0;
  Vec3 c = Vec3::Zero();
  for (int k = 1; k + 1 < m; ++k) {
    const Vec3& b = p.vertex(p.face_vertex(f, k));
    const Vec3& d = p.vertex(p.face_vertex(f, k + 1));
    const double t = 0.5 * (b - a).cross(d - a).dot(n);
    area += t;
    c += t * (a + b + d) / 3.0;
  }
  centroid = area > 0.0 ? Vec3(c / area) : a;
}
}  // namespace

Drag::Drag(const geometry::PosedShapes* shapes, const WaterParams& water, const std::vector<std::uint32_t>* exposed)
    : shapes_(shapes), water_(water), exposed_(exposed) {}

void Drag::accumulate(const ForceContext& ctx, ParticleState& state) {
  const std::size_t n = state.size();
  if (history_.force.size() != n) {
    history_.force.assign(n, Vec3::Zero());
    history_.torque.assign(n, Vec3::Zero());
  }
  power_.resize(n);
  const bool masked = exposed_ && exposed_->size() == n;
  const double half_rho_cd = 0.5 * water_.rho_w * water_.drag_coefficient;
  const double zw = water_.level;
  const bool book = history_.has_previous;
  const double dt = ctx.dt;

#pragma omp parallel for schedule(dynamic, 64) if (n >= kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f_new = Vec3::Zero(), t_new = Vec3::Zero();
    if (state.is_free(i) && shapes_->aabb[i].lo.z() < zw) {
      const auto& world = shapes_->world[i];
      const bool fully = shapes_->aabb[i].hi.z() <= zw;
      geometry::PlaneClip clip;
      if (!fully) geometry::clip_by_plane(world, Vec3::UnitZ(), zw, clip);
      const std::uint32_t mask = masked ? (*exposed_)[i] : 0xFFFFFFFFu;
      const Vec3& x = state.x[i];
      const Vec3& v = state.v[i];
      const Vec3& w = state.omega[i];
      for (int f = 0; f < world.num_faces(); ++f) {
        if (!(mask & (1u << f))) continue;
        double area;
        Vec3 rf;
        if (fully) {
          face_area_centroid(world, f, area, rf);
        } else {
          area = clip.face_area_below[f];
          rf = clip.face_centroid_below[f];
        }
        if (area <= 0.0) continue;
        const Vec3& nf = world.normal(f);
        const Vec3 arm = rf - x;
        const double un = (v + w.cross(arm)).dot(nf);
        if (un <= 0.0) continue;  // face retreating from (or sliding along) the water: no pressure drag
        const Vec3 ff = (-half_rho_cd * area * un * un) * nf;
        f_new += ff;
        t_new += arm.cross(ff);
      }
    }
    // Dissipation over [t^{n-1}, t^n]: trapezoid of the previous and the new drag force against the
    // displacement dt v^{n-1/2} (= the current lagged velocity), see drag.hpp.
    power_[i] = book ? -0.5 * ((history_.force[i] + f_new).dot(state.v[i]) +
                               (history_.torque[i] + t_new).dot(state.omega[i])) * dt
                     : 0.0;
    history_.force[i] = f_new;
    history_.torque[i] = t_new;
    state.force[i] += f_new;
    state.torque[i] += t_new;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += power_[i];  // fixed order: deterministic
  history_.dissipated += sum;
  history_.has_previous = true;
}

std::vector<std::uint8_t> Drag::save_history() const {
  // Layout: u64 n, u8 has_previous, f64 dissipated, n x (force xyz, torque xyz) f64, native byte order.
  const std::uint64_t n = history_.force.size();
  std::vector<std::uint8_t> b(8 + 1 + 8 + n * 48);
  std::uint8_t* p = b.data();
  std::memcpy(p, &n, 8);
  p[8] = history_.has_previous ? 1 : 0;
  std::memcpy(p + 9, &history_.dissipated, 8);
  p += 17;
  for (std::uint64_t i = 0; i < n; ++i, p += 48) {
    std::memcpy(p, history_.force[i].data(), 24);
    std::memcpy(p + 24, history_.torque[i].data(), 24);
  }
  return b;
}

void Drag::restore_history(const std::vector<std::uint8_t>& b) {
  std::uint64_t n = 0;
  if (b.size() < 17) throw Error("drag history: truncated checkpoint blob");
  std::memcpy(&n, b.data(), 8);
  if (b.size() != 17 + n * 48) throw Error("drag history: checkpoint blob has the wrong size");
  History h;
  h.has_previous = b[8] != 0;
  std::memcpy(&h.dissipated, b.data() + 9, 8);
  h.force.resize(n);
  h.torque.resize(n);
  const std::uint8_t* p = b.data() + 17;
  for (std::uint64_t i = 0; i < n; ++i, p += 48) {
    std::memcpy(h.force[i].data(), p, 24);
    std::memcpy(h.torque[i].data(), p + 24, 24);
  }
  history_ = std::move(h);
}

}  // namespace ridgedem::hydro
