// verification/floe/floe_fixtures.hpp — builders and measurements shared by the floe-level rungs of the beam
// ladder: a tessellated rectangular floe patch (scene/floe_builder.hpp) with its end columns identified, least-
// squares fits of displacement fields, and the quasi-static measurement of the lattice's effective in-plane
// Young's modulus and out-of-plane bending stiffness by dynamic relaxation (bonds/dynamic_relaxation.hpp).
//
// Loading (both measurements): the strip [0, L] x [0, W] is free-free; the cells touching x = 0 ("rear") and
// x = L ("front") receive equal and opposite loads distributed in proportion to the length of their edge on that
// boundary (a uniform traction / uniform end moment), so the load is self-equilibrated and the strip is in
// uniaxial tension or pure bending away from the ends (St-Venant). The cell nearest the centre is pinned (all 6
// DOFs) only to remove the rigid-body modes; its reaction is zero to the relaxation tolerance, so it does not
// disturb the field. Strains and curvatures are fitted on the interior cells x in [x_lo, x_hi] (default the middle
// half), where the end boundary layers (decay over ~ W) have died out.
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <vector>

#include "bonds/beam_set.hpp"
#include "bonds/dynamic_relaxation.hpp"
#include "scene/floe_builder.hpp"

namespace ridgedem::verify::floe {

/// A tessellated floe in its own System (not yet a Simulation) and the cells on its x = 0 and x = L edges.
struct Patch {
  integrate::System sys;
  scene::BuiltFloe floe;
  double L = 0.0, W = 0.0, h = 0.0;
  std::vector<std::int32_t> rear, front;   ///< particle ids of the cells with an edge on x = 0 / x = L
  std::vector<double> rear_len, front_len; ///< length of that edge [m]
  std::int32_t centre = -1;                ///< cell whose centroid is nearest (L/2, W/2)
};

/// Patch of length L, width W, thickness h (prisms z in [z_bottom, z_bottom + h]), target cell size dbar.
inline Patch make_patch(double L, double W, double h, double dbar, std::uint64_t seed,
                        const bonds::BeamMaterial& mat, double z_bottom, double density = 930.0) {
  Patch p;
  p.L = L;
  p.W = W;
  p.h = h;
  scene::FloeSpec spec;
  spec.tessellation.length = L;
  spec.tessellation.width = W;
  spec.tessellation.z_bottom = z_bottom;
  spec.tessellation.z_top = z_bottom + h;
  spec.tessellation.mean_size = dbar;
  spec.tessellation.seed = seed;
  spec.density = density;
  spec.material = mat;
  p.floe = scene::add_floe(spec, p.sys);
  const double eps = 1e-9 * (L + W);
  double best = 1e300;
  for (std::size_t c = 0; c < p.floe.tessellation.cells.size(); ++c) {
    const auto& cell = p.floe.tessellation.cells[c];
    const std::int32_t id = p.floe.particles[c];
    const std::size_t nv = cell.polygon.size();
    double on_rear = 0.0, on_front = 0.0;
    for (std::size_t k = 0; k < nv; ++k) {
      if (cell.edge_neighbour[k] >= 0) continue;
      const Vec2 a = cell.polygon[k], b = cell.polygon[(k + 1) % nv];
      if (std::abs(a.x()) < eps && std::abs(b.x()) < eps) on_rear += (b - a).norm();
      if (std::abs(a.x() - L) < eps && std::abs(b.x() - L) < eps) on_front += (b - a).norm();
    }
    if (on_rear > 0.0) {
      p.rear.push_back(id);
      p.rear_len.push_back(on_rear);
    }
    if (on_front > 0.0) {
      p.front.push_back(id);
      p.front_len.push_back(on_front);
    }
    const double d = (cell.centroid - Vec2(0.5 * L, 0.5 * W)).norm();
    if (d < best) {
      best = d;
      p.centre = id;
    }
  }
  return p;
}

/// Least-squares coefficients of f over the basis functions phi_k(x, y) evaluated at the given points.
template <class Basis>
Eigen::VectorXd lsq_fit(const std::vector<Vec2>& pts, const std::vector<double>& f, int nb, Basis basis) {
  Eigen::MatrixXd A(pts.size(), nb);
  Eigen::VectorXd b(pts.size());
  for (std::size_t r = 0; r < pts.size(); ++r) {
    const Eigen::VectorXd row = basis(pts[r]);
    A.row(r) = row.transpose();
    b[r] = f[r];
  }
  return A.colPivHouseholderQr().solve(b);
}

struct TensionResult {
  double E_eff = 0.0;   ///< sigma / eps_xx with sigma = F / (W h) [Pa]
  double nu_eff = 0.0;  ///< -eps_yy / eps_xx [-]
  double eps = 0.0;     ///< fitted eps_xx [-]
  bonds::RelaxationResult dr;
};

/// Uniaxial tension by a uniform end traction sigma [Pa] (total F = sigma W h on each end).
inline TensionResult measure_tension(Patch& p, double sigma, double rel_tol = 1e-9, double x_lo = 0.25,
                                     double x_hi = 0.75) {
  bonds::BeamSetOptions o;
  o.damping = "none";
  bonds::BeamSet set(p.floe.beams, p.sys.state, o);
  ParticleState s = p.sys.state;
  const std::size_t n = s.size();
  bonds::RelaxationProblem pb;
  pb.force.assign(n, Vec3::Zero());
  pb.fixed.assign(n, 0);
  const double F = sigma * p.W * p.h;
  for (std::size_t k = 0; k < p.rear.size(); ++k) pb.force[p.rear[k]].x() -= F * p.rear_len[k] / p.W;
  for (std::size_t k = 0; k < p.front.size(); ++k) pb.force[p.front[k]].x() += F * p.front_len[k] / p.W;
  pb.fixed[p.centre] = 0x3F;
  bonds::RelaxationOptions opt;
  opt.tolerance = rel_tol;
  opt.max_iterations = 200000;
  TensionResult r;
  r.dr = bonds::relax(s, set, pb, opt);
  std::vector<Vec2> pts;
  std::vector<double> ux, uy;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x0 = p.sys.state.x[i];
    if (x0.x() < x_lo * p.L || x0.x() > x_hi * p.L) continue;
    pts.emplace_back(x0.x(), x0.y());
    ux.push_back(s.x[i].x() - x0.x());
    uy.push_back(s.x[i].y() - x0.y());
  }
  auto lin = [](const Vec2& q) { return Eigen::Vector3d(1.0, q.x(), q.y()); };
  const Eigen::VectorXd cx = lsq_fit(pts, ux, 3, lin), cy = lsq_fit(pts, uy, 3, lin);
  r.eps = cx[1];
  r.E_eff = sigma / cx[1];
  r.nu_eff = -cy[2] / cx[1];
  return r;
}

struct BendingResult {
  double EI_eff = 0.0;  ///< M / kappa_xx of the whole strip [N m^2]
  double nu_b = 0.0;    ///< anticlastic ratio -kappa_yy / kappa_xx [-]
  double D_eff = 0.0;   ///< plate rigidity E_b h^3 / (12 (1 - nu_b^2)), E_b = 12 EI_eff / (W h^3) [N m]
  double kappa = 0.0;   ///< fitted kappa_xx [1/m]
  bonds::RelaxationResult dr;
};

/// Pure bending by a uniform end moment M [N m] about y (total on each end).
inline BendingResult measure_bending(Patch& p, double M, double rel_tol = 1e-9, double x_lo = 0.25,
                                     double x_hi = 0.75) {
  bonds::BeamSetOptions o;
  o.damping = "none";
  bonds::BeamSet set(p.floe.beams, p.sys.state, o);
  ParticleState s = p.sys.state;
  const std::size_t n = s.size();
  bonds::RelaxationProblem pb;
  pb.torque.assign(n, Vec3::Zero());
  pb.fixed.assign(n, 0);
  for (std::size_t k = 0; k < p.rear.size(); ++k) pb.torque[p.rear[k]].y() -= M * p.rear_len[k] / p.W;
  for (std::size_t k = 0; k < p.front.size(); ++k) pb.torque[p.front[k]].y() += M * p.front_len[k] / p.W;
  pb.fixed[p.centre] = 0x3F;
  bonds::RelaxationOptions opt;
  opt.tolerance = rel_tol;
  opt.max_iterations = 200000;
  BendingResult r;
  r.dr = bonds::relax(s, set, pb, opt);
  std::vector<Vec2> pts;
  std::vector<double> w;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x0 = p.sys.state.x[i];
    if (x0.x() < x_lo * p.L || x0.x() > x_hi * p.L) continue;
    pts.emplace_back(x0.x(), x0.y());
    w.push_back(s.x[i].z() - x0.z());
  }
  auto quad = [](const Vec2& q) {
    Eigen::VectorXd b(6);
    b << 1.0, q.x(), q.y(), 0.5 * q.x() * q.x(), q.x() * q.y(), 0.5 * q.y() * q.y();
    return b;
  };
  const Eigen::VectorXd c = lsq_fit(pts, w, 6, quad);
  // A moment +M about +y on the front end bends the strip with w'' = -M/EI (z up, x along the strip).
  r.kappa = -c[3];
  r.EI_eff = M / r.kappa;
  r.nu_b = -c[5] / c[3];
  const double Eb = 12.0 * r.EI_eff / (p.W * p.h * p.h * p.h);
  r.D_eff = Eb * p.h * p.h * p.h / (12.0 * (1.0 - r.nu_b * r.nu_b));
  return r;
}

}  // namespace ridgedem::verify::floe
