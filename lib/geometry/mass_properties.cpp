// ridgedem/geometry/mass_properties.cpp — closed-form polyhedral mass properties.
#include "geometry/mass_properties.hpp"

#include <Eigen/Eigenvalues>

namespace ridgedem::geometry {

namespace {
// Accumulates volume, first moment and second-moment matrix ∫ r rᵀ dV of the tetrahedron (0, a, b, c),
// coordinates relative to the reference point. For a tetrahedron with vertices r_k (r_0 = 0):
//   V = det[a b c]/6,  ∫ r dV = V (a+b+c)/4,  ∫ r rᵀ dV = V/20 (Σ r_k r_kᵀ + s sᵀ), s = a+b+c.
void add_tet(const Vec3& a, const Vec3& b, const Vec3& c, double& vol, Vec3& m1, Mat3& m2) {
  const double v = a.dot(b.cross(c)) / 6.0;
  const Vec3 s = a + b + c;
  vol += v;
  m1 += v * s / 4.0;
  m2 += (v / 20.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
}
}  // namespace

MassProperties mass_properties(const ConvexPolyhedron& p) {
  const Vec3 ref = p.vertex_mean();
  double vol = 0.0;
  Vec3 m1 = Vec3::Zero();
  Mat3 m2 = Mat3::Zero();
  for (int f = 0; f < p.num_faces(); ++f) {
    const int n = p.face_size(f);
    const Vec3 a = p.vertex(p.face_vertex(f, 0)) - ref;
    for (int k = 1; k + 1 < n; ++k)
      add_tet(a, p.vertex(p.face_vertex(f, k)) - ref, p.vertex(p.face_vertex(f, k + 1)) - ref, vol, m1, m2);
  }
  MassProperties mp;
  mp.volume = vol;
  const Vec3 d = m1 / vol;  // centroid relative to ref
  mp.centroid = ref + d;
  const Mat3 C = m2 - vol * d * d.transpose();  // ∫ (r-c)(r-c)ᵀ dV
  mp.inertia = C.trace() * Mat3::Identity() - C;
  Eigen::SelfAdjointEigenSolver<Mat3> es(mp.inertia);
  mp.principal_moments = es.eigenvalues();
  mp.principal_axes = es.eigenvectors();
  if (mp.principal_axes.determinant() < 0.0) mp.principal_axes.col(2) *= -1.0;
  return mp;
}

double volume(const ConvexPolyhedron& p) {
  const Vec3 ref = p.vertex_mean();
  double vol = 0.0;
  for (int f = 0; f < p.num_faces(); ++f) {
    const int n = p.face_size(f);
    const Vec3 a = p.vertex(p.face_vertex(f, 0)) - ref;
    for (int k = 1; k + 1 < n; ++k)
      vol += a.dot((p.vertex(p.face_vertex(f, k)) - ref).cross(p.vertex(p.face_vertex(f, k + 1)) - ref));
  }
  return vol / 6.0;
}

PrincipalForm principal_form(const ConvexPolyhedron& world_shape) {
  const MassProperties mp = mass_properties(world_shape);
  PrincipalForm pf;
  pf.pose.x = mp.centroid;
  pf.pose.q = Quat(mp.principal_axes).normalized();
  const Pose inverse{-(pf.pose.q.conjugate() * mp.centroid), pf.pose.q.conjugate()};
  pf.body = world_shape.transformed(inverse);
  pf.mass = mass_properties(pf.body);
  return pf;
}

}  // namespace ridgedem::geometry
