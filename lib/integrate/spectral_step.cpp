// ridgedem/integrate/spectral_step.cpp — Lanczos estimate of the stable step (see spectral_step.hpp).
#include "integrate/spectral_step.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "integrate/stable_step.hpp"

namespace ridgedem::integrate {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

/// The mass-scaled operator A = M^-1/2 K M^-1/2 on the free particles (6 dofs each), applied block by block.
class ScaledOperator {
 public:
  ScaledOperator(const ParticleState& s, const Linearisation& lin) : lin_(lin) {
    const std::size_t n = s.size();
    slot_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
      if (s.is_free(i) && s.mass[i] > 0.0) {
        slot_[i] = static_cast<std::int32_t>(free_.size());
        free_.push_back(static_cast<std::int32_t>(i));
      }
    minv_t_.resize(free_.size());
    minv_r_.resize(free_.size());
    for (std::size_t k = 0; k < free_.size(); ++k) {
      const std::size_t i = static_cast<std::size_t>(free_[k]);
      minv_t_[k] = 1.0 / std::sqrt(s.mass[i]);
      const Mat3 R = s.q[i].toRotationMatrix();
      minv_r_[k] = R * s.inertia[i].cwiseInverse().cwiseSqrt().asDiagonal() * R.transpose();
    }
    // Blocks that touch a free particle, and per free particle the (block, side) list in block order.
    std::vector<std::vector<std::int32_t>> inc(free_.size());
    for (std::size_t b = 0; b < lin.blocks.size(); ++b) {
      const auto& bl = lin.blocks[b];
      const std::int32_t si = slot(bl.i), sj = bl.j == bl.i ? -1 : slot(bl.j);
      if (si < 0 && sj < 0) continue;
      const std::int32_t id = static_cast<std::int32_t>(used_.size());
      used_.push_back(static_cast<std::int32_t>(b));
      if (si >= 0) inc[static_cast<std::size_t>(si)].push_back(2 * id);
      if (sj >= 0) inc[static_cast<std::size_t>(sj)].push_back(2 * id + 1);
    }
    off_.assign(free_.size() + 1, 0);
    for (std::size_t k = 0; k < free_.size(); ++k) off_[k + 1] = off_[k] + static_cast<std::int32_t>(inc[k].size());
    idx_.reserve(static_cast<std::size_t>(off_.back()));
    for (const auto& v : inc) idx_.insert(idx_.end(), v.begin(), v.end());
    buf_.resize(used_.size());
  }

  int dofs() const { return 6 * static_cast<int>(free_.size()); }
  std::int32_t particle(std::size_t k) const { return free_[k]; }
  std::size_t blocks_used() const { return used_.size(); }
  std::int32_t block_index(std::size_t u) const { return used_[u]; }

  /// y = M^-1/2 X M^-1/2 x with X = K (stiff) or C.
  void apply(const Eigen::VectorXd& x, Eigen::VectorXd& y, bool stiff) {
    const std::int64_t nb = static_cast<std::int64_t>(used_.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t u = 0; u < nb; ++u) {
      const auto& bl = lin_.blocks[static_cast<std::size_t>(used_[static_cast<std::size_t>(u)])];
      Vec12 z = Vec12::Zero();
      const std::int32_t si = slot(bl.i), sj = bl.j == bl.i ? -1 : slot(bl.j);
      if (si >= 0) z.head<6>() = scaled(x, si);
      if (sj >= 0) z.tail<6>() = scaled(x, sj);
      buf_[static_cast<std::size_t>(u)] = (stiff ? bl.K : bl.C) * z;
    }
    const std::int64_t nf = static_cast<std::int64_t>(free_.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < nf; ++k) {
      Vec6 f = Vec6::Zero();
      for (std::int32_t e = off_[static_cast<std::size_t>(k)]; e < off_[static_cast<std::size_t>(k) + 1]; ++e) {
        const std::int32_t code = idx_[static_cast<std::size_t>(e)];
        const Vec12& g = buf_[static_cast<std::size_t>(code >> 1)];
        f += (code & 1) ? Vec6(g.tail<6>()) : Vec6(g.head<6>());
      }
      const std::size_t kk = static_cast<std::size_t>(k);
      y.segment<3>(6 * k) = minv_t_[kk] * f.head<3>();
      y.segment<3>(6 * k + 3) = minv_r_[kk] * f.tail<3>();
    }
  }

  /// Strain energy share per block origin of the mode y (in scaled coordinates): z^T K_b z per block.
  double block_energy(const Eigen::VectorXd& x, std::size_t u) const {
    const auto& bl = lin_.blocks[static_cast<std::size_t>(used_[u])];
    Vec12 z = Vec12::Zero();
    const std::int32_t si = slot(bl.i), sj = bl.j == bl.i ? -1 : slot(bl.j);
    if (si >= 0) z.head<6>() = scaled(x, si);
    if (sj >= 0) z.tail<6>() = scaled(x, sj);
    return z.dot(bl.K * z);
  }

 private:
  std::int32_t slot(std::int32_t p) const {
    return p >= 0 && static_cast<std::size_t>(p) < slot_.size() ? slot_[static_cast<std::size_t>(p)] : -1;
  }
  Vec6 scaled(const Eigen::VectorXd& x, std::int32_t k) const {
    Vec6 z;
    z.head<3>() = minv_t_[static_cast<std::size_t>(k)] * x.segment<3>(6 * k);
    z.tail<3>() = minv_r_[static_cast<std::size_t>(k)] * x.segment<3>(6 * k + 3);
    return z;
  }

  const Linearisation& lin_;
  std::vector<std::int32_t> slot_, free_, used_, off_, idx_;
  std::vector<double> minv_t_;
  std::vector<Mat3> minv_r_;
  std::vector<Vec12> buf_;
};

/// Deterministic start vector in [-1, 1] (splitmix64 of the index): no thread or platform dependence.
double start_entry(std::uint64_t k) {
  std::uint64_t z = k + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * (static_cast<double>(z >> 11) * 0x1.0p-53) - 1.0;
}

double dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a.dot(b); }  // Eigen: fixed order

/// Eigen-decomposition of the tridiagonal T = tridiag(e, d, e) after scaling it by a power of two to a largest
/// diagonal entry in [0.5, 1): the result is then exactly homogeneous in the scale of T (a Cauchy–Froude twin's
/// T is a power-of-two multiple, and its estimate must be too, bit for bit: rung similarity). Returns the largest
/// eigenvalue (in T's units) and its eigenvector.
double top_eigenpair(const double* alpha, const double* beta, int m, Eigen::VectorXd& vec) {
  double big = 0.0;
  for (int k = 0; k < m; ++k) big = std::max(big, std::abs(alpha[k]));
  int ex = 0;
  if (big > 0.0) std::frexp(big, &ex);
  Eigen::VectorXd d(m), e(std::max(m - 1, 0));
  for (int k = 0; k < m; ++k) d[k] = std::ldexp(alpha[k], -ex);
  for (int k = 0; k + 1 < m; ++k) e[k] = std::ldexp(beta[k], -ex);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(d, e, Eigen::ComputeEigenvectors);
  vec = es.eigenvectors().col(m - 1);
  return std::ldexp(es.eigenvalues()[m - 1], ex);
}

}  // namespace

SpectralStep spectral_stable_step(const ParticleState& state, const Linearisation& lin,
                                  const SpectralOptions& opt) {
  SpectralStep out;
  ScaledOperator A(state, lin);
  const int n = A.dofs();
  if (n == 0 || A.blocks_used() == 0) return out;

  Eigen::VectorXd v0(n);
  for (int k = 0; k < n; ++k) v0[k] = start_entry(static_cast<std::uint64_t>(k));
  v0.normalize();

  // Lanczos three-term recurrence without reorthogonalisation: lost orthogonality only repeats converged Ritz
  // values (Parlett ch. 13), which leaves the largest one valid. The basis is not stored: a second pass with the
  // same start vector rebuilds it to form the Ritz vector.
  const int m_max = std::min(opt.max_iterations, n);
  std::vector<double> alpha, beta;  // T = tridiag(beta, alpha, beta)
  double last_theta = 0.0;
  auto run = [&](int steps, const Eigen::VectorXd* s, Eigen::VectorXd* ritz) {
    Eigen::VectorXd v = v0, v_prev = Eigen::VectorXd::Zero(n), w(n);
    double b_prev = 0.0;
    for (int k = 0; k < steps; ++k) {
      if (ritz) *ritz += (*s)[k] * v;
      A.apply(v, w, true);
      const double a = dot(w, v);
      w -= a * v + b_prev * v_prev;
      const double b = w.norm();
      if (!ritz) {
        alpha.push_back(a);
        beta.push_back(b);
      }
      if (!(b > 1e-300)) return k + 1;  // invariant subspace: T is exact
      v_prev = v;
      v = w / b;
      b_prev = b;
      if (!ritz && (k + 1) % 10 == 0) {
        // Convergence test on the current T_k: the largest Ritz value and its residual beta_k |s_k|.
        const int m = k + 1;
        Eigen::VectorXd sv;
        const double theta = top_eigenpair(alpha.data(), beta.data(), m, sv);
        const double res = b * std::abs(sv[m - 1]);
        const bool settled = theta > 0.0 && (res < opt.tolerance * theta ||
                                             std::abs(theta - last_theta) < opt.tolerance * theta);
        last_theta = theta;
        if (settled) return m;
      }
    }
    return steps;
  };
  const int m = run(m_max, nullptr, nullptr);
  Eigen::VectorXd s;
  const double theta = top_eigenpair(alpha.data(), beta.data(), m, s);
  const double res = beta[static_cast<std::size_t>(m - 1)] * std::abs(s[m - 1]);
  out.iterations = m;
  if (!(theta > 0.0)) return out;
  out.residual = res / theta;
  out.omega = std::sqrt(theta + res);

  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  alpha.clear();
  beta.clear();
  run(m, &s, &y);
  y.normalize();
  Eigen::VectorXd cy(n);
  A.apply(y, cy, false);
  out.zeta = std::max(0.0, dot(y, cy)) / (2.0 * out.omega);
  out.dt_crit = critical_step(out.omega, out.zeta);

  // Where: the particle with the largest share of the mode, and the term holding most of its strain energy.
  double best = -1.0, rot = 0.0;
  for (int k = 0; k < n / 6; ++k) {
    const double t = y.segment<3>(6 * k).squaredNorm(), r = y.segment<3>(6 * k + 3).squaredNorm();
    if (t + r > best) {
      best = t + r;
      out.particle = A.particle(static_cast<std::size_t>(k));
    }
    rot += r;
  }
  out.rotation_share = rot;
  std::vector<double> energy;
  for (std::size_t u = 0; u < A.blocks_used(); ++u) {
    const std::size_t b = static_cast<std::size_t>(A.block_index(u));
    const int o = b < lin.origin.size() ? lin.origin[b] : 0;
    if (energy.size() <= static_cast<std::size_t>(o)) energy.resize(static_cast<std::size_t>(o) + 1, 0.0);
    energy[static_cast<std::size_t>(o)] += A.block_energy(y, u);
  }
  double total = 0.0;
  for (double x : energy) total += x;
  for (std::size_t o = 0; o < energy.size(); ++o)
    if (total > 0.0 && energy[o] / total > out.origin_share) {
      out.origin_share = energy[o] / total;
      out.origin = static_cast<int>(o);
    }
  return out;
}

}  // namespace ridgedem::integrate
