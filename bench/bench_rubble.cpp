// bench/bench_rubble.cpp — whole steps and their split by force term on a representative rubble state: a ridge in
// its second phase (bench/make-rubble-state writes the checkpoint; bench/README.md "Rubble state" says what it is).
// The state is loaded through the library's own resume path (run::resume_checkpoint: io::read_checkpoint, the
// scene rebuilt from the checkpoint's case, the term histories restored), i.e. what `ridgedem run --resume`
// continues. Checkpoint: $RIDGEDEM_RUBBLE_STATE, else bench/data/rubble-state.h5 (skipped with a message if absent).
// Counters: particles, intact / rubble / kinematic (run/kind_counts.hpp), contacts (force-carrying), per step:
//   BM_RubbleStep:  us_per_pstep (wall µs per step per particle), cpu_us_per_pstep (process CPU), us_per_cstep
//                   (wall µs per step per contact);
//   BM_RubbleSplit: CPU µs per step per particle of each piece (pose, buoyancy, drag, each System term), and
//                   us_per_cstep_contact = the contact term's CPU µs per step per contact.
// Each (thread count) state is loaded once per process, then warmed up by RIDGEDEM_BENCH_WARMUP steps (default 20).
// Run: OMP_WAIT_POLICY=passive build/release/bench/bench_rubble [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>

#include "hydro/buoyancy.hpp"
#include "hydro/drag.hpp"
#include "run/kind_counts.hpp"
#include "run/resumed_simulation.hpp"

using namespace ridgedem;

namespace {

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string state_path() {
  if (const char* e = std::getenv("RIDGEDEM_RUBBLE_STATE"); e && *e) return e;
  return std::string(RIDGEDEM_DATA_DIR) + "/rubble-state.h5";
}

struct Bench {
  std::unique_ptr<run::ResumedState> r;
  std::unique_ptr<hydro::Buoyancy> buoyancy;
  std::unique_ptr<hydro::Drag> drag;
};

Bench* get(int threads, std::string& error) {
  static std::map<int, std::unique_ptr<Bench>> cache;
  auto& slot = cache[threads];
  if (slot) return slot.get();
  const std::string path = state_path();
  if (!std::filesystem::exists(path)) {
    error = path + " is missing: make it with bench/make-rubble-state (bench/README.md)";
    return nullptr;
  }
  auto b = std::make_unique<Bench>();
  try {
    b->r = std::make_unique<run::ResumedState>(run::resume_checkpoint(path));
  } catch (const std::exception& e) {  // e.g. a checkpoint of an older scene build: the scene hash differs
    error = std::string(e.what()) + " — remake it with bench/make-rubble-state";
    return nullptr;
  }
  auto& s = b->r->sim.system();
  b->buoyancy = std::make_unique<hydro::Buoyancy>(s.shapes.get(), &s.state, s.environment.water,
                                                  -s.environment.gravity.z());
  b->drag = std::make_unique<hydro::Drag>(s.shapes.get(), s.environment.water, &s.exposed_faces);
  const char* w = std::getenv("RIDGEDEM_BENCH_WARMUP");
  for (int k = w ? std::atoi(w) : 20; k > 0; --k) b->r->sim.step();
  slot = std::move(b);
  return slot.get();
}

run::KindCounts counters(benchmark::State& st, Bench& b) {
  const scene::Interactions& ix = b.r->built.interactions;
  const run::KindCounts k = run::count_kinds(b.r->sim.system().state, ix.beams, ix.contact);
  st.counters["particles"] = k.particles();
  st.counters["intact"] = k.intact;
  st.counters["rubble"] = k.rubble;
  st.counters["kinematic"] = k.kinematic;
  st.counters["contacts"] = k.contacts;
  if (b.r->built.ridging) st.counters["delta_m"] = b.r->built.ridging->params.velocity * b.r->sim.time();
  return k;
}

void BM_RubbleStep(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  std::string error;
  Bench* b = get(threads, error);
  if (!b) {
    st.SkipWithError(error.c_str());
    return;
  }
  double steps = 0, contacts = 0, records = 0, tests = 0, skipped = 0;
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    b->r->sim.step();
    steps += 1;
    const auto& cm = *b->r->built.interactions.contact;
    contacts += static_cast<double>(cm.carrying_contacts());
    records += static_cast<double>(cm.history().records().size());
    tests += static_cast<double>(cm.narrow_phase_tests());
    skipped += static_cast<double>(cm.skipped_apart());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - c0;
  const run::KindCounts k = counters(st, *b);
  const double n = k.particles();
  st.counters["us_per_pstep"] = 1e6 * wall / (steps * n);
  st.counters["cpu_us_per_pstep"] = 1e6 * cpu / (steps * n);
  st.counters["us_per_cstep"] = contacts > 0 ? 1e6 * wall / contacts : 0.0;
  // Per step: candidate pairs (the broad phase's records), narrow-phase tests (boxes overlap), pairs skipped by
  // their apart certificate (contact/apart_certificate.hpp), force-carrying.
  st.counters["pairs"] = records / steps;
  st.counters["narrow_tests"] = tests / steps;
  st.counters["skipped_apart"] = skipped / steps;
  st.counters["carrying"] = contacts / steps;
  omp_set_num_threads(omp_get_num_procs());
}

void BM_RubbleSplit(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  std::string error;
  Bench* b = get(threads, error);
  if (!b) {
    st.SkipWithError(error.c_str());
    return;
  }
  auto& sys = b->r->sim.system();
  ParticleState& s = sys.state;
  const double n = static_cast<double>(s.size());
  std::vector<std::pair<std::string, ForceTerm*>> pieces = {{"buoyancy", b->buoyancy.get()}, {"drag", b->drag.get()}};
  for (auto& t : sys.terms) pieces.emplace_back(t->name(), t.get());
  std::vector<double> secs(pieces.size() + 1, 0.0);
  const ForceContext ctx{b->r->sim.time(), b->r->sim.dt(), b->r->sim.step_index()};
  double reps = 0;
  for (auto _ : st) {
    double t0 = cpu_seconds();
    sys.shapes->update(s);
    secs[0] += cpu_seconds() - t0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.force[i].setZero();
      s.torque[i].setZero();
    }
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      t0 = cpu_seconds();
      pieces[k].second->accumulate(ctx, s);
      secs[k + 1] += cpu_seconds() - t0;
    }
    reps += 1;
  }
  b->r->sim.evaluate_forces();  // F^n consistent again for later steps
  const run::KindCounts k = counters(st, *b);
  st.counters["us_per_pstep_pose"] = 1e6 * secs[0] / (reps * n);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    st.counters["us_per_pstep_" + pieces[p].first] = 1e6 * secs[p + 1] / (reps * n);
    if (pieces[p].first == "contact" && k.contacts > 0)
      st.counters["us_per_cstep_contact"] = 1e6 * secs[p + 1] / (reps * k.contacts);
  }
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace

// Arg: OpenMP threads.
BENCHMARK(BM_RubbleStep)->Arg(1)->Arg(2)->Iterations(200)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_RubbleSplit)->Arg(1)->Arg(2)->Iterations(50)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MeasureProcessCPUTime();

BENCHMARK_MAIN();
