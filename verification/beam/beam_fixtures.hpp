// verification/beam/beam_fixtures.hpp — small builders shared by the beam rung: particle pairs and straight
// chains of box-shaped particles joined by beams, random rotations, finite-difference tangents.
#pragma once
#include <cmath>
#include <vector>

#include "bonds/beam.hpp"
#include "bonds/beam_set.hpp"
#include "core/particle_state.hpp"
#include "core/rng.hpp"

namespace ridgedem::verify {

/// Ice-like material (E, nu of the paper's order); strength 0 = unbreakable unless a test sets it.
inline bonds::BeamMaterial test_material(double sigma_f = 0.0, double G_f = 0.0) {
  bonds::BeamMaterial m;
  m.E = 1.0e9;
  m.nu = 0.3;
  m.sigma_f = sigma_f;
  m.tau_f = sigma_f;
  m.G_f = G_f;
  return m;
}

/// Uniformly distributed random rotation (rejection-sampled quaternion).
inline Quat random_rotation(Rng& rng) {
  for (;;) {
    Eigen::Vector4d c(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double n = c.norm();
    if (n > 0.1 && n <= 1.0) return Quat(c[0] / n, c[1] / n, c[2] / n, c[3] / n);
  }
}
inline Vec3 random_unit(Rng& rng) {
  for (;;) {
    Vec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (v.norm() > 0.1 && v.norm() <= 1.0) return v.normalized();
  }
}
inline Quat rotation_vector(const Vec3& w) {
  const double a = w.norm();
  return a > 0.0 ? Quat(Eigen::AngleAxisd(a, w / a)) : Quat::Identity();
}

/// Principal inertia of a solid box a x b x c with mass m [kg m^2].
inline Vec3 box_inertia(double m, double a, double b, double c) {
  return Vec3(m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0, m * (a * a + b * b) / 12.0);
}

/// A straight chain of n+1 box particles (length Le along `dir`, width b, height h, density rho) at
/// x_k = x0 + k Le dir, body frames aligned with (dir, up x dir... ) via `q0`, joined by n beams whose face is
/// b x h. Particle 0 is fixed if fix_first. `tip_half`: the last particle carries half a segment's mass.
struct Chain {
  ParticleState s;
  std::vector<bonds::Beam> beams;
};
inline Chain straight_chain(int n, double Le, double b, double h, const bonds::BeamMaterial& mat, double rho,
                            bool fix_first, const Vec3& dir = Vec3::UnitX(), const Quat& q0 = Quat::Identity(),
                            const Vec3& x0 = Vec3::Zero(), bool tip_half = true) {
  Chain c;
  for (int k = 0; k <= n; ++k) {
    const double len = (tip_half && k == n) ? 0.5 * Le : Le;
    const double m = rho * len * b * h;
    c.s.add(x0 + k * Le * dir, q0, m, box_inertia(m, len, b, h), 0,
            (fix_first && k == 0) ? Motion::fixed : Motion::free);
  }
  for (int k = 0; k < n; ++k) {
    bonds::BondFace f;
    f.i = k;
    f.j = k + 1;
    f.b = b;
    f.area = b * h;
    f.centroid = x0 + (k + 0.5) * Le * dir;
    f.normal = dir;
    c.beams.push_back(bonds::make_beam(f, c.s, mat));
  }
  return c;
}

/// Undamped, unbreakable options (pure elastic beam lattice).
inline bonds::BeamSetOptions elastic_options() {
  bonds::BeamSetOptions o;
  o.damping = "none";
  return o;
}

/// Sum of all beam loads on each particle (force, torque) for the current state.
inline void beam_loads(bonds::BeamSet& set, ParticleState& s) {
  for (std::size_t p = 0; p < s.size(); ++p) {
    s.force[p].setZero();
    s.torque[p].setZero();
  }
  ForceContext ctx;
  set.accumulate(ctx, s);
}

/// Central finite-difference tangent K = -d(loads)/d(dofs) over all 6 n DOFs (translation, spatial rotation
/// vector per particle), step hx [m] for translations and hr [rad] for rotations.
inline Eigen::MatrixXd fd_tangent(bonds::BeamSet& set, ParticleState s, double hx, double hr) {
  const int n = static_cast<int>(s.size());
  Eigen::MatrixXd K(6 * n, 6 * n);
  auto loads = [&](ParticleState& st) {
    beam_loads(set, st);
    Eigen::VectorXd g(6 * n);
    for (int p = 0; p < n; ++p) {
      g.segment<3>(6 * p) = st.force[p];
      g.segment<3>(6 * p + 3) = st.torque[p];
    }
    return g;
  };
  for (int c = 0; c < 6 * n; ++c) {
    const int p = c / 6, d = c % 6;
    ParticleState a = s, b = s;
    if (d < 3) {
      a.x[p][d] += hx;
      b.x[p][d] -= hx;
    } else {
      Vec3 w = Vec3::Zero();
      w[d - 3] = hr;
      a.q[p] = rotation_vector(w) * s.q[p];
      b.q[p] = rotation_vector(-w) * s.q[p];
    }
    const double h = d < 3 ? hx : hr;
    K.col(c) = -(loads(a) - loads(b)) / (2.0 * h);
  }
  return K;
}

}  // namespace ridgedem::verify
