// `ridgedem info` — build and environment facts; with a case file the resolved case (with each value's origin),
// derived quantities (masses, drafts, stable step from build_scene) and the expected cost (particle-steps by kind
// and the per-kind cost model, run/cost_model.hpp); --json prints the case's numbers as one JSON object.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "cli/args.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/cost_calibration_file.hpp"
#include "io/dependency_versions.hpp"
#include "run/cost_calibration.hpp"
#include "run/cost_model.hpp"
#include "run/kind_counts.hpp"
#include "run/particle_steps.hpp"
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

/// A count that may exceed any integer type (run.duration = 1e300): exact below 2^53, else in scientific form.
std::string count_text(double n) {
  std::ostringstream o;
  if (n < 9007199254740992.0) o << static_cast<long long>(n);
  else o << std::setprecision(3) << std::scientific << n;
  return o.str();
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) { o += ' '; continue; }
    o += c;
  }
  return o + "\"";
}

std::string json_number(double x) { return std::isfinite(x) ? scene::format_number(x) : "null"; }

/// "fidelity": the preset in force, "fidelity_changes": [{key, value, was, was_from, reason}], "fidelity_kept":
/// the preset's keys --set gave (values as TOML text).
std::string json_fidelity(const scene::FidelityResolution& f) {
  std::string o = "\"fidelity\": " + json_string(f.name) + ", \"fidelity_changes\": [";
  for (std::size_t i = 0; i < f.changes.size(); ++i) {
    const auto& c = f.changes[i];
    o += std::string(i ? ", " : "") + "{\"key\": " + json_string(c.path) +
         ", \"value\": " + json_string(scene::format_value(c.value)) +
         ", \"was\": " + json_string(scene::format_value(c.was)) +
         ", \"was_from\": " + json_string(c.case_gave ? "case" : "default") +
         ", \"reason\": " + json_string(c.reason) + "}";
  }
  o += "], \"fidelity_kept\": [";
  for (std::size_t i = 0; i < f.kept.size(); ++i) o += std::string(i ? ", " : "") + json_string(f.kept[i]);
  return o + "]";
}

/// The preset in force and, per key it replaced, the value, what the case had and why.
void print_fidelity(const scene::CaseSpec& spec) {
  const auto& f = spec.fidelity;
  const scene::FidelityPreset* p = scene::fidelity_preset(f.name);
  std::cout << "\n# ---- fidelity\nrun.fidelity = \"" << f.name << "\"" << (p ? ": " + p->doc : "") << "\n";
  if (f.changes.empty() && f.kept.empty()) std::cout << "  (changed nothing in this case)\n";
  for (const auto& c : f.changes)
    std::cout << "  " << c.path << " = " << scene::format_value(c.value) << "  " << c.note(f.name) << ": " << c.reason
              << "\n";
  for (const auto& k : f.kept) std::cout << "  " << k << ": --set wins over run.fidelity = " << f.name << "\n";
}

/// Half a second per built-in scene: the three scenes with their warm-up and split take about 3-5 s.
constexpr double kInProcessSeconds = 0.5;

struct InfoOptions {
  std::string calibration;                   ///< --calibration FILE ("" = the default path)
  std::optional<double> far_field_distance;  ///< --far-field-distance D: assume a kinematic far field
};

/// Where the cost coefficients come from: the calibration file's entry for this machine, thread count and build
/// (commit), or an in-process calibration (built-in scenes, kInProcessSeconds each) stored there for the next call.
struct Coefficients {
  io::CostCalibration c;
  std::string source;  ///< "file" or "in-process"
  std::string path;    ///< the calibration file ("" if none)
  std::string note;    ///< e.g. why it could not be stored
};

Coefficients coefficients(const std::string& path_arg) {
  Coefficients k;
  k.path = path_arg.empty() ? io::default_cost_calibration_path() : path_arg;
  const int threads = omp_get_max_threads();
  std::string stale;
  if (auto c = io::find_cost_calibration(k.path, io::machine_name(), threads)) {
    // A calibration of another build says little about this one (the costs per step change with the code: a
    // session's thread fixes halved the 2-thread step), so it is redone and replaced.
    if (c->commit == build_info::commit()) {
      k.c = *c;
      k.source = "file";
      return k;
    }
    stale = "the stored one was of commit " + c->commit + "; ";
  }
  const run::Calibration cal = run::calibrate_cost(kInProcessSeconds);
  k.c = cal.coefficients;
  k.source = "in-process";
  if (cal.loaded()) {
    // A loaded machine's timings would stand for this build until the next commit: used once, not kept.
    std::ostringstream o;
    o << stale << "not stored: other processes used " << std::setprecision(2) << 100.0 * cal.others_share
      << " % of the machine's CPU time meanwhile (`ridgedem bench --calibrate` with the cores free)";
    k.note = o.str();
    return k;
  }
  try {
    io::store_cost_calibration(k.path, k.c);
    k.note = stale + "stored in " + k.path;
  } catch (const Error& e) {
    k.note = stale + std::string("not stored: ") + e.what();
  }
  return k;
}

struct Cost {
  double steps = 0.0;          ///< whole steps for run.duration
  long long measured = 0;      ///< steps timed
  double wall_per_step = 0.0;  ///< [s] of the first steps (set-up included); 0 if none timed
  double closure = std::numeric_limits<double>::quiet_NaN();  ///< ledger closure after the timed steps [-]
  double build_s = 0.0, construct_s = 0.0;  ///< scene build and Simulation construction [s]
  run::ParticleSteps ps;
  run::WallTime wall;
  Coefficients k;
};

/// Steps for the duration; a few of them timed (at most ~0.2 s wall) for the ledger closure and the kinds after
/// the first steps (contacts); the wall time from the cost model (run/cost_model.hpp).
Cost measure_cost(const scene::CaseSpec& spec, scene::BuiltScene& built, double build_s, const InfoOptions& o) {
  Cost c;
  c.build_s = build_s;
  c.steps = std::ceil(spec.run.duration / built.dt - 0.5);
  const scene::Interactions ix = built.interactions;
  auto t0 = std::chrono::steady_clock::now();
  integrate::Simulation sim(std::move(built.system), scene::simulation_params(spec, built));
  if (ix.coupling) ix.coupling->set_exposed_faces(&sim.system().exposed_faces);
  c.construct_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The ledger closure over the timed steps, as the run's LedgerMonitor defines it (lib/MODEL.md §6).
  const LedgerStart start = LedgerStart::of(sim.ledger());
  t0 = std::chrono::steady_clock::now();
  double el = 0.0;
  while (c.measured < 1000 && c.measured < c.steps && el < 0.2) {
    sim.step();
    ++c.measured;
    el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (c.measured > 0 && el > 0) c.wall_per_step = el / static_cast<double>(c.measured);
  if (c.measured > 0) c.closure = ledger_closure(start, sim.ledger());
  const run::KindCounts now = run::count_kinds(sim.system().state, ix.beams, ix.contact);
  run::FarField ff = run::far_field_of(spec);
  if (o.far_field_distance && !ff.on) ff = {true, *o.far_field_distance, "assumed (--far-field-distance)"};
  c.ps = run::predict_particle_steps(spec, built, sim.system().state, built.dt, now, ff);
  c.k = coefficients(o.calibration);
  const bool midpoint = ix.beams && ix.beams->midpoint_damping();
  c.wall = run::predict_wall_time(c.ps, c.k.c, built.dt, c.build_s + c.construct_s, c.construct_s,
                                  spec.run.stable_step_interval, sim.system().state.size(), midpoint);
  return c;
}

std::string coefficients_text(const Coefficients& k) {
  std::ostringstream o;
  o << std::setprecision(3) << "a = " << k.c.intact_us << ", b = " << k.c.rubble_us << ", c = " << k.c.contact_us
    << ", d = " << k.c.kinematic_us << ", e = " << k.c.midpoint_us << ", s = " << k.c.step_us << " µs per step at "
    << k.c.threads << " threads, ";
  if (k.source == "file") o << "from " << k.path << " (" << k.c.machine << ", " << k.c.date << ")";
  else o << "calibrated in-process in " << std::setprecision(2) << k.c.seconds << " s (" << k.note << ")";
  return o.str();
}

std::size_t beam_count(const scene::BuiltScene& built) {
  return built.interactions.beams ? built.interactions.beams->size() : 0;
}

/// build_scene, timed (the set-up part of the prediction).
scene::BuiltScene timed_build(const scene::CaseSpec& spec, double& seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  scene::BuiltScene built = scene::build_scene(spec);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return built;
}

void print_json(const std::string& path, const std::vector<std::string>& overrides, const InfoOptions& o) {
  const scene::CaseSpec spec = io::read_case_file(path, overrides);
  double build_s = 0.0;
  scene::BuiltScene built = timed_build(spec, build_s);
  const std::size_t particles = built.system.state.size(), beams = beam_count(built);
  const double dt = built.dt, dt_crit = built.stable_step.dt_crit;
  const std::string dt_origin = spec.run.dt ? "user" : built.provenance.origin("run.dt");
  const Cost c = measure_cost(spec, built, build_s, o);
  const int threads = omp_get_max_threads();
  const double wall = c.wall.total_s;
  const double timed = c.wall_per_step * c.steps;
  std::cout << "{\"case\": " << json_string(path) << ", \"name\": " << json_string(spec.info.name) << ", "
            << json_fidelity(spec.fidelity)
            << ", \"particles\": " << particles << ", \"beams\": " << beams << ", \"dt\": " << json_number(dt)
            << ", \"dt_origin\": " << json_string(dt_origin) << ", \"dt_crit\": " << json_number(dt_crit)
            << ", \"dt_safety\": " << json_number(spec.run.dt_safety)
            << ", \"stable_step\": " << json_string(spec.run.stable_step)
            << ", \"dt_crit_spectral\": " << json_number(built.stable_step.dt_spectral)
            << ", \"dt_crit_bound\": " << json_number(built.stable_step.dt_bound)
            << ", \"dt_limited_by\": " << json_string(built.stable_step.where)
            << ", \"steps\": " << json_number(c.steps) << ", \"duration\": " << json_number(spec.run.duration)
            << ", \"threads\": " << threads << ", \"measured_steps\": " << c.measured
            << ", \"wall_seconds\": " << json_number(wall)
            << ", \"cost_core_seconds\": " << json_number(wall * threads)
            << ", \"particle_steps_intact\": " << json_number(c.ps.total.intact)
            << ", \"particle_steps_rubble\": " << json_number(c.ps.total.rubble)
            << ", \"contact_steps\": " << json_number(c.ps.total.contacts)
            << ", \"particle_steps_kinematic\": " << json_number(c.ps.total.kinematic)
            << ", \"far_field\": " << json_string(c.ps.far_field.on ? "kinematic" : "off")
            << ", \"far_field_distance\": " << (c.ps.far_field.on ? json_number(c.ps.far_field.distance) : "null")
            << ", \"wall_seconds_steps\": " << json_number(c.wall.steps_s)
            << ", \"wall_seconds_setup\": " << json_number(c.wall.setup_s)
            << ", \"wall_seconds_estimates\": " << json_number(c.wall.estimates_s)
            << ", \"cost_intact_us\": " << json_number(c.k.c.intact_us)
            << ", \"cost_rubble_us\": " << json_number(c.k.c.rubble_us)
            << ", \"cost_contact_us\": " << json_number(c.k.c.contact_us)
            << ", \"cost_kinematic_us\": " << json_number(c.k.c.kinematic_us)
            << ", \"cost_midpoint_us\": " << json_number(c.k.c.midpoint_us)
            << ", \"cost_step_us\": " << json_number(c.k.c.step_us)
            << ", \"cost_threads\": " << c.k.c.threads
            << ", \"cost_source\": " << json_string(c.k.source)
            << ", \"cost_file\": " << json_string(c.k.path)
            << ", \"cost_date\": " << json_string(c.k.c.date)
            << ", \"timed_steps_wall_seconds\": " << (c.measured > 0 ? json_number(timed) : "null")
            << ", \"ledger_closure\": " << (std::isfinite(c.closure) ? json_number(c.closure) : "null") << "}\n";
}

void print_case(const std::string& path, const std::vector<std::string>& overrides, const InfoOptions& o) {
  const scene::CaseSpec spec = io::read_case_file(path, overrides);
  double build_s = 0.0;
  scene::BuiltScene built = timed_build(spec, build_s);
  std::cout << "\n# ---- resolved case: " << path << " (comments: unit, and where a value came from)\n"
            << io::resolved_case_text(spec.values, &built.provenance);
  print_fidelity(spec);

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
    if (p.far_field_kinematic)
      std::cout << "  far field: kinematic, " << rs.far_field.size() << " cells start with the pusher (behind x = "
                << rs.rigid_front_x - p.far_field_distance << " m: " << p.far_field_distance
                << " m behind the ridge's footprint, checked every " << p.far_field_interval << " s)\n";
    else
      std::cout << "  far field: lattice (every cell simulated)\n";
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
  const auto& st = built.stable_step;
  std::cout << "stable step estimate dt_crit = " << st.dt_crit << " s (run.stable_step = \"" << spec.run.stable_step
            << "\"; limited by " << st.where << ")\n";
  std::cout << "  spectral estimate " << st.dt_spectral << " s, lattice bound " << st.dt_bound << " s (limited by "
            << st.where_bound << ")\n";
  std::cout << "time step dt = " << built.dt << " s";
  if (spec.run.dt)
    std::cout << " (given: " << std::setprecision(3) << *spec.run.dt / st.dt_crit << std::setprecision(6)
              << " x dt_crit)";
  else
    std::cout << " (auto: run.dt_safety = " << spec.run.dt_safety << " x dt_crit)";
  std::cout << "\n";
  const Cost c = measure_cost(spec, built, build_s, o);
  const int threads = omp_get_max_threads();
  std::cout << "expected cost: " << count_text(c.steps) << " steps for " << spec.run.duration << " s, about "
            << std::setprecision(3) << c.wall.total_s << " s wall with " << threads
            << " threads (cost model below); energy ledger closure ";
  if (std::isfinite(c.closure)) std::cout << std::setprecision(2) << 100.0 * c.closure << " %";
  else std::cout << "n/a (no energy put in yet)";
  std::cout << " after " << c.measured << " timed steps (the run stops above run.ledger_tolerance = "
            << std::setprecision(3) << 100.0 * spec.run.ledger_tolerance << " %)\n";
  const auto& t = c.ps.total;
  std::cout << std::setprecision(3) << "  particle-steps: intact " << t.intact << ", rubble "
            << t.rubble << ", kinematic " << t.kinematic << "; contact-steps " << t.contacts;
  if (c.ps.ridging)
    std::cout << " (per step at the start: " << c.ps.start.intact << " / " << c.ps.start.rubble << " / "
              << c.ps.start.kinematic << " / " << c.ps.start.contacts << ", at the end: " << c.ps.end.intact << " / "
              << c.ps.end.rubble << " / " << c.ps.end.kinematic << " / " << c.ps.end.contacts
              << "; kinematic far field " << (c.ps.far_field.on ? "at " + scene::format_number(c.ps.far_field.distance) +
                                                                       " m, " + c.ps.far_field.origin
                                                                 : std::string("off"))
              << ")";
  std::cout << "\n  coefficients: " << coefficients_text(c.k) << "\n";
  std::cout << "  wall = steps " << c.wall.steps_s << " s + set-up " << c.wall.setup_s << " s + "
            << count_text(c.wall.estimates) << " stable-step re-estimates " << c.wall.estimates_s << " s = "
            << c.wall.total_s << " s";
  if (c.measured > 0)
    std::cout << " (the first " << c.measured << " steps, set-up included, extrapolated: " << c.wall_per_step * c.steps
              << " s)";
  std::cout << "\n";
  const auto samples = [&](double interval, double otherwise) {
    return interval > 0 ? count_text(std::floor(spec.run.duration / interval) + 1) : count_text(otherwise);
  };
  std::cout << "output: " << samples(spec.output.series_interval, c.steps + 1) << " series rows, "
            << samples(spec.output.snapshot_interval, 2) << " snapshots\n";
}

int run_info(const std::vector<std::string>& argv) {
  Args args("info", argv, {"--json"}, {"--calibration", "--far-field-distance"}, {"--set"});
  args.expect_positional(0, 1, "");
  InfoOptions o;
  o.calibration = args.value("--calibration").value_or("");
  if (auto d = args.value("--far-field-distance")) {
    try {
      std::size_t pos = 0;
      o.far_field_distance = std::stod(*d, &pos);
      if (pos != d->size() || !(*o.far_field_distance >= 0.0) || !std::isfinite(*o.far_field_distance))
        throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw UsageError("info: option --far-field-distance needs a distance >= 0 in m, got '" + *d + "'");
    }
  }
  if (args.flag("--json")) {
    if (args.positional().empty()) throw UsageError("info: --json needs a case file");
    print_json(args.positional()[0], args.values("--set"), o);
    return kExitOk;
  }
  print_build();
  if (!args.positional().empty()) print_case(args.positional()[0], args.values("--set"), o);
  return kExitOk;
}

CommandRegistrar reg{Command{"info", "show build facts; with a case: the resolved case and its cost",
                             "usage: ridgedem info [CASE.toml [--json] [--set section.key=value ...]\n"
                             "                     [--calibration FILE] [--far-field-distance D]]\n\n"
                             "Prints version, commit, compiler, dependency versions and OpenMP threads. With a\n"
                             "case file also the fully resolved case (every value explicit), masses and drafts of\n"
                             "the bodies, the stable time-step estimate, the step used and the expected cost.\n"
                             "Each resolved value's comment says where it came from (default, the auto rule, or\n"
                             "run.fidelity); the fidelity section lists each key the preset replaced and why.\n\n"
                             "  --json   print only one JSON object: case, name, fidelity, fidelity_changes (key,\n"
                             "           value, was, was_from = case | default, reason), fidelity_kept (keys --set\n"
                             "           gave), particles, beams, dt, dt_origin,\n"
                             "           dt_crit (the estimate in force), dt_safety, stable_step, dt_crit_spectral,\n"
                             "           dt_crit_bound, dt_limited_by, steps, duration, threads, measured_steps, wall_seconds\n"
                             "           (predicted), cost_core_seconds (wall_seconds x threads), particle_steps_intact,\n"
                             "           particle_steps_rubble, contact_steps, particle_steps_kinematic, far_field(_distance),\n"
                             "           wall_seconds_steps/_setup/_estimates, cost_intact_us, cost_rubble_us,\n"
                             "           cost_contact_us, cost_kinematic_us, cost_midpoint_us, cost_step_us, cost_threads,\n"
                             "           cost_source (file or in-process), cost_file, cost_date, timed_steps_wall_seconds\n"
                             "           (the first steps extrapolated, set-up included: the former estimate) and\n"
                             "           ledger_closure\n\n"
                             "The wall time is predicted from particle-steps by kind (intact, rubble, contact,\n"
                             "kinematic; cases/README.md, Cost of a run) and this machine's per-kind costs at the current thread\n"
                             "count: the entry of the calibration file (`ridgedem bench --calibrate`) made by this\n"
                             "build, or, when it has none, a calibration in-process (about 5 s) that is stored there\n"
                             "for the next call.\n"
                             "  --calibration FILE      the calibration file (default $XDG_CACHE_HOME/ridgedem/cost.toml,\n"
                             "                          else ~/.cache/ridgedem/cost.toml)\n"
                             "  --far-field-distance D  predict as if the case had a kinematic far field at D m\n"
                             "                          (ridging.far_field = \"kinematic\", read from the case when present)",
                             10, run_info}};

}  // namespace
}  // namespace ridgedem::cli
