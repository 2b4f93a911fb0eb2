// ridgedem/bonds/dynamic_relaxation.cpp — kinetic-damping dynamic relaxation (see dynamic_relaxation.hpp).
#include "bonds/dynamic_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace ridgedem::bonds {
namespace {

/// Gershgorin bound of the global row sums of one node's translational / rotational rows of beam b:
/// a global 3x3 block E B E^T has row 1-norms <= sqrt(3) ||B||_2 <= sqrt(3) sqrt(||B||_1 ||B||_inf).
void row_bounds(const Beam& bm, double out[2][2]) {
  const Eigen::Matrix<double, 12, 12> K = local_stiffness(bm);
  for (int node = 0; node < 2; ++node)
    for (int kind = 0; kind < 2; ++kind) {
      const int r0 = 6 * node + 3 * kind;
      double sum = 0.0;
      for (int cb = 0; cb < 4; ++cb) {
        const Mat3 B = K.block<3, 3>(r0, 3 * cb);
        const double n1 = B.cwiseAbs().colwise().sum().maxCoeff();
        const double ninf = B.cwiseAbs().rowwise().sum().maxCoeff();
        sum += std::sqrt(3.0 * n1 * ninf);
      }
      out[node][kind] = sum;
    }
}

Quat exp_map(const Vec3& w) {
  const double a = w.norm();
  if (a < 1e-300) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(a, w / a));
}

}  // namespace

RelaxationResult relax(ParticleState& s, BeamSet& beams, const RelaxationProblem& pb, const RelaxationOptions& opt) {
  const std::size_t n = s.size();
  std::vector<double> mt(n, 0.0), mr(n, 0.0);
  double Lsum = 0.0;
  for (const Beam& bm : beams.beams()) {
    double rb[2][2];
    row_bounds(bm, rb);
    mt[bm.i] += rb[0][0];
    mr[bm.i] += rb[0][1];
    mt[bm.j] += rb[1][0];
    mr[bm.j] += rb[1][1];
    Lsum += bm.L0;
  }
  const double Lref = opt.length_scale > 0.0 ? opt.length_scale : (beams.size() ? Lsum / beams.size() : 1.0);
  double xmax = Lref, s2 = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    xmax = std::max(xmax, s.x[p].norm());
    s2 += mt[p] * mt[p] + (mr[p] / Lref) * (mr[p] / Lref);
  }
  for (std::size_t p = 0; p < n; ++p) {
    mt[p] = std::max(0.25 * opt.mass_safety * mt[p], 1e-300);
    mr[p] = std::max(0.25 * opt.mass_safety * mr[p], 1e-300);
  }
  // Free-DOF masks (1 = free) per particle and component.
  std::vector<Vec3> ft(n, Vec3::Ones()), fr(n, Vec3::Ones());
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint8_t m = s.is_free(p) ? (pb.fixed.empty() ? 0 : pb.fixed[p]) : 0x3F;
    for (int d = 0; d < 3; ++d) {
      if (m & (1u << d)) ft[p][d] = 0.0;
      if (m & (1u << (3 + d))) fr[p][d] = 0.0;
    }
  }
  std::vector<Vec3> v(n, Vec3::Zero()), w(n, Vec3::Zero());
  const bool damping_was = beams.damping_enabled();
  beams.set_damping_enabled(false);
  std::vector<Vec3> save_v = s.v, save_w = s.omega;

  RelaxationResult res;
  res.roundoff_floor = 0.5 * std::numeric_limits<double>::epsilon() * xmax * std::sqrt(s2);
  double ke_prev = 0.0;
  ForceContext ctx;
  ctx.dt = 1.0;
  for (std::int64_t it = 0; it < opt.max_iterations; ++it) {
    for (std::size_t p = 0; p < n; ++p) {
      s.force[p] = pb.force.empty() ? Vec3::Zero() : pb.force[p];
      s.torque[p] = pb.torque.empty() ? Vec3::Zero() : pb.torque[p];
    }
    ctx.step = it;
    beams.accumulate(ctx, s);
    double r2 = 0.0, ref2 = 0.0, ke = 0.0;
    for (std::size_t p = 0; p < n; ++p) {
      const Vec3 F = s.force[p], M = s.torque[p] / Lref;
      const Vec3 rf = F.cwiseProduct(ft[p]), rm = M.cwiseProduct(fr[p]);
      r2 += rf.squaredNorm() + rm.squaredNorm();
      // Reactions on fixed DOFs are minus the residual there.
      ref2 += (F - rf).squaredNorm() + (M - rm).squaredNorm();
      if (!pb.force.empty()) ref2 += pb.force[p].cwiseProduct(ft[p]).squaredNorm();
      if (!pb.torque.empty()) ref2 += (pb.torque[p] / Lref).cwiseProduct(fr[p]).squaredNorm();
      v[p] += rf / mt[p];
      w[p] += s.torque[p].cwiseProduct(fr[p]) / mr[p];
      ke += mt[p] * v[p].squaredNorm() + mr[p] * w[p].squaredNorm();
    }
    res.iterations = it;
    res.residual = std::sqrt(r2);
    res.reference = std::sqrt(ref2);
    if (!std::isfinite(r2) || !std::isfinite(ke)) {
      beams.set_damping_enabled(damping_was);
      throw InstabilityError("dynamic relaxation: non-finite residual at iteration " + std::to_string(it));
    }
    if (res.residual <= opt.tolerance * std::max(res.reference, opt.force_floor)) {
      res.converged = true;
      break;
    }
    if (res.residual <= res.roundoff_floor) {
      res.converged = true;
      res.at_roundoff = true;
      break;
    }
    if (ke < ke_prev) {
      // Kinetic-energy peak passed: restart from rest.
      for (std::size_t p = 0; p < n; ++p) {
        v[p].setZero();
        w[p].setZero();
      }
      ke_prev = 0.0;
      continue;
    }
    ke_prev = ke;
    for (std::size_t p = 0; p < n; ++p) {
      s.x[p] += v[p];
      if (w[p].squaredNorm() > 0.0) s.q[p] = (exp_map(w[p]) * s.q[p]).normalized();
    }
  }
  s.v = std::move(save_v);
  s.omega = std::move(save_w);
  beams.set_damping_enabled(damping_was);
  return res;
}

}  // namespace ridgedem::bonds
