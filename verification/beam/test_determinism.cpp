// Rung `beam` — determinism and energy bookkeeping of BeamSet.
//
// Claims: (1) the per-beam-then-gather design gives bit-identical particle loads with 1 and 2 OpenMP threads
// (style.md: no floating-point atomics; a lattice above the parallel threshold of 512 beams is used), and the
// gathered loads equal a serial sum of the per-beam loads in ascending beam order; (2) in a free, damped
// vibration of a bonded pair, the ledger closes: kinetic + beam_elastic + beam_damping stays equal to the initial
// energy up to the time-discretisation error of the leapfrog, second order in dt (BeamSet books the damping work
// of the force applied at step m with the mean of the rates before and after it, and the kinetic energy here is
// the mean of the two half-step values): observed order 2 (band +-0.2) and a 5e-4 ceiling at dt = dt_c/40 (measured 2.5e-4).
#include <catch2/catch.hpp>

#include <omp.h>

#include "beam_fixtures.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
ParticleState lattice(int nx, int ny, std::vector<bonds::Beam>& beams) {
  ParticleState s;
  const double d = 0.15, h = 0.1, m = 900 * d * d * h;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.add(Vec3(i * d, j * d, 0), Quat::Identity(), m, box_inertia(m, d, d, h), 0, Motion::free);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < 2; ++k) {
        const int i2 = i + (k == 0), j2 = j + (k == 1);
        if (i2 >= nx || j2 >= ny) continue;
        bonds::BondFace f;
        f.i = j * nx + i;
        f.j = j2 * nx + i2;
        f.b = d;
        f.area = d * h;
        f.centroid = 0.5 * (s.x[f.i] + s.x[f.j]);
        beams.push_back(bonds::make_beam(f, s, test_material()));
      }
  Rng rng(5);
  for (std::size_t p = 0; p < s.size(); ++p) {
    s.x[p] += 1e-4 * d * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    s.q[p] = rotation_vector(1e-4 * random_unit(rng));
    s.v[p] = 1e-2 * random_unit(rng);
    s.omega[p] = 1e-1 * random_unit(rng);
  }
  return s;
}
}  // namespace

TEST_CASE("one thread and two threads give bit-identical loads", "[beam][determinism]") {
  std::vector<bonds::Beam> beams;
  ParticleState s = lattice(30, 30, beams);
  REQUIRE(beams.size() > 1000);
  bonds::BeamSet set1(beams, s), set2(beams, s);
  ParticleState a = s, b = s;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  beam_loads(set1, a);
  omp_set_num_threads(2);
  beam_loads(set2, b);
  omp_set_num_threads(saved);
  bool identical = true;
  for (std::size_t p = 0; p < s.size(); ++p)
    identical = identical && a.force[p] == b.force[p] && a.torque[p] == b.torque[p];
  CHECK(identical);
  // Gather = serial sum in ascending beam order.
  std::vector<Vec3> f(s.size(), Vec3::Zero()), m(s.size(), Vec3::Zero());
  for (std::size_t k = 0; k < set1.size(); ++k) {
    const auto& L = set1.loads(k);
    f[set1.beam(k).i] += L.f1;
    m[set1.beam(k).i] += L.m1;
    f[set1.beam(k).j] += L.f2;
    m[set1.beam(k).j] += L.m2;
  }
  bool same = true;
  for (std::size_t p = 0; p < s.size(); ++p) same = same && f[p] == a.force[p] && m[p] == a.torque[p];
  CHECK(same);
}

namespace {
/// Free damped vibration of a pair for time T; returns |E(T) - E(0)| / E(0) with E = KE + elastic + damping.
double ledger_error(double dt_frac) {
  Chain c = straight_chain(1, 0.15, 0.12, 0.1, test_material(), 900, false);
  bonds::BeamSet set(c.beams, c.s);
  const StabilityHint hint = set.stability(c.s);
  const double dtc = bonds::damped_step_limit(hint.omega, hint.zeta);
  const double dt = dt_frac * dtc, T = 200 * dtc;
  ParticleState s = c.s;
  // Initial deformation (stretch + bend) and velocities; v is the half-step velocity v^{-1/2}.
  s.x[1] += Vec3(2e-6, 1e-6, -1.5e-6);
  s.q[1] = rotation_vector(Vec3(1e-5, -2e-5, 1e-5)) * s.q[1];
  s.v[0] = Vec3(1e-3, 0, 2e-4);
  s.omega[1] = Vec3(0, 1e-2, 0);
  auto kinetic = [&](const ParticleState& st) {
    double e = 0;
    for (int a = 0; a < 2; ++a) {
      const Mat3 R = st.q[a].toRotationMatrix();
      const Vec3 wb = R.transpose() * st.omega[a];
      e += 0.5 * st.mass[a] * st.v[a].squaredNorm() + 0.5 * wb.dot(st.inertia[a].cwiseProduct(wb));
    }
    return e;
  };
  ForceContext ctx;
  ctx.dt = dt;
  double E0 = 0, E = 0, ke_prev = kinetic(s);
  const int steps = static_cast<int>(T / dt);
  for (int n = 0; n <= steps; ++n) {
    for (int a = 0; a < 2; ++a) {
      s.force[a].setZero();
      s.torque[a].setZero();
    }
    set.accumulate(ctx, s);
    EnergyLedger L;
    set.add_to_ledger(L);
    ParticleState next = s;
    for (int a = 0; a < 2; ++a) {
      next.v[a] += dt * s.force[a] / s.mass[a];
      const Mat3 R = s.q[a].toRotationMatrix();
      next.omega[a] += dt * (R * s.inertia[a].cwiseInverse().asDiagonal() * R.transpose() * s.torque[a]);
    }
    // Kinetic energy at the integer step: mean of the two half-step values.
    const double ke = 0.5 * (ke_prev + kinetic(next));
    const double e = ke + L.beam_elastic + L.beam_damping;
    if (n == 0) E0 = e;
    E = e;
    for (int a = 0; a < 2; ++a) {
      next.x[a] += dt * next.v[a];
      next.q[a] = (rotation_vector(dt * next.omega[a]) * next.q[a]).normalized();
    }
    ke_prev = kinetic(next);
    s = next;
  }
  return std::abs(E - E0) / E0;
}
}  // namespace

TEST_CASE("energy ledger closes in a damped free vibration", "[beam][energy]") {
  const double e1 = ledger_error(1.0 / 40), e2 = ledger_error(1.0 / 80), e3 = ledger_error(1.0 / 160);
  INFO("ledger errors " << e1 << " " << e2 << " " << e3);
  CHECK(e1 < 5e-4);
  CHECK(observed_order(e1, e2) == Approx(2.0).margin(0.2));
  CHECK(observed_order(e2, e3) == Approx(2.0).margin(0.2));
}
