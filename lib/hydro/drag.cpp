// ridgedem/hydro/drag.cpp — face-based quadratic drag on the wetted surface (see drag.hpp).
#include "hydro/drag.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/error.hpp"

namespace ridgedem::hydro {

/// Below this many particles the loops run serially: thread start-up costs more than the work (and on an
/// oversubscribed machine far more).
constexpr std::size_t kParallelMin = 256;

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

void Drag::build_moments() {
  // Area moments of each face polygon about its area centroid, by fan triangles from the first vertex and the
  // barycentric moment rules ∫ λ_i λ_j dA = A (1 + δ_ij)/12 and ∫ λ_i λ_j λ_k dA = A w_ijk/60 (w = 6, 2, 1 for three,
  // two, no equal indices).
  const auto& body = shapes_->body;
  moment_start_.assign(body.size() + 1, 0);
  for (std::size_t b = 0; b < body.size(); ++b)
    moment_start_[b + 1] = moment_start_[b] + body[b].num_faces();
  moments_.assign(static_cast<std::size_t>(moment_start_.back()), FaceMoments{});
  static constexpr int kPair[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  static constexpr int kTriple[10][3] = {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 1, 1}, {0, 1, 2},
                                         {0, 2, 2}, {1, 1, 1}, {1, 1, 2}, {1, 2, 2}, {2, 2, 2}};
  for (std::size_t b = 0; b < body.size(); ++b) {
    const geometry::ConvexPolyhedron& P = body[b];
    for (int f = 0; f < P.num_faces(); ++f) {
      FaceMoments& M = moments_[static_cast<std::size_t>(moment_start_[b] + f)];
      const int m = P.face_size(f);
      const Vec3& n = P.normal(f);
      if (m < 3) continue;
      const Vec3 p0 = P.vertex(P.face_vertex(f, 0));
      double A = 0.0;
      Vec3 c = Vec3::Zero();
      for (int k = 1; k + 1 < m; ++k) {
        const Vec3 p1 = P.vertex(P.face_vertex(f, k)), p2 = P.vertex(P.face_vertex(f, k + 1));
        const double a = 0.5 * (p1 - p0).cross(p2 - p0).dot(n);
        A += a;
        c += a * (p0 + p1 + p2) / 3.0;
      }
      if (!(A > 0.0)) continue;  // degenerate: left to the polygon path (area 0 = never used)
      c /= A;
      M.c = c;
      for (int k = 0; k < m; ++k) M.rho = std::max(M.rho, (P.vertex(P.face_vertex(f, k)) - c).norm());
      for (int k = 1; k + 1 < m; ++k) {
        const Vec3 v[3] = {p0 - c, P.vertex(P.face_vertex(f, k)) - c, P.vertex(P.face_vertex(f, k + 1)) - c};
        const double a = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).dot(n);
        for (int q = 0; q < 6; ++q) {
          const int x = kPair[q][0], y = kPair[q][1];
          double s = 0.0;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) s += (i == j ? 2.0 : 1.0) * v[i][x] * v[j][y];
          M.J[q] += a / 12.0 * s;
        }
        for (int q = 0; q < 10; ++q) {
          const int x = kTriple[q][0], y = kTriple[q][1], z = kTriple[q][2];
          double s = 0.0;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              for (int k2 = 0; k2 < 3; ++k2) {
                const double w = (i == j && j == k2) ? 6.0 : (i == j || j == k2 || i == k2) ? 2.0 : 1.0;
                s += w * v[i][x] * v[j][y] * v[k2][z];
              }
          M.T[q] += a / 60.0 * s;
        }
      }
      M.area = A;
    }
  }
}

Drag::Drag(const geometry::PosedShapes* shapes, const WaterParams& water, const std::vector<std::uint32_t>* exposed)
    : shapes_(shapes), water_(water), exposed_(exposed) {}

void Drag::accumulate(const ForceContext& ctx, ParticleState& state) {
  const std::size_t n = state.size();
  if (history_.force.size() != n) {
    history_.force.assign(n, Vec3::Zero());
    history_.torque.assign(n, Vec3::Zero());
  }
  power_.resize(n);
  closed_.resize(n);
  const bool masked = exposed_ && exposed_->size() == n;
  const double half_rho_cd = 0.5 * water_.rho_w * water_.drag_coefficient;
  const double zw = water_.level;
  const bool book = history_.has_previous;
  const double dt = ctx.dt;

  if (use_moments_ && moment_start_.size() != shapes_->body.size() + 1) build_moments();

  // The integrator's particle owners, not a dynamic schedule (core/particle_owners.hpp).
  for_each_owned(ctx.owners, n, kParallelMin, [&](std::size_t i) {
    Vec3 f_new = Vec3::Zero(), t_new = Vec3::Zero();
    std::uint8_t closed = 0;
    if (state.is_free(i) && half_rho_cd > 0.0 && shapes_->aabb[i].lo.z() < zw) {
      const auto& world = shapes_->world[i];
      const bool fully = shapes_->aabb[i].hi.z() <= zw;
      const std::uint32_t mask = masked ? (*exposed_)[i] : 0xFFFFFFFFu;
      const Vec3& x = state.x[i];
      const Vec3& v = state.v[i];
      const Vec3& w = state.omega[i];
      const FaceMoments* fm = use_moments_ ? moments_.data() + moment_start_[state.shape[i]] : nullptr;
      Mat3 R;
      bool have_R = false;
      // Point velocities v + omega × (r − x) only at the vertices of wet exposed faces (of an intact floe's cell,
      // the bottom face only).
      Poly face, wet, adv;
      for (int f = 0; f < world.num_faces(); ++f) {
        if (!(mask & (1u << f))) continue;
        const Vec3& nf = world.normal(f);
        if (fm && fm[f].area > 0.0) {
          // u_n = a + g·(r − c) on the face, a = n·v + g·(c − x) at the area centroid c, g = n × omega (in the
          // face's plane); the vertices lie within rho of c, so |g·(r − c)| <= |g| rho and their heights within
          // rho sqrt(1 − n_z²) of c_z. Wholly wet and advancing everywhere: ∫ u² dA = A a² + gᵀ J g and
          // ∫ u² (r − x) dA = (c − x) ∫ u² dA + 2 a J g + T(g, g), exactly; otherwise the polygon below.
          const FaceMoments& M = fm[f];
          if (!have_R) {
            R = state.q[i].toRotationMatrix();
            have_R = true;
          }
          const Vec3 cx = R * M.c;  // c − x
          const double reach = M.rho * std::sqrt(std::max(0.0, 1.0 - nf.z() * nf.z()));
          const double cz = x.z() + cx.z();
          if (cz - reach >= zw) continue;  // dry
          const Vec3 g = nf.cross(w);
          const double a = nf.dot(v) + g.dot(cx);
          const double spread = g.norm() * M.rho;
          if (a + spread <= 0.0) continue;  // retreating everywhere
          if (a - spread >= 0.0 && cz + reach < zw) {
            const Vec3 gb = R.transpose() * g;
            const double* J = M.J;
            const double* T = M.T;
            const Vec3 Jg(J[0] * gb.x() + J[1] * gb.y() + J[2] * gb.z(), J[1] * gb.x() + J[3] * gb.y() + J[4] * gb.z(),
                          J[2] * gb.x() + J[4] * gb.y() + J[5] * gb.z());
            const double xx = gb.x() * gb.x(), yy = gb.y() * gb.y(), zz = gb.z() * gb.z();
            const double xy2 = 2.0 * gb.x() * gb.y(), xz2 = 2.0 * gb.x() * gb.z(), yz2 = 2.0 * gb.y() * gb.z();
            const Vec3 Tgg(T[0] * xx + T[3] * yy + T[5] * zz + T[1] * xy2 + T[2] * xz2 + T[4] * yz2,
                           T[1] * xx + T[6] * yy + T[8] * zz + T[3] * xy2 + T[4] * xz2 + T[7] * yz2,
                           T[2] * xx + T[7] * yy + T[9] * zz + T[4] * xy2 + T[5] * xz2 + T[8] * yz2);
            const double I0 = M.area * a * a + gb.dot(Jg);
            const Vec3 I1 = I0 * cx + R * (2.0 * a * Jg + Tgg);
            f_new += (-half_rho_cd * I0) * nf;
            t_new += (-half_rho_cd) * I1.cross(nf);
            ++closed;
            continue;
          }
        }
        const int m = world.face_size(f);
        double zmin = m ? world.vertex(world.face_vertex(f, 0)).z() : 0.0;
        for (int k = 1; k < m; ++k) zmin = std::min(zmin, world.vertex(world.face_vertex(f, k)).z());
        if (zmin >= zw) continue;  // dry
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
    closed_[i] = closed;
    history_.force[i] = f_new;
    history_.torque[i] = t_new;
    state.force[i] += f_new;
    state.torque[i] += t_new;
  });
  double sum = 0.0;
  std::size_t closed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += power_[i];  // fixed order: deterministic
    closed += closed_[i];
  }
  closed_form_faces_ = closed;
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
