// Rung `beam` (floe level) — a point-loaded floating tessellated sheet against the infinite plate on a Winkler
// foundation.
//
// Claim: a square floating sheet (48 m x 48 m, h = 1 m, dbar = 1.5 m, ~1180 cells, rho_i = 930, rho_w = 1000,
// gravity + buoyancy + drag from lib/hydro, beams with their default damping) loaded by a point force P at the
// centre cell comes to rest with the centre deflection of a thin elastic plate on an elastic foundation,
//   w0 = P / (8 sqrt(D k)),  k = rho_w g,  l = (D/k)^(1/4)   (Hertz 1884; Timoshenko & Woinowsky-Krieger 1959,
//   Theory of Plates and Shells §57), MODEL.md §11,
// with D = D_eff = kPlateRigidityRatio x E h^3/(12(1 - nu^2)) the lattice's measured plate rigidity
// (test_floe_moduli, floe_reference.hpp). E is chosen so that l = 4 dbar = 6 m; the half-width 24 m = 4 l
// (the infinite-plate field there is ~3 % of w0 and the free-edge correction at the centre is ~e^{-4/sqrt2}
// times that, < 0.2 %), and w0 = 1 cm << freeboard 7 cm (buoyancy linear: no cell dries or floods).
// Static equilibrium is reached by a damped dynamic run: a test-only mass-proportional damper
// F = -c m v, M = -c J omega with c = 2 omega_heave (omega_heave = sqrt(rho_w g / (rho_i h)): every mode of the
// floating sheet has omega >= omega_heave, so all decay at least like e^{-omega_heave t}) — velocity-dependent
// only, so it does not change the equilibrium; the run stops after 3 s (~10 / omega_heave) and the rest
// state is confirmed by the change of w over the last 0.5 s (measured 3e-5 relative).
// Measured: w0 / w_ref = 1.0512, 1.0518 (seeds 7, 8): the lattice sheet is ~5 % more flexible under a point
// load than the continuum plate with the strip-measured D_eff (of which ~0.5 % is the bulk-vs-strip difference
// of D_eff, the rest the local flexibility of the loaded cell's beams).
// Tolerance: the lattice is a discrete plate with l / dbar = 4: the load acts on one rigid cell (radius ~0.5 dbar,
// for which the distributed-load centre deflection is lower by ~(2/pi)(c/l)^2 |ln(c/2l)| ~ 3 %), the foundation
// is lumped per cell and D_eff carries its ~1 % width dependence (test_floe_moduli); the expected departure is
// O((dbar/l)^2) ~ 5 %. The band (see kBand) is set from that; a wrong D (e.g. the nominal D instead of D_eff,
// -10 % in w) or a missing rotational coupling would leave it. Since the run is deterministic per seed, a second
// band kRegression = +-1 % around the measured 1.0515 guards the value itself (a 2 % change of the lattice's D;
// the seed scatter of D_eff, 0.35 %, moves w by 0.2 %, and the two seeds differ by 0.06 %).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "floe/floe_fixtures.hpp"
#include "floe/floe_reference.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::verify::floe;

namespace {

constexpr double kBand = 0.08;        // lattice vs continuum (see header)
constexpr double kMeasured = 1.0515;  // w0 / w_ref measured (seeds 7, 8: 1.0512, 1.0518)
constexpr double kRegression = 0.01;  // deterministic per seed; 3 x the D_eff seed scatter in w (see header)

/// Mass-proportional damper on all free particles (test only); books its dissipation as `drag`.
class MassDamper final : public ForceTerm {
 public:
  explicit MassDamper(double c) : c_(c) {}
  std::string name() const override { return "mass damper"; }
  void accumulate(const ForceContext& ctx, ParticleState& s) override {
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.is_free(i)) continue;
      const Mat3 R = s.q[i].toRotationMatrix();
      const Vec3 f = -c_ * s.mass[i] * s.v[i];
      const Vec3 m = -c_ * (R * s.inertia[i].asDiagonal() * R.transpose() * s.omega[i]);
      s.force[i] += f;
      s.torque[i] += m;
      diss_ -= ctx.dt * (f.dot(s.v[i]) + m.dot(s.omega[i]));
    }
  }
  void add_to_ledger(EnergyLedger& e) const override { e.drag += diss_; }

 private:
  double c_;
  double diss_ = 0.0;
};

/// Constant force on one particle; books its work as work_in.
class PointLoad final : public ForceTerm {
 public:
  PointLoad(std::int32_t id, const Vec3& f, const Vec3& x0) : id_(id), f_(f), x0_(x0) {}
  std::string name() const override { return "point load"; }
  void accumulate(const ForceContext&, ParticleState& s) override {
    s.force[id_] += f_;
    x_ = s.x[id_];
  }
  void add_to_ledger(EnergyLedger& e) const override { e.work_in += f_.dot(x_ - x0_); }

 private:
  std::int32_t id_;
  Vec3 f_, x0_, x_ = Vec3::Zero();
};

}  // namespace

TEST_CASE("floating sheet under a point load: Winkler plate deflection P/(8 sqrt(D k))", "[beam][floe]") {
  const double h = 1.0, dbar = 1.5, rho_i = 930.0, rho_w = 1000.0, g = 9.81, nu = 0.3;
  const double k = rho_w * g;
  const double l = 4.0 * dbar;
  const double D = k * std::pow(l, 4);                        // wanted D_eff
  const double E = D / kPlateRigidityRatio * 12.0 * (1.0 - nu * nu) / (h * h * h);
  const double half = 4.0 * l;
  bonds::BeamMaterial mat;
  mat.E = E;
  mat.nu = nu;
  for (std::uint64_t seed : {7, 8}) {
  Patch p = make_patch(2 * half, 2 * half, h, dbar, seed, mat, -rho_i / rho_w * h, rho_i);
  integrate::System sys = std::move(p.sys);
  sys.environment.gravity = Vec3(0, 0, -g);
  sys.environment.water.enabled = true;
  sys.environment.water.rho_w = rho_w;
  const double w_ref_target = 0.01;
  const double P = w_ref_target * 8.0 * std::sqrt(D * k);
  const std::int32_t c = p.centre;
  const double z0 = sys.state.x[c].z();
  sys.terms.push_back(std::make_unique<bonds::BeamSet>(p.floe.beams, sys.state, bonds::BeamSetOptions{}));
  const double omega_heave = std::sqrt(rho_w * g / (rho_i * h));
  sys.terms.push_back(std::make_unique<MassDamper>(2.0 * omega_heave));
  sys.terms.push_back(std::make_unique<PointLoad>(c, Vec3(0, 0, -P), sys.state.x[c]));
  const std::size_t n = sys.state.size();

  integrate::SimulationParams sp;
  sp.dt_auto = true;
  sp.dt_safety = 0.35;  // the estimate is not a lattice bound (test_floe_stable_step): keep a margin
  integrate::Simulation sim(std::move(sys), sp);
  sim.run_until(2.5);
  const double w_a = z0 - sim.system().state.x[c].z();
  sim.run_until(3.0);
  const double w = z0 - sim.system().state.x[c].z();
  const double w_ref = P / (8.0 * std::sqrt(D * k));
  double zmin = 1e9, zmax = -1e9;
  for (std::size_t i = 0; i < n; ++i) {
    zmin = std::min(zmin, sim.system().state.x[i].z());
    zmax = std::max(zmax, sim.system().state.x[i].z());
  }
  std::printf("seed %llu: %zu cells, dt %.3e s, %lld steps: w0 = %.5e m (2.5 s: %.5e), reference %.5e m, ratio %.4f; "
              "l = %.2f m, half-width/l = %.1f, centroid z range [%.4f, %.4f]\n",
              static_cast<unsigned long long>(seed), n, sim.dt(), static_cast<long long>(sim.step_index()), w, w_a,
              w_ref, w / w_ref, l, half / l, zmin,
              zmax);
  CHECK(std::abs(w - w_a) < 2e-3 * w);       // at rest
  CHECK(w < 0.5 * 0.07 * h);                  // well below the freeboard
  CHECK(std::abs(w / w_ref - 1.0) < kBand);
  CHECK(std::abs(w / w_ref - kMeasured) < kRegression);
  }
}
