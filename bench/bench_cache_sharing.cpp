// bench/bench_cache_sharing.cpp — does this machine's cores share a cache? Two loops over the same 4 MB (two
// arrays of 2^19 doubles), as in a step: loop A writes a[i] from b[i] (static split), loop B reads a[i] and writes
// b[i], split (0) as loop A, (1) schedule(dynamic, 64), (2) with the halves swapped between the threads. Where the
// cores share no cache, (1) and (2) move every line between them each pass and are slower on 2 threads than on 1;
// (0) keeps each line with one core. This decided core/thread_blocks.hpp (bench/README.md "Threads and caches").
// Run: build/<dir>/bench/bench_cache_sharing   (args: split mode, OpenMP threads)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <vector>

namespace {

void BM_TwoLoops(benchmark::State& st) {
  const int mode = static_cast<int>(st.range(0));
  const int threads = static_cast<int>(st.range(1));
  omp_set_num_threads(threads);
  const long n = 1L << 19;
  std::vector<double> a(n, 1.0), b(n, 1.0);
  double sum = 0.0;
  for (auto _ : st) {
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) a[i] = a[i] * 1.0000001 + b[i];
    if (mode == 0) {
#pragma omp parallel for schedule(static) reduction(+ : sum)
      for (long i = 0; i < n; ++i) {
        sum += a[i];
        b[i] = 1e-9 * a[i];
      }
    } else if (mode == 1) {
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : sum)
      for (long i = 0; i < n; ++i) {
        sum += a[i];
        b[i] = 1e-9 * a[i];
      }
    } else {
#pragma omp parallel reduction(+ : sum)
      {
        const int nt = omp_get_num_threads(), me = nt - 1 - omp_get_thread_num();
        const long lo = n * me / nt, hi = n * (me + 1) / nt;
        for (long i = lo; i < hi; ++i) {
          sum += a[i];
          b[i] = 1e-9 * a[i];
        }
      }
    }
  }
  benchmark::DoNotOptimize(sum);
  st.counters["ns_per_item"] =
      benchmark::Counter(static_cast<double>(n) * st.iterations() * 1e-9, benchmark::Counter::kIsRate |
                                                                              benchmark::Counter::kInvert);
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace

BENCHMARK(BM_TwoLoops)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->Iterations(400)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
