// ridgedem/io/run_driver.cpp — the run loop with sampling, checkpoints and resume (see run_driver.hpp).
#include "io/run_driver.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/result_writer.hpp"
#include "io/result_layout.hpp"
#include "scene/ridge_probe.hpp"
#include "scene/scene_builder.hpp"

namespace ridgedem::io {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

/// Keys that may differ between a checkpoint's case and the case given on resume.
const std::vector<std::string> kResumeMutable = {"run.duration", "run.threads", "output.checkpoint_every",
                                                 "output.checkpoint_wall_interval", "output.checkpoint_file"};

std::vector<SeriesColumn> series_columns(bool ridging, const scene::Interactions& ix) {
  std::vector<SeriesColumn> c = {{"time", "s", {}}, {"step", "1", {}}};
  for (const char* e : {"E_kinetic", "E_gravity_potential", "E_buoyancy_potential", "E_beam_elastic",
                        "E_contact_elastic", "E_work_in", "E_beam_damping", "E_fracture", "E_contact_viscous",
                        "E_contact_plastic", "E_contact_friction", "E_drag", "E_stored", "E_dissipated", "E_balance"})
    c.push_back({e, "J", {}});
  if (ridging) {
    // Ridging measurements (scene/ridge_probe.hpp; cases/README.md).
    c.push_back({"delta", "m", {}});
    c.push_back({"F", "N", {}});
    c.push_back({"pusher_force", "N", {}});
    c.push_back({"n_contacts", "1", {}});
    c.push_back({"n_broken", "1", {}});
    c.push_back({"n_softening", "1", {}});
    c.push_back({"D", "m", {}});
    c.push_back({"W", "m", {}});
  } else {
    if (ix.contact) c.push_back({"n_contacts", "1", {}});
    if (ix.beams) {
      c.push_back({"n_broken", "1", {}});
      c.push_back({"n_softening", "1", {}});
    }
  }
  return c;
}

std::vector<double> series_row(const integrate::Simulation& sim, const scene::RidgingScene* rs,
                               const scene::RidgeProbe* probe, const scene::Interactions& ix) {
  const EnergyLedger e = sim.ledger();
  std::vector<double> row = {sim.time(), static_cast<double>(sim.step_index()), e.kinetic, e.gravity_potential,
                             e.buoyancy_potential, e.beam_elastic, e.contact_elastic, e.work_in, e.beam_damping,
                             e.fracture, e.contact_viscous, e.contact_plastic, e.contact_friction, e.drag, e.stored(),
                             e.dissipated(), e.stored() + e.dissipated() - e.work_in};
  std::size_t broken = 0, softening = 0;
  if (ix.beams)
    for (std::size_t b = 0; b < ix.beams->size(); ++b) {
      broken += ix.beams->state(b) == bonds::BondState::broken;
      softening += ix.beams->state(b) == bonds::BondState::softening;
    }
  if (rs) {
    const ParticleState& s = sim.system().state;
    const scene::RidgeProfile prof = probe->profile(s, *sim.system().shapes, sim.time());
    row.insert(row.end(), {probe->delta(sim.time()), probe->ridging_force(s), probe->pusher_force(s),
                           static_cast<double>(rs->contact->carrying_contacts()), static_cast<double>(broken),
                           static_cast<double>(softening), prof.D, prof.W});
  } else {
    if (ix.contact) row.push_back(static_cast<double>(ix.contact->carrying_contacts()));
    if (ix.beams) row.insert(row.end(), {static_cast<double>(broken), static_cast<double>(softening)});
  }
  return row;
}

GroupData profile_group(std::size_t k, const scene::RidgeProfile& p) {
  GroupData g;
  g.path = std::string(layout::kProfiles) + "/" + std::to_string(k);
  g.attrs = {{"delta", p.delta}, {"D", p.D}, {"W", p.W}};
  const std::uint64_t nb = p.x.size();
  std::vector<double> top, bottom;
  for (int l = 0; l < 3; ++l) {
    top.insert(top.end(), p.top[l].begin(), p.top[l].end());
    bottom.insert(bottom.end(), p.bottom[l].begin(), p.bottom[l].end());
  }
  g.datasets.push_back({"x", p.x, {}, "m"});
  g.datasets.push_back({"line_y", std::vector<double>(p.line_y.begin(), p.line_y.end()), {}, "m"});
  g.datasets.push_back({"top", top, {3, nb}, "m"});
  g.datasets.push_back({"bottom", bottom, {3, nb}, "m"});
  return g;
}

/// Every bond event; delta (= v t) only for a ridging run.
GroupData failure_group(const bonds::BeamSet& beams, const scene::RidgingScene* rs) {
  GroupData g;
  g.path = layout::kFailures;
  std::vector<double> t, delta, beam, x, y, z, mode, kind, ts, ss;
  for (const auto& e : beams.events()) {
    t.push_back(e.time);
    if (rs) delta.push_back(rs->params.velocity * e.time);
    beam.push_back(e.beam);
    x.push_back(e.position.x());
    y.push_back(e.position.y());
    z.push_back(e.position.z());
    mode.push_back(static_cast<double>(e.mode));
    kind.push_back(static_cast<double>(e.kind));
    ts.push_back(e.tension_share);
    ss.push_back(e.shear_share);
  }
  g.attrs = {{"count", static_cast<double>(t.size())}};
  g.datasets = {{"time", t, {}, "s"}};
  if (rs) g.datasets.push_back({"delta", delta, {}, "m"});
  for (GroupData::Dataset d : std::vector<GroupData::Dataset>{
           {"beam", beam, {}, "1"},          {"x", x, {}, "m"},       {"y", y, {}, "m"},
           {"z", z, {}, "m"},                {"mode", mode, {}, "1"}, {"kind", kind, {}, "1"},
           {"tension_share", ts, {}, "1"},   {"shear_share", ss, {}, "1"}})
    g.datasets.push_back(std::move(d));
  return g;
}

/// The beam list (result_layout.hpp /beams): nodes, length, section, initial face centroid, floe index.
GroupData beam_group(const bonds::BeamSet& beams, const ParticleState& s, const std::vector<scene::FloeInfo>& floes) {
  GroupData g;
  g.path = layout::kBeams;
  const std::size_t n = beams.size();
  std::vector<double> i(n), j(n), L0(n), b(n), h(n), x0(3 * n), floe(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const bonds::Beam& bm = beams.beam(k);
    i[k] = bm.i;
    j[k] = bm.j;
    L0[k] = bm.L0;
    b[k] = bm.sec.b;
    h[k] = bm.sec.h;
    const Vec3 c = s.pose(bm.i).to_world(bm.face_body);
    for (int d = 0; d < 3; ++d) x0[3 * k + d] = c[d];
  }
  for (std::size_t f = 0; f < floes.size(); ++f)
    for (std::size_t k = floes[f].first_beam; k < floes[f].first_beam + floes[f].n_beams && k < n; ++k)
      floe[k] = static_cast<double>(f);
  g.attrs = {{"count", static_cast<double>(n)}};
  g.datasets = {{"i", i, {}, "1"}, {"j", j, {}, "1"},  {"L0", L0, {}, "m"},      {"b", b, {}, "m"},
                {"h", h, {}, "m"}, {"x0", x0, {n, 3}, "m"}, {"floe", floe, {}, "1"}};
  return g;
}

/// Sample index of time t for interval I: floor((t + dt/2) / I).
std::int64_t sample_index(double t, double dt, double interval) {
  return static_cast<std::int64_t>(std::floor((t + 0.5 * dt) / interval));
}

std::uint64_t new_run_token() {
  std::random_device rd;
  const auto now = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ now ^ (static_cast<std::uint64_t>(::getpid()) << 17);
}

std::string fmt(double x, int prec = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", prec, x);
  return b;
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

}  // namespace

std::string default_checkpoint_path(const std::string& out_path) {
  fs::path p(out_path);
  p.replace_extension(".checkpoint.h5");
  return p.string();
}

RunReport run_case(const RunOptions& opt) {
  RunReport report;
  // ---- 1. Read, validate and build everything before touching the disk.
  scene::CaseSpec spec = read_case_file(opt.case_path, opt.overrides);
  const int threads_req = opt.threads >= 0 ? opt.threads : spec.run.threads;
  if (threads_req > 0) omp_set_num_threads(threads_req);
  const int threads = omp_get_max_threads();
  report.threads = threads;

  if (opt.out_path.empty()) throw InputError("--out", "(missing)", "a result path is required");
  const fs::path out_abs = fs::absolute(opt.out_path);
  if (!fs::is_directory(out_abs.parent_path()))
    throw InputError("--out", opt.out_path, "the folder " + out_abs.parent_path().string() + " does not exist");
  const std::string out = out_abs.string();
  const std::string cp_path = spec.output.checkpoint_file.empty()
                                  ? default_checkpoint_path(out)
                                  : fs::absolute(fs::path(spec.base_dir) / spec.output.checkpoint_file).string();

  std::optional<Checkpoint> cp;
  if (!opt.resume_path.empty()) {
    cp = read_checkpoint(opt.resume_path);
    const scene::CaseSpec cp_spec = read_case_text(cp->case_text, cp->case_source, cp->base_dir);
    const std::string diff = first_difference(cp_spec.values, spec.values, kResumeMutable);
    if (!diff.empty())
      throw InputError(diff, "(differs from the checkpoint)",
                       "a resumed run must continue the same case; only run.duration, run.threads and "
                       "output.checkpoint_* may change");
    if (fs::absolute(cp->result_path) != out_abs)
      throw InputError("--out", opt.out_path, "the checkpoint belongs to the run writing " + cp->result_path +
                                                  "; resume with that --out");
    if (cp->threads != threads)
      report.warnings.push_back("the checkpoint was written with " + std::to_string(cp->threads) +
                                " threads and this run uses " + std::to_string(threads) +
                                ": the continuation is valid but not bit-identical to an uninterrupted run");
  }

  scene::BuiltScene built = scene::build_scene(spec);
  if (opt.add_terms) opt.add_terms(built.system);
  const scene::RidgingScene* rs = built.ridging ? &*built.ridging : nullptr;
  const scene::Interactions ix = built.interactions;  // pointers into the terms: stable when the System moves
  std::optional<scene::RidgeProbe> probe;
  if (rs) {
    probe.emplace(*rs, spec.ridging->profile_bin, spec.ridging->profile_bin);
  }
  if (ix.coupling) ix.coupling->set_exposed_faces(&built.system.exposed_faces);  // so a restore fills the drag mask
  const std::vector<std::int32_t> shape_of_body = built.system.state.shape;
  const std::vector<geometry::ConvexPolyhedron> shapes = built.system.shapes->body;
  std::optional<integrate::Simulation> simopt;
  if (cp) {
    ParticleState& s = built.system.state;
    if (cp->state.size() != s.size())
      throw InputError("checkpoint", opt.resume_path,
                       "holds " + std::to_string(cp->state.size()) + " bodies, the case " + std::to_string(s.size()));
    s = cp->state;
    if (cp->terms.size() != built.system.terms.size())
      throw InputError("checkpoint", opt.resume_path, "holds a different number of force terms than the case");
    for (std::size_t i = 0; i < cp->terms.size(); ++i) {
      if (cp->terms[i].name != built.system.terms[i]->name())
        throw InputError("checkpoint", opt.resume_path, "force term " + std::to_string(i) + " is " +
                                                            cp->terms[i].name + ", the case has " +
                                                            built.system.terms[i]->name());
      built.system.terms[i]->restore_history(cp->terms[i].blob);
    }
    simopt.emplace(std::move(built.system), scene::simulation_params(spec), cp->sim);
  } else {
    simopt.emplace(std::move(built.system), scene::simulation_params(spec));
  }
  integrate::Simulation& sim = *simopt;
  if (ix.coupling) ix.coupling->set_exposed_faces(&sim.system().exposed_faces);
  const double dt = sim.dt();
  const double duration = spec.run.duration;
  report.dt = dt;

  // ---- 2. Output.
  const std::uint64_t token = cp ? cp->run_token : new_run_token();
  std::unique_ptr<ResultWriter> writer;
  if (cp)
    writer = ResultWriter::reopen(out, shapes, shape_of_body, cp->series, cp->snapshot_times, spec.output.vertices,
                                  spec.output.xdmf, token);
  else
    writer = std::make_unique<ResultWriter>(out, shapes, shape_of_body, series_columns(rs != nullptr, ix),
                                            spec.output.vertices, spec.output.xdmf, token);
  if (ix.beams && !cp) writer->write_group(beam_group(*ix.beams, sim.system().state, built.floes));

  std::int64_t next_series = cp ? cp->next_series : 0;
  std::int64_t next_snapshot = cp ? cp->next_snapshot : 0;
  const double series_interval = spec.output.series_interval;
  const double snapshot_interval = spec.output.snapshot_interval;
  std::vector<Vec3> v_sync, w_sync;
  std::vector<std::uint8_t> beam_state;
  std::vector<double> beam_damage;

  auto take_series = [&]() { writer->append_series(series_row(sim, rs, probe ? &*probe : nullptr, ix)); };
  // Ridge profiles at the requested pushed distances: taken at the first step with delta >= the request and
  // written at once; on resume the next request follows from the current delta.
  std::size_t next_profile = 0;
  const std::vector<double> profile_delta = rs ? spec.ridging->profile_delta : std::vector<double>{};
  if (rs)
    while (next_profile < profile_delta.size() && profile_delta[next_profile] < probe->delta(sim.time()) &&
           sim.step_index() > 0)
      ++next_profile;
  auto take_profiles = [&]() {
    if (!rs) return;
    const double d = probe->delta(sim.time());
    while (next_profile < profile_delta.size() && d >= profile_delta[next_profile]) {
      writer->write_group(profile_group(next_profile, probe->profile(sim.system().state, *sim.system().shapes, sim.time())));
      ++next_profile;
    }
  };
  auto take_snapshot = [&, beam_i = std::vector<std::int32_t>(), beam_j = std::vector<std::int32_t>(),
                        body_floe = std::vector<std::int32_t>()]() mutable {
    const ParticleState& s = sim.system().state;
    v_sync.resize(s.size());
    w_sync.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      v_sync[i] = sim.velocity(i);
      w_sync[i] = sim.angular_velocity(i);
    }
    SnapshotView view{sim.time(), sim.step_index(), &s.x, &s.q, &v_sync, &w_sync, &sim.system().shapes->world};
    if (body_floe.empty()) {  // SnapshotView::body_floe: [[floe]] index (-1: a [[body]]) or the ridging group
      body_floe.assign(s.size(), -1);
      for (std::size_t f = 0; f < built.floes.size(); ++f)
        for (std::int32_t p : built.floes[f].particles) body_floe[p] = static_cast<std::int32_t>(f);
      if (rs) {
        for (std::int32_t p : rs->floe) body_floe[p] = 0;
        body_floe[rs->rigid] = 1;
        for (std::int32_t p : rs->side) body_floe[p] = 2;
        for (std::int32_t p : rs->pusher) body_floe[p] = 3;
      }
    }
    view.body_floe = &body_floe;
    if (ix.beams) {
      beam_state.resize(ix.beams->size());
      beam_damage.resize(ix.beams->size());
      beam_i.resize(ix.beams->size());
      beam_j.resize(ix.beams->size());
      for (std::size_t b = 0; b < ix.beams->size(); ++b) {
        beam_state[b] = static_cast<std::uint8_t>(ix.beams->state(b));
        beam_damage[b] = ix.beams->beam(b).D;
        beam_i[b] = ix.beams->beam(b).i;
        beam_j[b] = ix.beams->beam(b).j;
      }
      view.beam_state = &beam_state;
      view.beam_damage = &beam_damage;
      view.beam_i = &beam_i;
      view.beam_j = &beam_j;
    }
    writer->write_snapshot(view);
  };
  auto sample = [&]() {
    const double t = sim.time();
    take_profiles();
    if (series_interval <= 0.0) {
      take_series();
      next_series = sim.step_index() + 1;
    } else if (const auto k = sample_index(t, dt, series_interval); k >= next_series) {
      take_series();
      next_series = k + 1;
    }
    if (snapshot_interval <= 0.0) {
      if (sim.step_index() == 0 && next_snapshot == 0) {
        take_snapshot();
        next_snapshot = 1;
      }
    } else if (const auto k = sample_index(t, dt, snapshot_interval); k >= next_snapshot) {
      take_snapshot();
      next_snapshot = k + 1;
    }
  };

  const auto t0 = Clock::now();
  const double wall_before = cp ? cp->wall_time_s : 0.0;
  auto wall = [&]() { return wall_before + std::chrono::duration<double>(Clock::now() - t0).count(); };

  auto make_checkpoint = [&](const std::string& reason) {
    Checkpoint c;
    c.case_text = resolved_case_text(spec.values);
    c.case_source = spec.source;
    c.base_dir = spec.base_dir;
    c.result_path = out;
    c.run_token = token;
    c.threads = threads;
    c.wall_time_s = wall();
    c.reason = reason;
    c.state = sim.system().state;
    c.sim = sim.checkpoint();
    for (const auto& t : sim.system().terms) c.terms.push_back({t->name(), t->save_history()});
    c.next_series = next_series;
    c.next_snapshot = next_snapshot;
    c.series = writer->series();
    c.snapshot_times = writer->snapshot_times();
    return c;
  };
  auto save = [&](const Checkpoint& c) {
    writer->flush();
    write_checkpoint(cp_path, c);
  };

  // ---- 3. Loop.
  const bool fresh = !cp;
  if (fresh) sample();
  const std::int64_t steps_total = static_cast<std::int64_t>(std::ceil(duration / dt - 0.5));
  auto done = [&]() { return sim.time() >= duration - 0.5 * dt; };
  auto last_progress = Clock::now();
  auto last_checkpoint_wall = Clock::now();
  const std::int64_t step_start = sim.step_index();
  bool progress_shown = false;

  try {
    while (!done()) {
      sim.step();
      sample();
      const std::int64_t n = sim.step_index();

      const bool stop = opt.stop_flag && *opt.stop_flag;
      const bool hook = opt.interrupt_after_steps >= 0 && n >= opt.interrupt_after_steps;
      if (stop || hook) {
        if (progress_shown) std::fputc('\n', stderr);
        save(make_checkpoint(stop ? "interrupt" : "test"));
        writer->close_partial();
        report.status = RunReport::Status::interrupted;
        report.checkpoint_path = cp_path;
        report.steps = n;
        report.time = sim.time();
        report.wall_time_s = wall();
        report.message = std::string(stop ? "interrupted" : "stopped (test hook)") + " at t = " + fmt(sim.time()) +
                         " s (step " + std::to_string(n) + "); checkpoint written to " + cp_path +
                         "; continue with: ridgedem run " + opt.case_path + " --out " + opt.out_path +
                         " --resume " + cp_path;
        return report;
      }
      const bool periodic = spec.output.checkpoint_every > 0 && n % spec.output.checkpoint_every == 0;
      const bool by_wall = spec.output.checkpoint_wall_interval > 0 &&
                           std::chrono::duration<double>(Clock::now() - last_checkpoint_wall).count() >=
                               spec.output.checkpoint_wall_interval;
      if (periodic || by_wall) {
        save(make_checkpoint("periodic"));
        last_checkpoint_wall = Clock::now();
      }
      if (opt.progress && std::chrono::duration<double>(Clock::now() - last_progress).count() >= 0.5) {
        last_progress = Clock::now();
        const double el = std::chrono::duration<double>(Clock::now() - t0).count();
        const double rate = el > 0 ? static_cast<double>(n - step_start) / el : 0.0;
        const double eta = rate > 0 ? static_cast<double>(steps_total - n) / rate : -1.0;
        std::fprintf(stderr, "\r  t = %.4g / %.4g s   step %lld / %lld   %.3g steps/s   remaining %s   ", sim.time(),
                     duration, static_cast<long long>(n), static_cast<long long>(steps_total), rate,
                     hms(eta).c_str());
        std::fflush(stderr);
        progress_shown = true;
      }
    }
  } catch (const InstabilityError& e) {
    if (progress_shown) std::fputc('\n', stderr);
    report.status = RunReport::Status::unstable;
    report.steps = sim.step_index();
    report.time = sim.time();
    report.wall_time_s = wall();
    report.message = e.what();
    if (const integrate::GoodState* good = sim.last_good()) {
      Checkpoint c = make_checkpoint("instability");
      const double tg = good->checkpoint.time;
      c.state = good->state;
      c.sim = good->checkpoint;
      // Output up to the good state only; system-term histories are those of the failed step (none yet).
      std::size_t rows = 0;
      while (rows < c.series.front().values.size() && c.series.front().values[rows] <= tg) ++rows;
      for (auto& col : c.series) col.values.resize(rows);
      std::size_t snaps = 0;
      while (snaps < c.snapshot_times.size() && c.snapshot_times[snaps] <= tg) ++snaps;
      c.snapshot_times.resize(snaps);
      c.next_series = series_interval > 0 ? sample_index(tg, dt, series_interval) + 1 : good->checkpoint.step + 1;
      c.next_snapshot = snapshot_interval > 0 ? sample_index(tg, dt, snapshot_interval) + 1 : 1;
      save(c);
      report.checkpoint_path = cp_path;
      report.message += "\nlast good state (t = " + fmt(tg) + " s, step " + std::to_string(good->checkpoint.step) +
                        ") written to " + cp_path;
    }
    writer->close_partial();
    return report;
  } catch (...) {
    writer->close_partial();
    throw;
  }
  if (progress_shown) std::fputc('\n', stderr);

  // ---- 4. Final sample and completion.
  const auto& tcol = writer->series().front().values;
  if (tcol.empty() || tcol.back() != sim.time()) take_series();
  if (writer->last_snapshot_time() != sim.time()) take_snapshot();
  RunMeta meta;
  meta.case_text = resolved_case_text(spec.values);
  meta.case_name = spec.info.name;
  meta.set = spec.info.set;
  meta.lambda = spec.info.lambda;
  meta.seed = spec.run.seed;
  meta.threads = threads;
  meta.case_source = spec.source;
  if (rs) {
    meta.extra = {{layout::kAttrH, rs->params.h},
                  {layout::kAttrRidgeLength, rs->params.floe_width},
                  {layout::kAttrRigidThickness, rs->params.rigid_thickness},
                  {"velocity", rs->params.velocity},
                  {"cell_size", rs->params.cell_size},
                  {"particles", static_cast<double>(sim.system().state.size())},
                  {"beams", static_cast<double>(rs->n_beams)}};
  } else if (!built.floes.empty()) {
    meta.extra = {{"particles", static_cast<double>(sim.system().state.size())},
                  {"floes", static_cast<double>(built.floes.size())},
                  {"beams", static_cast<double>(ix.beams ? ix.beams->size() : 0)}};
  }
  if (ix.beams) writer->write_group(failure_group(*ix.beams, rs));
  report.wall_time_s = wall();
  writer->finish(meta, report.wall_time_s, sim.step_index(), dt);
  std::error_code ec;
  if (fs::exists(cp_path)) fs::remove(cp_path, ec);  // the run is complete: its checkpoint is obsolete
  report.status = RunReport::Status::completed;
  report.result_path = out;
  report.steps = sim.step_index();
  report.time = sim.time();
  return report;
}

}  // namespace ridgedem::io
