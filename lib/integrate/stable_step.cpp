// ridgedem/integrate/stable_step.cpp — stable-step estimate and its numerical measurement (see stable_step.hpp).
#include "integrate/stable_step.hpp"

#include "integrate/spectral_step.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <iomanip>
#include <sstream>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

namespace ridgedem::integrate {

// The spectral estimate is this fraction of the linear limit of the assembled system at the state given. The
// run's limit, measured by bisection (scripts/critical-step, stable end of a <= 3 % bracket; validation/stability),
// against that linear limit at t = 0: 0.97-1.01 on lab S1 (whole floe and three reduced tessellations, 0.1-1 s
// windows), S2 and S3, 0.977 on a reduced full-scale S1 floe, 0.978 on cases/mini, 0.91 on a reduced S4 floe
// (0.3 s) and 0.90 on it with ice.damping_ratio = 1.5. What the linearisation leaves out (the geometric stiffness of
// the prestress, the contacts' lever arms, contacts that open during the run; for damping that is not
// proportional, a slower mode with more damping) lowers the limit by up to 10 %. At 0.85 the estimate is 0.81-0.95
// of the measured stable step over all 56 rows of the map (validation/stability/map.csv), never above it.
constexpr double kSpectralMargin = 0.85;

double critical_step(double omega, double zeta) {
  if (!(omega > 0.0)) return std::numeric_limits<double>::infinity();
  return (2.0 / omega) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

StableStep estimate_stable_step(const ParticleState& state, std::span<const ForceTerm* const> terms,
                                StepEstimate method) {
  StableStep best;
  best.method = method;
  struct Mode {
    double dt = std::numeric_limits<double>::infinity(), omega = 0.0, zeta = 0.0;
    std::string where = "no stiffness";
  } bound, spectral;
  Linearisation lin;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const ForceTerm* t = terms[k];
    const StabilityHint h = t->stability(state);
    const double dt = critical_step(h.omega, h.zeta);
    const std::string where = h.where.empty() ? t->name() : h.where;
    if (dt < bound.dt) bound = {dt, h.omega, h.zeta, where};
    if (!h.covered && dt < spectral.dt) spectral = {dt, h.omega, h.zeta, where};
    t->add_linearisation(state, lin);
    lin.origin.resize(lin.blocks.size(), static_cast<std::uint8_t>(std::min<std::size_t>(k, 255)));
  }
  const SpectralStep sp = spectral_stable_step(state, lin);
  best.lanczos_iterations = sp.iterations;
  if (kSpectralMargin * sp.dt_crit < spectral.dt) {
    std::ostringstream w;
    const std::string term = sp.origin >= 0 && static_cast<std::size_t>(sp.origin) < terms.size()
                                 ? terms[static_cast<std::size_t>(sp.origin)]->name()
                                 : std::string("system");
    w << "spectral: highest mode of the " << term << " linearisation (" << std::lround(100.0 * sp.origin_share)
      << " % of its strain energy), largest at particle " << sp.particle << ", "
      << std::lround(100.0 * sp.rotation_share) << " % rotation, zeta = " << std::setprecision(3) << sp.zeta
      << ", " << sp.iterations << " Lanczos steps";
    spectral = {kSpectralMargin * sp.dt_crit, sp.omega, sp.zeta, w.str()};
  }
  best.dt_bound = bound.dt;
  best.where_bound = bound.where;
  best.dt_spectral = spectral.dt;
  best.where_spectral = spectral.where;
  const Mode& use = method == StepEstimate::spectral ? spectral : bound;
  best.dt_crit = use.dt;
  best.omega = use.omega;
  best.zeta = use.zeta;
  best.where = use.where;
  return best;
}

namespace {

Quat small_rotation(int axis, double angle) {
  Vec3 a = Vec3::Zero();
  a[axis] = 1.0;
  return Quat(Eigen::AngleAxisd(angle, a));
}

}  // namespace

MeasuredStableStep measure_stable_step(const ParticleState& state, const ForceFunction& forces, double dq, double dv,
                                       double dt_upper) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  std::vector<std::size_t> fr;
  for (std::size_t i = 0; i < state.size(); ++i)
    if (state.is_free(i)) fr.push_back(i);
  const int n = static_cast<int>(6 * fr.size());
  MeasuredStableStep out;
  out.dofs = n;
  if (n == 0) return out;

  // Radius of gyration per free particle: converts the length steps into rotation steps.
  std::vector<double> rg(fr.size());
  for (std::size_t k = 0; k < fr.size(); ++k) {
    const std::size_t i = fr[k];
    rg[k] = std::sqrt(state.inertia[i].sum() / (2.0 * state.mass[i]));
  }

  auto generalised = [&](ParticleState& s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.force[i].setZero();
      s.torque[i].setZero();
    }
    forces(s);
    VectorXd f(n);
    for (std::size_t k = 0; k < fr.size(); ++k) {
      f.segment<3>(6 * k) = s.force[fr[k]];
      f.segment<3>(6 * k + 3) = s.torque[fr[k]];
    }
    return f;
  };

  MatrixXd K(n, n), C(n, n), M = MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    const std::size_t k = static_cast<std::size_t>(j / 6), i = fr[k];
    const int c = j % 6;
    for (int pass = 0; pass < 2; ++pass) {
      // pass 0: position / orientation; pass 1: velocity / angular velocity
      const double h = (pass == 0 ? dq : dv) / (c < 3 ? 1.0 : rg[k]);
      VectorXd fp, fm;
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        ParticleState s = state;
        if (pass == 0) {
          if (c < 3) s.x[i][c] += sgn * h;
          else s.q[i] = (small_rotation(c - 3, sgn * h) * s.q[i]).normalized();
        } else {
          if (c < 3) s.v[i][c] += sgn * h;
          else s.omega[i][c - 3] += sgn * h;
        }
        (sgn > 0 ? fp : fm) = generalised(s);
      }
      (pass == 0 ? K : C).col(j) = -(fp - fm) / (2.0 * h);
    }
  }
  for (std::size_t k = 0; k < fr.size(); ++k) {
    const std::size_t i = fr[k];
    M.block<3, 3>(6 * k, 6 * k) = state.mass[i] * Mat3::Identity();
    const Mat3 R = state.q[i].toRotationMatrix();
    M.block<3, 3>(6 * k + 3, 6 * k + 3) = R * state.inertia[i].asDiagonal() * R.transpose();
  }
  const MatrixXd Minv = M.inverse();
  const MatrixXd B = Minv * K, D = Minv * C;

  // omega_max^2: dominant eigenvalue of M^-1 K by power iteration from a fixed start vector.
  VectorXd x(n);
  for (int j = 0; j < n; ++j) x[j] = 1.0 + 0.1 * j;
  x.normalize();
  double lambda = 0.0;
  for (int it = 0; it < 2000; ++it) {
    VectorXd y = B * x;
    const double ny = y.norm();
    if (ny == 0.0) break;
    lambda = x.dot(y);
    x = y / ny;
  }
  out.omega_max = lambda > 0.0 ? std::sqrt(lambda) : 0.0;

  // Spectral radius of the linearised step operator on (x, dt v).
  const MatrixXd I = MatrixXd::Identity(n, n);
  auto rho = [&](double dt) {
    MatrixXd A(2 * n, 2 * n);
    A.topLeftCorner(n, n) = I - dt * dt * B;
    A.topRightCorner(n, n) = I - dt * D;
    A.bottomLeftCorner(n, n) = -dt * dt * B;
    A.bottomRightCorner(n, n) = I - dt * D;
    Eigen::EigenSolver<MatrixXd> es(A, false);
    return es.eigenvalues().cwiseAbs().maxCoeff();
  };
  // Rigid-body (zero-stiffness) modes form 2x2 Jordan blocks at eigenvalue 1, which round-off splits by
  // ~sqrt(eps); 1e-6 separates them from a genuine instability (whose growth is ~sqrt(dt - dt_crit)).
  constexpr double kUnstable = 1.0 + 1e-6;
  if (rho(dt_upper) <= kUnstable) return out;  // stable up to dt_upper: report +inf
  double lo = 0.0, hi = dt_upper;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rho(mid) > kUnstable ? hi : lo) = mid;
  }
  out.dt_crit = 0.5 * (lo + hi);
  return out;
}

}  // namespace ridgedem::integrate
