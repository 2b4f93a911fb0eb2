// bench/bench_step.cpp — whole-step throughput of the ridging scene (integrate::Simulation::step) and its split
// by force term.
//
// Scenes (paper set S1 material, verification/ridging/ridging_fixture.hpp):
//   small: the fixture's 1 m × 2 m floe (≈116 particles, 296 beams), as in verification/ridging;
//   s1:    an S1-like 6 m wide × 7 m long floe at the same d̄ = 1.5 h = 0.1425 m (≈2.4k particles), initial gap
//          zero so that the floe front is in contact with the rigid floe from the start.
// Each scene is built once per process and warmed up (RIDGEDEM_BENCH_WARMUP steps, default 200) before timing.
// BM_Step times whole steps (kinematic update, re-posing, gravity, buoyancy, drag, beams, coupling, contact).
// BM_Split times the same pieces one at a time on the current state, by calling each ForceTerm::accumulate
// directly (buoyancy and drag through separate hydro term instances on the same shapes and state, so the
// Simulation's drag history is untouched); afterwards sim.evaluate_forces() restores a consistent F^n.
// Counters: particles, beams, contacts (force-carrying), us_per_pstep = wall µs per step per particle and
// cpu_us_per_pstep = process CPU µs (all threads) per step per particle (BM_Step); for BM_Split, CPU µs per
// step per particle us_per_pstep_<piece> for pose (re-posing the shapes), buoyancy, drag and each
// System term, plus buoyancy_clip_by_plane: the serial cost of the former buoyancy clip (geometry::clip_by_plane
// of every free particle crossing the water plane), for comparison; `other` in BM_Step = whole step minus the split sum is the integrator's own work.
// BM_StableStep times the stable-step estimate (spectral + hints) at the warmed-up state: ms_per_estimate.
// Run: build/<dir>/bench/bench_step [--benchmark_filter=...]   (threads = 2nd argument)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <map>
#include <memory>

#include "../verification/ridging/ridging_fixture.hpp"
#include "geometry/plane_clip.hpp"

using namespace ridgedem;

namespace {

/// CPU time of the whole process (all threads) [s]: robust against the preemption of a loaded machine.
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Bench {
  std::unique_ptr<integrate::Simulation> sim;
  scene::RidgingScene rs;
  std::unique_ptr<hydro::Buoyancy> buoyancy;
  std::unique_ptr<hydro::Drag> drag;
};

int warmup_steps() {
  const char* e = std::getenv("RIDGEDEM_BENCH_WARMUP");
  return e ? std::atoi(e) : 200;
}

/// Built once per (scene, thread count) and reused by BM_Step and BM_Split.
Bench& get(int which, int threads) {
  static std::map<std::pair<int, int>, std::unique_ptr<Bench>> cache;
  auto& slot = cache[{which, threads}];
  if (slot) return *slot;
  slot = std::make_unique<Bench>();
  auto p = verify::small_ridging_params(0.2);
  if (which == 1) {
    p.floe_length = 7.0;
    p.floe_width = 6.0;
    p.initial_gap = 0.0;
  }
  integrate::System sys = verify::empty_system();
  slot->rs = scene::build_ridging(p, sys);
  integrate::SimulationParams sp;
  sp.dt_auto = true;
  sp.dt_safety = 0.5;
  slot->sim = std::make_unique<integrate::Simulation>(std::move(sys), sp);
  slot->rs.coupling->set_exposed_faces(&slot->sim->system().exposed_faces);
  auto& s = slot->sim->system();
  slot->buoyancy = std::make_unique<hydro::Buoyancy>(s.shapes.get(), &s.state, s.environment.water,
                                                     -s.environment.gravity.z());
  slot->drag = std::make_unique<hydro::Drag>(s.shapes.get(), s.environment.water, &s.exposed_faces);
  for (int k = warmup_steps(); k > 0; --k) slot->sim->step();
  return *slot;
}

void common_counters(benchmark::State& st, Bench& b) {
  st.counters["particles"] = static_cast<double>(b.sim->system().state.size());
  st.counters["beams"] = static_cast<double>(b.rs.beams->size());
  st.counters["contacts"] = static_cast<double>(b.rs.contact->carrying_contacts());
}

void BM_Step(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(1));
  omp_set_num_threads(threads);
  Bench& b = get(static_cast<int>(st.range(0)), threads);
  const double n = static_cast<double>(b.sim->system().state.size());
  double steps = 0;
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    b.sim->step();
    steps += 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - c0;
  common_counters(st, b);
  st.counters["cpu_us_per_pstep"] = 1e6 * cpu / (steps * n);
  // A plain number in µs (an inverted rate counter would be printed in seconds).
  st.counters["us_per_pstep"] = 1e6 * wall / (steps * n);
  omp_set_num_threads(omp_get_num_procs());
}

void BM_Split(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(1));
  omp_set_num_threads(threads);
  Bench& b = get(static_cast<int>(st.range(0)), threads);
  auto& sys = b.sim->system();
  ParticleState& s = sys.state;
  const double n = static_cast<double>(s.size());
  std::vector<std::pair<std::string, ForceTerm*>> pieces = {{"buoyancy", b.buoyancy.get()}, {"drag", b.drag.get()}};
  for (auto& t : sys.terms) pieces.emplace_back(t->name(), t.get());
  std::vector<double> secs(pieces.size() + 2, 0.0);
  const ForceContext ctx{b.sim->time(), b.sim->dt(), b.sim->step_index()};
  double reps = 0;
  for (auto _ : st) {
    double t0 = cpu_seconds();
    sys.shapes->update(s);
    double t1 = cpu_seconds();
    secs[0] += (t1 - t0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.force[i].setZero();
      s.torque[i].setZero();
    }
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      t0 = cpu_seconds();
      pieces[k].second->accumulate(ctx, s);
      t1 = cpu_seconds();
      secs[k + 1] += (t1 - t0);
    }
    // The pre-optimisation buoyancy (geometry::clip_by_plane of every particle crossing the water plane, in
    // world coordinates) for comparison; adds nothing to the state.
    t0 = cpu_seconds();
    const double zw = sys.environment.water.level;
    double vsum = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.is_free(i)) continue;
      const auto& box = sys.shapes->aabb[i];
      if (box.lo.z() >= zw || box.hi.z() <= zw) continue;
      geometry::PlaneClip clip;
      geometry::clip_by_plane(sys.shapes->world[i], Vec3::UnitZ(), zw, clip);
      vsum += clip.volume_below;
    }
    benchmark::DoNotOptimize(vsum);
    t1 = cpu_seconds();
    secs.back() += (t1 - t0);
    reps += 1;
  }
  b.sim->evaluate_forces();  // F^n consistent again for later steps
  common_counters(st, b);
  st.counters["us_per_pstep_pose"] = 1e6 * secs[0] / (reps * n);
  for (std::size_t k = 0; k < pieces.size(); ++k)
    st.counters["us_per_pstep_" + pieces[k].first] = 1e6 * secs[k + 1] / (reps * n);
  st.counters["us_per_pstep_buoyancy_clip_by_plane"] = 1e6 * secs.back() / (reps * n);
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace

/// The stable-step estimate at the bench state (integrate::Simulation::current_stable_step: the terms' hints, the
/// linearisation and the Lanczos iteration; lib/MODEL.md §6.2): ms per estimate, and its ratio to one whole step.
void BM_StableStep(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(1));
  omp_set_num_threads(threads);
  Bench& b = get(static_cast<int>(st.range(0)), threads);
  double reps = 0, lanczos = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    const integrate::StableStep e = b.sim->current_stable_step();
    benchmark::DoNotOptimize(e.dt_crit);
    lanczos = e.lanczos_iterations;
    reps += 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  common_counters(st, b);
  st.counters["ms_per_estimate"] = 1e3 * wall / reps;
  st.counters["lanczos_steps"] = lanczos;
  omp_set_num_threads(omp_get_num_procs());
}

// Args: scene (0 = small fixture, 1 = S1-like 6 m × 7 m), OpenMP threads.
BENCHMARK(BM_Step)->Args({0, 1})->Args({0, 2})->Iterations(2000)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Split)->Args({0, 1})->Args({0, 2})->Iterations(500)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Step)->Args({1, 1})->Args({1, 2})->Iterations(100)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Split)->Args({1, 1})->Args({1, 2})->Iterations(30)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MeasureProcessCPUTime();

BENCHMARK(BM_StableStep)->Args({1, 1})->Args({1, 2})->Iterations(5)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->MeasureProcessCPUTime();

BENCHMARK_MAIN();
