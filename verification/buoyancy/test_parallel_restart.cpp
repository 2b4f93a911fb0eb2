// Rung `buoyancy` — determinism and exact restart of the hydro terms inside the integrator.
//
// Claims (oracles, no physics reference needed):
//  1. 400 randomly posed floating/submerged/dry boxes and prisms with buoyancy and drag, stepped with 1 and with
//     2 OpenMP threads, give bit-identical states (each particle's hydro force is computed by one thread and
//     the ledger sums run serially in index order). 400 > the serial-cutoff, so the parallel loops do run.
//  2. A run restarted from a checkpoint (state arrays + SimulationCheckpoint, which carries the drag history)
//     continues bit for bit, including the drag dissipation in the ledger; the ForceTerm blob interface
//     (save_history / restore_history) round-trips the drag history exactly.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "core/rng.hpp"
#include "geometry/mass_properties.hpp"
#include "integrate/simulation.hpp"

using namespace ridgedem;
using namespace ridgedem::integrate;

namespace {

System scene(int n) {
  System sys;
  sys.environment.water.enabled = true;
  Rng rng(42);
  for (int i = 0; i < n; ++i) {
    const auto shape = geometry::ConvexPolyhedron::box(
        Vec3(rng.uniform(0.2, 0.6), rng.uniform(0.2, 0.6), rng.uniform(0.1, 0.3)));
    const auto pf = geometry::principal_form(shape);
    const int id = sys.add_shape(pf.body);
    const double rho = 930.0;
    const Quat q = Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    sys.state.add(Vec3(3.0 * (i % 20), 3.0 * (i / 20), rng.uniform(-0.6, 0.6)), q, rho * pf.mass.volume,
                  rho * pf.mass.principal_moments, id, Motion::free);
    sys.state.v[i] = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    sys.state.omega[i] = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  return sys;
}

void require_equal(const ParticleState& a, const ParticleState& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a.x[i] == b.x[i]);
    REQUIRE(a.q[i].coeffs() == b.q[i].coeffs());
    REQUIRE(a.v[i] == b.v[i]);
    REQUIRE(a.omega[i] == b.omega[i]);
    REQUIRE(a.force[i] == b.force[i]);
    REQUIRE(a.torque[i] == b.torque[i]);
  }
}

}  // namespace

TEST_CASE("hydro + integrator are bit-identical for 1 and 2 threads", "[buoyancy][parallel]") {
  SimulationParams p;
  p.dt = 2e-3;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  Simulation one(scene(400), p);
  for (int k = 0; k < 60; ++k) one.step();
  omp_set_num_threads(2);
  Simulation two(scene(400), p);
  for (int k = 0; k < 60; ++k) two.step();
  omp_set_num_threads(saved);
  require_equal(one.system().state, two.system().state);
  REQUIRE(one.ledger().drag == two.ledger().drag);
  REQUIRE(one.ledger().buoyancy_potential == two.ledger().buoyancy_potential);
  REQUIRE(one.ledger().drag > 0.0);
}

TEST_CASE("restart with water continues bit for bit", "[buoyancy][restart]") {
  SimulationParams p;
  p.dt = 2e-3;
  Simulation ref(scene(30), p);
  for (int k = 0; k < 150; ++k) ref.step();
  const SimulationCheckpoint cp = ref.checkpoint();
  const ParticleState saved = ref.system().state;
  REQUIRE(cp.drag.has_previous);
  for (int k = 0; k < 200; ++k) ref.step();

  System sys = scene(30);
  sys.state = saved;
  Simulation again(std::move(sys), p, cp);
  for (int k = 0; k < 200; ++k) again.step();
  require_equal(ref.system().state, again.system().state);
  REQUIRE(ref.ledger().drag == again.ledger().drag);
  REQUIRE(ref.ledger().kinetic == again.ledger().kinetic);

  // The opaque-blob interface of ForceTerm round-trips the drag history.
  const auto blob = ref.drag()->save_history();
  geometry::PosedShapes shapes;
  hydro::Drag d(&shapes, hydro::WaterParams{}, nullptr);
  d.restore_history(blob);
  REQUIRE(d.history().dissipated == ref.drag()->history().dissipated);
  REQUIRE(d.history().force == ref.drag()->history().force);
  REQUIRE(d.save_history() == blob);
}
