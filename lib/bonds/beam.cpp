// ridgedem/bonds/beam.cpp — construction and element kernel of the co-rotational Timoshenko beam (see beam.hpp).
#include "bonds/beam.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace ridgedem::bonds {

BeamSection BeamSection::rectangle(double b, double h, double shear_factor) {
  BeamSection s;
  s.b = b;
  s.h = h;
  s.A = b * h;
  s.As = shear_factor * s.A;
  s.I2 = b * h * h * h / 12.0;
  s.I3 = h * b * b * b / 12.0;
  const double a = std::max(b, h), c = std::min(b, h);
  const double r = c / a;
  s.J = a * c * c * c * (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0));
  s.W2 = b * h * h / 6.0;
  s.W3 = h * b * b / 6.0;
  s.WT = s.J / c;
  return s;
}

Beam make_beam(const BondFace& face, const ParticleState& state, const BeamMaterial& mat, const Vec3& up,
               bool keep_order) {
  if (face.i < 0 || face.j < 0 || face.i == face.j || static_cast<std::size_t>(std::max(face.i, face.j)) >= state.size())
    throw GeometryError("beam: invalid particle pair (" + std::to_string(face.i) + ", " + std::to_string(face.j) + ")");
  if (!(face.b > 0.0) || !(face.area > 0.0))
    throw GeometryError("beam: shared face needs width > 0 and area > 0");
  if (!(mat.E > 0.0) || !(mat.nu > -1.0) || !(mat.nu < 0.5))
    throw InputError("beam.E/nu", std::to_string(mat.E) + "/" + std::to_string(mat.nu), "need E > 0, -1 < nu < 0.5");
  Beam bm;
  bm.i = face.i;
  bm.j = face.j;
  const bool swapped = !keep_order && bm.i > bm.j;
  if (swapped) std::swap(bm.i, bm.j);
  bm.image = face.offset_j != Vec3::Zero();
  if (bm.image) bm.offset = swapped ? Vec3(-face.offset_j) : face.offset_j;
  const Vec3& x1 = state.x[bm.i];
  const Vec3 x2 = node2_position(bm, state.x[bm.j]);
  const Vec3 d = x2 - x1;
  bm.L0 = d.norm();
  if (!(bm.L0 > 0.0)) throw GeometryError("beam: coincident centroids");
  const Vec3 e1 = d / bm.L0;
  Vec3 e3 = up - up.dot(e1) * e1;
  if (e3.norm() < 1e-6 * up.norm()) throw GeometryError("beam: 'up' direction parallel to the beam axis");
  e3.normalize();
  const Vec3 e2 = e3.cross(e1);
  Mat3 E0;
  E0.col(0) = e1;
  E0.col(1) = e2;
  E0.col(2) = e3;
  const Quat qE0(E0);
  bm.off1 = (state.q[bm.i].conjugate() * qE0).normalized();
  bm.off2 = (state.q[bm.j].conjugate() * qE0).normalized();

  bm.sec = BeamSection::rectangle(face.b, face.area / face.b);
  bm.E = mat.E;
  bm.G = mat.E / (2.0 * (1.0 + mat.nu));
  const double L = bm.L0;
  bm.phi2 = 12.0 * bm.E * bm.sec.I2 / (bm.G * bm.sec.As * L * L);
  bm.phi3 = 12.0 * bm.E * bm.sec.I3 / (bm.G * bm.sec.As * L * L);
  bm.k_ax = bm.E * bm.sec.A / L;
  bm.k_t = bm.G * bm.sec.J / L;
  bm.k2_d = bm.E * bm.sec.I2 * (4.0 + bm.phi2) / (L * (1.0 + bm.phi2));
  bm.k2_o = bm.E * bm.sec.I2 * (2.0 - bm.phi2) / (L * (1.0 + bm.phi2));
  bm.k3_d = bm.E * bm.sec.I3 * (4.0 + bm.phi3) / (L * (1.0 + bm.phi3));
  bm.k3_o = bm.E * bm.sec.I3 * (2.0 - bm.phi3) / (L * (1.0 + bm.phi3));
  // The face centroid is on face.i's side; after a swap node 1 is face.j, whose copy touching it is shifted by −offset_j.
  const Vec3 centroid = (swapped && bm.image) ? Vec3(face.centroid - face.offset_j) : face.centroid;
  bm.face_body = state.q[bm.i].conjugate() * (centroid - x1);
  bm.sigma_f = mat.sigma_f;
  bm.tau_f = mat.tau_f;
  bm.G_f = mat.G_f;
  bm.u0 = mat.sigma_f * L / mat.E;
  return bm;
}

namespace {
/// asin with a short odd series for the small arguments of ice beams (|s| < 1e-2: the first omitted term,
/// 35 s^9/1152, is < 3e-17 relative), std::asin otherwise (clamped against round-off beyond +-1).
inline double clamped_asin(double s) {
  if (std::abs(s) < 1e-2) {
    const double s2 = s * s;
    return s * (1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0))));
  }
  return std::asin(std::clamp(s, -1.0, 1.0));
}
}  // namespace

BeamKinematics beam_kinematics(const Beam& bm, const Vec3& x1, const Quat& q1, const Vec3& x2, const Quat& q2) {
  BeamKinematics k;
  const Quat qT1 = q1 * bm.off1;
  const Quat qT2 = q2 * bm.off2;
  // Mean rotation: half of the relative rotation T2 T1^T, taken on the short arc (q0 >= 0).
  Quat qd = qT2 * qT1.conjugate();
  if (qd.w() < 0.0) qd.coeffs() = -qd.coeffs();
  Quat qh(qd.w() + 1.0, qd.x(), qd.y(), qd.z());
  qh.normalize();
  const Mat3 Rb = (qh * qT1).toRotationMatrix();
  const Mat3 T1 = qT1.toRotationMatrix();
  const Mat3 T2 = qT2.toRotationMatrix();

  const Vec3 d = x2 - x1;
  const double l2 = d.squaredNorm();
  k.l = std::sqrt(l2);
  k.u = (l2 - bm.L0 * bm.L0) / (k.l + bm.L0);
  const Vec3 e1 = d / k.l;
  // Smallest rotation taking r1 onto e1, with the exact factor 1/(1 + r1.e1) (keeps E orthonormal).
  const Vec3 r1 = Rb.col(0);
  const Vec3 s = e1 + r1;
  const double c = 1.0 / (1.0 + r1.dot(e1));
  const Vec3 e2 = Rb.col(1) - (Rb.col(1).dot(e1) * c) * s;
  const Vec3 e3 = Rb.col(2) - (Rb.col(2).dot(e1) * c) * s;
  k.E.col(0) = e1;
  k.E.col(1) = e2;
  k.E.col(2) = e3;

  auto local = [&](const Mat3& T) {
    const Vec3 t1 = T.col(0), t2 = T.col(1), t3 = T.col(2);
    return Vec3(clamped_asin(0.5 * (t2.dot(e3) - t3.dot(e2))), clamped_asin(0.5 * (t3.dot(e1) - t1.dot(e3))),
                clamped_asin(0.5 * (t1.dot(e2) - t2.dot(e1))));
  };
  k.th1 = local(T1);
  k.th2 = local(T2);
  return k;
}

NaturalForces elastic_forces(const Beam& bm, const BeamKinematics& k) {
  NaturalForces f;
  f.N = bm.k_ax * k.u;
  f.T = bm.k_t * (k.th2.x() - k.th1.x());
  f.M21 = bm.k2_d * k.th1.y() + bm.k2_o * k.th2.y();
  f.M22 = bm.k2_o * k.th1.y() + bm.k2_d * k.th2.y();
  f.M31 = bm.k3_d * k.th1.z() + bm.k3_o * k.th2.z();
  f.M32 = bm.k3_o * k.th1.z() + bm.k3_d * k.th2.z();
  return f;
}

NaturalForces deformation_rates(const BeamKinematics& k, const Vec3& v1, const Vec3& w1, const Vec3& v2,
                                const Vec3& w2) {
  const Vec3 e1 = k.E.col(0), e2 = k.E.col(1), e3 = k.E.col(2);
  const Vec3 dv = v2 - v1;
  // Chord angular velocity about e2 is -(e3.dv)/l, about e3 it is (e2.dv)/l.
  const double c2 = -e3.dot(dv) / k.l;
  const double c3 = e2.dot(dv) / k.l;
  NaturalForces r;
  r.N = e1.dot(dv);
  r.T = e1.dot(w2 - w1);
  r.M21 = e2.dot(w1) - c2;
  r.M22 = e2.dot(w2) - c2;
  r.M31 = e3.dot(w1) - c3;
  r.M32 = e3.dot(w2) - c3;
  return r;
}

NaturalForces damping_forces(const Beam& bm, const NaturalForces& r) {
  NaturalForces f;
  f.N = bm.beta[0] * bm.k_ax * r.N;
  f.T = bm.beta[1] * bm.k_t * r.T;
  f.M21 = bm.beta[2] * (bm.k2_d * r.M21 + bm.k2_o * r.M22);
  f.M22 = bm.beta[2] * (bm.k2_o * r.M21 + bm.k2_d * r.M22);
  f.M31 = bm.beta[3] * (bm.k3_d * r.M31 + bm.k3_o * r.M32);
  f.M32 = bm.beta[3] * (bm.k3_o * r.M31 + bm.k3_d * r.M32);
  return f;
}

double strain_energy(const Beam& bm, const BeamKinematics& k) {
  const double phi = k.th2.x() - k.th1.x();
  const double a2 = k.th1.y(), b2 = k.th2.y(), a3 = k.th1.z(), b3 = k.th2.z();
  return 0.5 * (bm.k_ax * k.u * k.u + bm.k_t * phi * phi + bm.k2_d * (a2 * a2 + b2 * b2) +
                2.0 * bm.k2_o * a2 * b2 + bm.k3_d * (a3 * a3 + b3 * b3) + 2.0 * bm.k3_o * a3 * b3);
}

EndLoads end_loads(const BeamKinematics& k, const NaturalForces& f) {
  const Vec3 e1 = k.E.col(0), e2 = k.E.col(1), e3 = k.E.col(2);
  const double il = 1.0 / k.l;
  EndLoads out;
  // End shears balance the end moments over the current chord, so the loads are exactly equilibrated.
  out.f1 = f.N * e1 - ((f.M31 + f.M32) * il) * e2 + ((f.M21 + f.M22) * il) * e3;
  out.f2 = -out.f1;
  out.m1 = f.T * e1 - f.M21 * e2 - f.M31 * e3;
  out.m2 = -f.T * e1 - f.M22 * e2 - f.M32 * e3;
  return out;
}

EndLoads elastic_end_loads(const Beam& bm, const Vec3& x1, const Quat& q1, const Vec3& x2, const Quat& q2) {
  const BeamKinematics k = beam_kinematics(bm, x1, q1, x2, q2);
  return end_loads(k, elastic_forces(bm, k));
}

std::array<EndStress, 2> end_stresses(const Beam& bm, const NaturalForces& f, double l, bool with_torsion) {
  const BeamSection& s = bm.sec;
  const double V2 = (f.M31 + f.M32) / l, V3 = (f.M21 + f.M22) / l;
  double tau = std::sqrt(V2 * V2 + V3 * V3) / s.A;
  if (with_torsion) tau += std::abs(f.T) / s.WT;
  const double n = f.N / s.A;
  return {EndStress{n + std::abs(f.M21) / s.W2 + std::abs(f.M31) / s.W3, tau},
          EndStress{n + std::abs(f.M22) / s.W2 + std::abs(f.M32) / s.W3, tau}};
}

Eigen::Matrix<double, 12, 12> local_stiffness(const Beam& bm) {
  Eigen::Matrix<double, 12, 12> K = Eigen::Matrix<double, 12, 12>::Zero();
  const double L = bm.L0;
  auto put2 = [&](int a, int b, double k) {
    K(a, a) += k;
    K(b, b) += k;
    K(a, b) -= k;
    K(b, a) -= k;
  };
  put2(0, 6, bm.k_ax);
  put2(3, 9, bm.k_t);
  // Bending pattern: s = +1 about e3 (v = u_2, theta_3), s = -1 about e2 (w = u_3, theta_2).
  auto bend = [&](int v1, int t1, int v2, int t2, double EI, double phi, double s) {
    const double k = EI / (L * L * L * (1.0 + phi));
    const int idx[4] = {v1, t1, v2, t2};
    const double m[4][4] = {{12, s * 6 * L, -12, s * 6 * L},
                            {s * 6 * L, (4 + phi) * L * L, -s * 6 * L, (2 - phi) * L * L},
                            {-12, -s * 6 * L, 12, -s * 6 * L},
                            {s * 6 * L, (2 - phi) * L * L, -s * 6 * L, (4 + phi) * L * L}};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) K(idx[r], idx[c]) += k * m[r][c];
  };
  bend(1, 5, 7, 11, bm.E * bm.sec.I3, bm.phi3, 1.0);
  bend(2, 4, 8, 10, bm.E * bm.sec.I2, bm.phi2, -1.0);
  return K;
}

double damped_step_limit(double omega, double zeta) {
  if (!(omega > 0.0)) return std::numeric_limits<double>::infinity();
  // (2/omega)(sqrt(1+zeta^2) - zeta), written without cancellation for large zeta.
  return 2.0 / (omega * (std::sqrt(1.0 + zeta * zeta) + zeta));
}

std::array<BeamMode, 4> beam_modes(const Beam& bm, const ParticleState& s) {
  const BeamKinematics k = beam_kinematics(bm, s.x[bm.i], s.q[bm.i], node2_position(bm, s.x[bm.j]), s.q[bm.j]);
  const int id[2] = {bm.i, bm.j};
  double im[2], ii[3][2];  // inverse mass; inverse inertia about e1, e2, e3
  for (int a = 0; a < 2; ++a) {
    const int p = id[a];
    const bool free = s.is_free(p);
    im[a] = free ? 1.0 / s.mass[p] : 0.0;
    const Mat3 R = s.q[p].toRotationMatrix();
    const Mat3 Iw = R * s.inertia[p].asDiagonal() * R.transpose();
    for (int d = 0; d < 3; ++d) {
      const Vec3 e = k.E.col(d);
      ii[d][a] = free ? 1.0 / e.dot(Iw * e) : 0.0;
    }
  }
  std::array<BeamMode, 4> modes;
  modes[0].omega = std::sqrt(bm.k_ax * (im[0] + im[1]));
  modes[1].omega = std::sqrt(bm.k_t * (ii[0][0] + ii[0][1]));
  const double L = bm.L0;
  auto bend = [&](double EI, double phi, int axis) {
    const double kk = EI / (L * L * L * (1.0 + phi));
    Eigen::Matrix4d K;
    K << 12, 6 * L, -12, 6 * L, 6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L, -12, -6 * L, 12, -6 * L, 6 * L,
        (2 - phi) * L * L, -6 * L, (4 + phi) * L * L;
    K *= kk;
    const Eigen::Vector4d sq(std::sqrt(im[0]), std::sqrt(ii[axis][0]), std::sqrt(im[1]), std::sqrt(ii[axis][1]));
    const Eigen::Matrix4d A = sq.asDiagonal() * K * sq.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(A, Eigen::EigenvaluesOnly);
    return std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
  };
  modes[2].omega = bend(bm.E * bm.sec.I2, bm.phi2, 1);
  modes[3].omega = bend(bm.E * bm.sec.I3, bm.phi3, 2);
  for (int g = 0; g < 4; ++g) modes[g].zeta = 0.5 * bm.beta[g] * modes[g].omega;
  return modes;
}

}  // namespace ridgedem::bonds
