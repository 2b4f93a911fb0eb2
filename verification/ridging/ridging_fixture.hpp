// verification/ridging/ridging_fixture.hpp — a small lab-scale ridging scene shared by the ridging tests.
// Set S1 material (paper Table 1: h = 0.095 m, E = 27 MPa, sigma_f = 10 kPa) and Table 2 (rho_i 930, rho_w 1000,
// zeta 0.75, nu 0.3, tau_f = sigma_f, mean cell size 1.5 h, sigma_p 40 kPa, mu 0.6, C_d 1), on a floe of 1 m × 2 m so
// that the run takes seconds. Fracture energy: MODEL.md §3.5 option B (w_c = u_0 in the linear law) dissipates in
// total sigma_f^2 d/(2E) + sigma_f u_0/2 = sigma_f^2 d / E per unit area (d = mean beam length); bonds/ takes G_f as
// the TOTAL dissipated energy per unit area, so that is the value given here.
#pragma once
#include <memory>
#include <optional>

#include "integrate/simulation.hpp"
#include "scene/ridge_probe.hpp"
#include "scene/ridging_setup.hpp"

namespace ridgedem::verify {

inline scene::RidgingParams small_ridging_params(double v = 0.2) {
  scene::RidgingParams p;
  p.h = 0.095;
  p.floe_length = 2.0;
  p.floe_width = 1.0;
  p.cell_size = 1.5 * p.h;
  p.seed = 1;
  p.front_amplitude = 0.5 * p.cell_size;
  p.front_correlation = 3.0 * p.cell_size;
  p.ice_density = 930.0;
  p.material.E = 27e6;
  p.material.nu = 0.3;
  p.material.sigma_f = 10e3;
  p.material.tau_f = 10e3;
  p.material.G_f = p.material.sigma_f * p.material.sigma_f * p.cell_size / p.material.E;
  p.beam_options.damping_params = {{"zeta", 0.75}};
  p.velocity = v;
  p.pusher_strip = p.cell_size;
  p.rigid_thickness = 4.0 * p.h;
  p.rigid_length = 1.5;
  p.rigid_slope_deg = 30.0;
  p.initial_gap = 0.3 * p.cell_size;
  p.side_floes = true;
  p.side_gap = 0.01;
  p.side_width = 2.0 * p.cell_size;
  p.water_density = 1000.0;
  p.water_level = 0.0;
  p.contact.law = "volume_potential";
  p.contact.damping_ratio = 0.3;
  p.contact.plastic_limit = 40e3;
  p.contact.friction = 0.6;
  p.contact.tangential_ratio = 0.5;
  return p;
}

/// The far-field scene of test_far_field and test_thread_blocks: the small floe lengthened to 6 m × 2 m with the
/// kinematic far field (far_field_distance "auto": 5 l_c = 3.41 m).
inline scene::RidgingParams far_field_ridging_params() {
  auto p = small_ridging_params(0.2);
  p.floe_length = 6.0;
  p.floe_width = 2.0;
  p.far_field_kinematic = true;
  return p;
}

inline integrate::System empty_system(double g = 9.81, double rho_w = 1000.0, double cd = 1.0) {
  integrate::System sys;
  sys.environment.gravity = Vec3(0, 0, -g);
  sys.environment.water.enabled = true;
  sys.environment.water.rho_w = rho_w;
  sys.environment.water.level = 0.0;
  sys.environment.water.drag_coefficient = cd;
  return sys;
}

/// A ridging scene built into `sys` and wrapped in a Simulation with dt = dt_safety × the stable-step estimate,
/// the drag mask hooked to the coupling, and a probe. Heap-held because the probe refers to the scene.
struct RidgingRun {
  scene::RidgingScene rs;
  std::optional<integrate::Simulation> sim;
  std::optional<scene::RidgeProbe> probe;
};

inline std::unique_ptr<RidgingRun> start_ridging(const scene::RidgingParams& p, double dt_safety,
                                                 integrate::System sys = empty_system()) {
  auto run = std::make_unique<RidgingRun>();
  run->rs = scene::build_ridging(p, sys);
  integrate::SimulationParams sp;
  sp.dt_auto = true;
  sp.dt_safety = dt_safety;
  run->sim.emplace(std::move(sys), sp);
  run->rs.coupling->set_exposed_faces(&run->sim->system().exposed_faces);
  run->probe.emplace(run->rs);
  return run;
}

}  // namespace ridgedem::verify
