// `ridgedem info` — build and environment facts; with a case file the resolved case, derived quantities
// (masses, drafts, stable step) and the expected cost.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "cli/args.hpp"
#include "core/build_info.hpp"
#include "io/case_reader.hpp"
#include "io/dependency_versions.hpp"
#include "scene/scene_builder.hpp"

namespace ridgedem::cli {
namespace {

void print_build() {
  std::cout << "ridgedem " << build_info::version() << "\n"
            << "commit      " << build_info::commit() << "\n"
            << "compiler    " << build_info::compiler() << "\n"
            << "build type  " << build_info::build_type() << "\n"
            << "eigen       " << build_info::eigen_version_major() << "." << build_info::eigen_version_minor() << "."
            << build_info::eigen_version_patch() << "\n";
  for (const auto& [name, version] : io::dependency_versions()) {
    std::string pad(name.size() < 12 ? 12 - name.size() : 1, ' ');
    std::cout << name << pad << version << "\n";
  }
  std::cout << "openmp      " << _OPENMP << ", max threads " << omp_get_max_threads() << "\n";
}

const char* motion_name(Motion m) {
  switch (m) {
    case Motion::free: return "free";
    case Motion::fixed: return "fixed";
    case Motion::kinematic: return "kinematic";
  }
  return "?";
}

void print_case(const std::string& path, const std::vector<std::string>& overrides) {
  const scene::CaseSpec spec = io::read_case_file(path, overrides);
  std::cout << "\n# ---- resolved case: " << path << "\n" << io::resolved_case_text(spec.values);

  scene::BuiltScene built = scene::build_scene(spec);
  std::cout << "\n# ---- derived\n";
  std::cout << std::setprecision(6);
  if (built.ridging) {
    const auto& rs = *built.ridging;
    const auto& p = rs.params;
    std::size_t kin = rs.pusher.size();
    std::cout << "ridging: " << rs.floe.size() << " ice particles (" << kin << " in the kinematic rear strip), "
              << rs.n_beams << " beams, " << rs.side.size() << " side floes, 1 rigid floe\n"
              << "  h = " << p.h << " m, cell size d = " << p.cell_size << " m (mean neighbour distance "
              << rs.tessellation.mean_neighbour_distance << " m, Lloyd " << rs.tessellation.lloyd_iterations
              << " iterations" << (rs.tessellation.converged ? "" : ", NOT converged") << ")\n"
              << "  rigid floe thickness " << p.rigid_thickness << " m, front edge at x = " << rs.rigid_front_x
              << " m (bottom corner at " << rs.rigid_bottom_front_x << " m)\n"
              << "  G_f = " << p.material.G_f << " J/m^2, tau_f = " << p.material.tau_f << " Pa, contact k_V = "
              << p.contact.k_v << " N/m^3, A_ref = " << p.contact.a_ref << " m^2\n";
    // Similarity numbers (paper Eq. 1) with l = h and rho = rho_i.
    const double g = spec.gravity.g;
    std::cout << "  Froude number Fr = v/sqrt(g h) = " << p.velocity / std::sqrt(g * p.h)
              << ", Cauchy number Ca = rho_i v^2 / E = " << p.ice_density * p.velocity * p.velocity / p.material.E
              << "\n  pushed distance at the end delta = v * duration = " << p.velocity * spec.run.duration << " m\n";
  }
  for (std::size_t f = 0; f < built.floes.size() && f < spec.floes.size(); ++f) {
    const auto& fi = built.floes[f];
    const auto& fs = spec.floes[f];
    const auto& t = fs.floe.tessellation;
    std::cout << fi.name << ": " << motion_name(fs.floe.motion) << ", " << fi.particles.size() << " cells, "
              << fi.n_beams << " beams, " << t.length << " x " << t.width << " m, thickness " << t.z_top - t.z_bottom
              << " m, cell size d = " << t.mean_size << " m (mean neighbour distance "
              << fi.tessellation.mean_neighbour_distance << " m, Lloyd " << fi.tessellation.lloyd_iterations
              << " iterations" << (fi.tessellation.converged ? "" : ", NOT converged") << ")\n"
              << "  E = " << fs.floe.material.E << " Pa, sigma_f = " << fs.floe.material.sigma_f
              << " Pa, tau_f = " << fs.floe.material.tau_f << " Pa, G_f = " << fs.floe.material.G_f << " J/m^2\n";
  }
  if (built.interactions.contact && !built.ridging) {
    const auto& cp = built.interactions.contact->params();
    std::cout << "contact: " << cp.law << ", k_V = " << cp.k_v << " N/m^3, A_ref = " << cp.a_ref
              << " m^2, skin = " << cp.skin << " m\n";
  }
  for (std::size_t i = 0; i < spec.bodies.size() && i < built.bodies.size(); ++i) {
    const auto& b = built.bodies[i];
    std::cout << b.name << ": " << motion_name(spec.bodies[i].motion) << ", volume " << b.volume << " m^3, mass "
              << b.mass << " kg, z from " << b.bottom << " to " << b.top << " m";
    if (spec.water.enabled)
      std::cout << ", draft rho_i/rho_w*h = " << b.draft_estimate << " m (equilibrium bottom at z = "
                << spec.water.level - b.draft_estimate << " m if floating upright)";
    std::cout << "\n";
  }
  integrate::Simulation sim(std::move(built.system), scene::simulation_params(spec));
  const auto& st = sim.stable_step();
  std::cout << "stable step estimate dt_crit = " << st.dt_crit << " s (limited by " << st.where << ")\n";
  std::cout << "time step dt = " << sim.dt() << " s" << (spec.run.dt ? "" : " (auto: dt_safety x dt_crit)") << "\n";
  const double steps = std::ceil(spec.run.duration / sim.dt() - 0.5);
  std::cout << "expected cost: " << static_cast<long long>(steps) << " steps for " << spec.run.duration << " s";
  // Measure a few steps (at most ~0.2 s wall) to extrapolate the wall time.
  const auto t0 = std::chrono::steady_clock::now();
  long long n = 0;
  double el = 0.0;
  while (n < 1000 && n < steps && el < 0.2) {
    sim.step();
    ++n;
    el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (n > 0 && el > 0)
    std::cout << ", about " << std::setprecision(3) << el / n * steps << " s wall with " << omp_get_max_threads()
              << " threads (from " << n << " measured steps)";
  std::cout << "\n";
  const auto samples = [&](double interval) {
    return interval > 0 ? static_cast<long long>(std::floor(spec.run.duration / interval)) + 1 : -1;
  };
  std::cout << "output: " << (spec.output.series_interval > 0 ? samples(spec.output.series_interval) : (long long)steps + 1)
            << " series rows, " << (spec.output.snapshot_interval > 0 ? samples(spec.output.snapshot_interval) : 2)
            << " snapshots\n";
}

int run_info(const std::vector<std::string>& argv) {
  Args args("info", argv, {}, {}, {"--set"});
  args.expect_positional(0, 1, "");
  print_build();
  if (!args.positional().empty()) print_case(args.positional()[0], args.values("--set"));
  return kExitOk;
}

CommandRegistrar reg{Command{"info", "show build facts; with a case: the resolved case and its cost",
                             "usage: ridgedem info [CASE.toml [--set section.key=value ...]]\n\n"
                             "Prints version, commit, compiler, dependency versions and OpenMP threads. With a\n"
                             "case file also the fully resolved case (every value explicit), masses and drafts of\n"
                             "the bodies, the stable time-step estimate, the step used and the expected cost.",
                             10, run_info}};

}  // namespace
}  // namespace ridgedem::cli
