// bench/bench_contact.cpp — the standard polyhedral-contact throughput scene (bench/data/README.md):
// 512 or 2048 Voronoi cells in six fixed walls, volume_linear k = 1e8 N/m^3, tangential spring, mu = tan 0.5,
// dt = 1e-4 s, density 2600 kg/m^3, g = 9.81 m/s^2. After 300 warm-up steps, times whole Simulation steps
// (broad phase, narrow phase, force law, gather, integration) with 1 and 2 OpenMP threads.
// Counters: contacts = force-carrying contacts, s_per_step = wall time per step (printed with its SI prefix,
// e.g. 5.1ms), us_per_contact_step = wall µs per step per force-carrying contact (a plain number, e.g. 1.41),
// candidates = Verlet-list pairs, tested = pairs passed to the narrow phase, skipped_apart = pairs skipped by their
// apart certificate (contact/apart_certificate.hpp), all at the last step.
// Run: build/<dir>/bench/bench_contact [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>

#include "../verification/contact/voronoi_box_scene.hpp"

using namespace ridgedem;

static void BM_VoronoiBox(benchmark::State& st) {
  const int cells = static_cast<int>(st.range(0));
  const int threads = static_cast<int>(st.range(1));
  omp_set_num_threads(threads);
  const std::string path = std::string(RIDGEDEM_DATA_DIR) + "/voronoi-box-" + std::to_string(cells) + ".obj";
  auto vb = verify::make_voronoi_box(path, verify::voronoi_box_params());
  auto* cm = vb.contact;
  integrate::Simulation sim(std::move(vb.sys), verify::sim_params(1e-4));
  for (int k = 0; k < 300; ++k) sim.step();
  double contacts = 0, steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    sim.step();
    contacts += static_cast<double>(cm->carrying_contacts());
    steps += 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double mean_contacts = contacts / steps;
  st.counters["contacts"] = mean_contacts;
  st.counters["candidates"] = static_cast<double>(cm->history().size());
  st.counters["tested"] = static_cast<double>(cm->narrow_phase_tests());
  st.counters["skipped_apart"] = static_cast<double>(cm->skipped_apart());
  st.counters["s_per_step"] = benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  // A plain number in µs: an inverted rate counter is printed as seconds ("2.48567s" for 2.49 µs with the 1e-6
  // scaling used before), so the figure is computed from the loop's own wall time instead.
  st.counters["us_per_contact_step"] = 1e6 * wall / (steps * mean_contacts);
  omp_set_num_threads(omp_get_num_procs());
}
BENCHMARK(BM_VoronoiBox)->Args({512, 1})->Args({512, 2})->Args({2048, 1})->Args({2048, 2})
    ->Iterations(200)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

BENCHMARK_MAIN();
