// ridgedem/hydro/drag.cpp — face-based quadratic drag on the wetted surface (see drag.hpp).
#include "hydro/drag.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/error.hpp"

namespace ridgedem::hydro {

constexpr std::size_t kParallelMin = kParallelMinParticles;  // core/particle_owners.hpp

namespace {

constexpr int kMaxPoly = 2 * geometry::ConvexPolyhedron::kMaxVertices + 8;

/// A small convex polygon with one scalar per vertex (the normal velocity u_n), inline storage.
struct Poly {
  int n = 0;
  std::array<Vec3, kMaxPoly> p;
  std::array<double, kMaxPoly> u;
};

/// Keeps the part of `in` where s(vertex) <= 0, with s given per vertex; linear interpolation on crossing edges
/// (of position and u: both are linear on the face). Sutherland & Hodgman (1974) for one half-plane.
template <class Side>
void clip(const Poly& in, Poly& out, Side side) {
  out.n = 0;
  for (int k = 0; k < in.n; ++k) {
    const int j = k + 1 == in.n ? 0 : k + 1;  // (no integer division per vertex)
    const double sk = side(in, k), sj = side(in, j);
    if (sk <= 0.0 && out.n < kMaxPoly) {
      out.p[out.n] = in.p[k];
      out.u[out.n++] = in.u[k];
    }
    if ((sk < 0.0 && sj > 0.0) || (sk > 0.0 && sj < 0.0)) {
      const double t = sk / (sk - sj);
      if (out.n < kMaxPoly) {
        out.p[out.n] = in.p[k] + t * (in.p[j] - in.p[k]);
        out.u[out.n++] = in.u[k] + t * (in.u[j] - in.u[k]);
      }
    }
  }
}

/// ∫ u² dA and ∫ u² (r − x) dA over a convex polygon with u linear, in closed form per fan triangle: with the
/// barycentric moments ∫ λ_i λ_j λ_k dA = 2A e_i! e_j! e_k! / 5! (A/10, A/30, A/60 for three, two, no equal
/// indices), ∫ u² dA = (A/6) S and ∫ u² r dA = (A/30) Σ_k (S + u_k (u_k + U)) r_k, S = Σ_{i<=j} u_i u_j,
/// U = Σ u_k (exact for this cubic integrand, as the degree-3 rule it replaces: Stroud 1971, T2:3-1).
void integrate(const Poly& P, const Vec3& n, const Vec3& x, double& I0, Vec3& I1) {
  I0 = 0.0;
  I1.setZero();
  for (int k = 1; k + 1 < P.n; ++k) {
    const Vec3 a = P.p[0] - x, b = P.p[k] - x, c = P.p[k + 1] - x;
    const double area = 0.5 * (b - a).cross(c - a).dot(n);
    if (!(area > 0.0)) continue;
    const double ua = P.u[0], ub = P.u[k], uc = P.u[k + 1];
    const double U = ua + ub + uc;
    const double S = ua * ua + ub * ub + uc * uc + ua * ub + ub * uc + uc * ua;
    I0 += (area * (1.0 / 6.0)) * S;
    I1 += (area * (1.0 / 30.0)) * ((S + ua * (ua + U)) * a + (S + ub * (ub + U)) * b + (S + uc * (uc + U)) * c);
  }
}

}  // namespace

Drag::Drag(const geometry::PosedShapes* shapes, const WaterParams& water, const std::vector<std::uint32_t>* exposed)
    : shapes_(shapes), water_(water), exposed_(exposed) {}

void Drag::accumulate(const ForceContext& ctx, ParticleState& state) {
  const std::size_t n = state.size();
  const bool resized = history_.force.size() != n;
  if (resized) {
    history_.force.assign(n, Vec3::Zero());
    history_.torque.assign(n, Vec3::Zero());
  }
  power_.resize(n);
  const bool masked = exposed_ && exposed_->size() == n;
  const double half_rho_cd = 0.5 * water_.rho_w * water_.drag_coefficient;
  const double zw = water_.level;
  const bool book = history_.has_previous;
  const double dt = ctx.dt;
  // Held between evaluations (water.drag_interval): on the held steps each particle keeps the force and torque of
  // the last evaluation, booked against its displacement as any drag force (the trapezoid of two equal forces).
  const bool evaluate = !book || resized || water_.drag_interval <= 1 || ctx.step % water_.drag_interval == 0;

  // The integrator's particle lists, not a dynamic schedule (core/particle_owners.hpp); on the evaluating steps the
  // free particles cut by measured time (core/adaptive_split.hpp: the rubble's faces are all wet, an intact cell's
  // bottom only), on the held steps (the same small work for every particle) by the owners.
  const auto body = [&](std::size_t i) {
    Vec3 f_new = Vec3::Zero(), t_new = Vec3::Zero();
    if (!evaluate) {
      if (state.is_free(i)) {
        f_new = history_.force[i];
        t_new = history_.torque[i];
      }
    } else if (state.is_free(i) && half_rho_cd > 0.0 && shapes_->aabb[i].lo.z() < zw) {
      const auto& world = shapes_->world[i];
      const bool fully = shapes_->aabb[i].hi.z() <= zw;
      const std::uint32_t mask = masked ? (*exposed_)[i] : 0xFFFFFFFFu;
      const Vec3& x = state.x[i];
      const Vec3& v = state.v[i];
      const Vec3& w = state.omega[i];
      // Point velocities v + omega × (r − x) only at the vertices of wet exposed faces (of an intact floe's cell,
      // the bottom face only).
      Poly face, wet, adv;
      for (int f = 0; f < world.num_faces(); ++f) {
        if (!(mask & (1u << f))) continue;
        const int m = world.face_size(f);
        double zmin = m ? world.vertex(world.face_vertex(f, 0)).z() : 0.0;
        for (int k = 1; k < m; ++k) zmin = std::min(zmin, world.vertex(world.face_vertex(f, k)).z());
        if (zmin >= zw) continue;  // dry
        const Vec3& nf = world.normal(f);
        face.n = m;
        double umax = 0.0, umin = 0.0;
        for (int k = 0; k < m; ++k) {
          const int vk = world.face_vertex(f, k);
          face.p[k] = world.vertex(vk);
          face.u[k] = (v + w.cross(face.p[k] - x)).dot(nf);
          umax = std::max(umax, face.u[k]);
          umin = std::min(umin, face.u[k]);
        }
        if (umax <= 0.0) continue;  // retreating everywhere
        const Poly* wetted = &face;
        if (!fully) {
          clip(face, wet, [zw](const Poly& P, int k) { return P.p[k].z() - zw; });
          wetted = &wet;
        }
        // Keep u_n >= 0; advancing everywhere (umin = 0 with every u >= 0), the clip would copy the polygon as is.
        const Poly* advancing = wetted;
        if (umin < 0.0) {
          clip(*wetted, adv, [](const Poly& P, int k) { return -P.u[k]; });
          advancing = &adv;
        }
        if (advancing->n < 3) continue;
        double I0;
        Vec3 I1;
        integrate(*advancing, nf, x, I0, I1);
        f_new += (-half_rho_cd * I0) * nf;
        t_new += (-half_rho_cd) * I1.cross(nf);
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
  };
  if (evaluate) for_each_adaptive(ctx.owners, split_, n, kParallelMin, body);
  else for_each_owned(ctx.owners, n, kParallelMin, body);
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
