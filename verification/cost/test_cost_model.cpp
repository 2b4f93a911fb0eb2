// Rung `cost` — the wall-time model of `ridgedem info` (run/cost_model.hpp) against its formula by hand:
//   wall = setup + 1e-6 Σ_steps (s + a N_intact + b N_rubble + c N_contacts + d N_kinematic [+ e (N_intact + N_rubble)])
//          + estimates,
// e only for a run with mid-step damping, s once a step (not per particle) and only for a scene whose loops run in
// parallel (at least kParallelMinParticles bodies; cases/demo's 215 bodies run them serially and were over-predicted
// by 32 % with s). Reference: the same arithmetic written out here on round numbers; tolerance 1e-12 relative (a
// handful of additions of exactly representable products). Fails if s is booked per particle, left out, or booked
// for a serial scene, or e applied to a lagged run or to kinematic bodies.
#include <catch2/catch.hpp>

#include "core/particle_owners.hpp"
#include "run/cost_model.hpp"

using namespace ridgedem;

TEST_CASE("the wall-time model adds s once a step and e only with mid-step damping", "[cost]") {
  io::CostCalibration c;
  c.intact_us = 0.5;
  c.rubble_us = 0.25;
  c.contact_us = 0.125;
  c.kinematic_us = 0.0625;
  c.midpoint_us = 0.375;
  c.step_us = 64.0;
  run::ParticleSteps ps;
  ps.steps = 1000.0;
  ps.total = {2.0e6, 1.0e6, 4.0e6, 8.0e6};  // intact, rubble, contacts, kinematic particle-steps over the run
  ps.now = {2000.0, 1000.0, 4000.0, 8000.0};
  const double setup = 1.5;
  const double kinds_us = 0.5 * 2.0e6 + 0.25 * 1.0e6 + 0.125 * 4.0e6 + 0.0625 * 8.0e6;
  const std::size_t bodies = 15000;  // the scene's particles (intact + rubble + kinematic bodies at the start)
  const run::WallTime lagged = run::predict_wall_time(ps, c, 1e-3, setup, 0.0, 0.0, bodies, false);
  CHECK(lagged.steps_s == Approx(1e-6 * (64.0 * 1000.0 + kinds_us)).epsilon(1e-12));
  CHECK(lagged.total_s == Approx(setup + lagged.steps_s).epsilon(1e-12));
  const run::WallTime mid = run::predict_wall_time(ps, c, 1e-3, setup, 0.0, 0.0, bodies, true);
  CHECK(mid.steps_s - lagged.steps_s == Approx(1e-6 * 0.375 * (2.0e6 + 1.0e6)).epsilon(1e-12));
}

TEST_CASE("the per-step constant s is booked only where the step's loops run in parallel", "[cost]") {
  io::CostCalibration c;
  c.intact_us = 0.5;
  c.step_us = 64.0;
  run::ParticleSteps ps;
  ps.steps = 1000.0;
  ps.total = {2.0e5, 0.0, 0.0, 0.0};
  ps.now = {200.0, 0.0, 0.0, 0.0};
  const std::size_t at = kParallelMinParticles;
  const run::WallTime serial = run::predict_wall_time(ps, c, 1e-3, 0.0, 0.0, 0.0, at - 1, false);
  const run::WallTime parallel = run::predict_wall_time(ps, c, 1e-3, 0.0, 0.0, 0.0, at, false);
  CHECK(serial.steps_s == Approx(1e-6 * 0.5 * 2.0e5).epsilon(1e-12));
  CHECK(parallel.steps_s - serial.steps_s == Approx(1e-6 * 64.0 * 1000.0).epsilon(1e-12));
}
