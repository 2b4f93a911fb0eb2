// bench/bench_beam.cpp — cost of the beam lattice per beam and step, single thread.
//
// Lattice: a square grid of box particles (nx x ny, spacing d = 0.15 m, h = 0.1 m) with beams to the right and
// upper neighbours, slightly deformed (random 1e-5 d displacements and 1e-5 rad rotations) and moving (random
// velocities) so that every branch does real work, strengths high enough that no beam fails (the check runs).
//   BM_beam_kernel_bare: beam_kinematics + elastic_forces + end_loads only (the bare co-rotational evaluation).
//   BM_beam_set_accumulate: BeamSet::accumulate — kernel + stiffness-proportional damping + failure check +
//       strain energy + deterministic per-particle gather.
// items_processed = beams, so ns per beam = 1e9 / items_per_second.
// Run: OMP_NUM_THREADS=1 ./build/<dir>/bench/bench_beam --benchmark_min_time=1
#include <benchmark/benchmark.h>
#include <omp.h>

#include "bonds/beam_set.hpp"
#include "core/rng.hpp"

using namespace ridgedem;

namespace {

struct Lattice {
  ParticleState s;
  std::vector<bonds::Beam> beams;
};

Lattice make_lattice(int nx, int ny) {
  Lattice L;
  const double d = 0.15, h = 0.1, rho = 900;
  const double m = rho * d * d * h;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      L.s.add(Vec3(i * d, j * d, 0), Quat::Identity(), m, Vec3(m * (d * d + h * h) / 12, m * (d * d + h * h) / 12,
              m * d * d / 6), 0, Motion::free);
  bonds::BeamMaterial mat;
  mat.E = 5e8;
  mat.nu = 0.3;
  mat.sigma_f = 1e9;  // never reached: the check runs, nothing fails
  mat.tau_f = 1e9;
  mat.G_f = 1e10;  // above sigma_f^2 L0 / (2E), as linear_cohesive requires
  auto id = [&](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      for (int k = 0; k < 2; ++k) {
        const int i2 = i + (k == 0), j2 = j + (k == 1);
        if (i2 >= nx || j2 >= ny) continue;
        bonds::BondFace f;
        f.i = id(i, j);
        f.j = id(i2, j2);
        f.b = d;
        f.area = d * h;
        f.centroid = 0.5 * (L.s.x[f.i] + L.s.x[f.j]);
        f.normal = (L.s.x[f.j] - L.s.x[f.i]).normalized();
        L.beams.push_back(bonds::make_beam(f, L.s, mat));
      }
    }
  Rng rng(1);
  for (std::size_t p = 0; p < L.s.size(); ++p) {
    L.s.x[p] += 1e-5 * d * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    L.s.q[p] = Quat(Eigen::AngleAxisd(1e-5, Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 1).normalized()));
    L.s.v[p] = 1e-3 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    L.s.omega[p] = 1e-2 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  return L;
}

void BM_beam_kernel_bare(benchmark::State& st) {
  Lattice L = make_lattice(st.range(0), st.range(0));
  std::vector<bonds::EndLoads> out(L.beams.size());
  for (auto _ : st) {
    for (std::size_t b = 0; b < L.beams.size(); ++b) {
      const auto& bm = L.beams[b];
      out[b] = bonds::elastic_end_loads(bm, L.s.x[bm.i], L.s.q[bm.i], L.s.x[bm.j], L.s.q[bm.j]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * L.beams.size());
}

void BM_beam_set_accumulate(benchmark::State& st) {
  omp_set_num_threads(1);
  Lattice L = make_lattice(st.range(0), st.range(0));
  bonds::BeamSet set(L.beams, L.s);  // stiffness_proportional, schreyer_parabola, linear_cohesive
  ForceContext ctx;
  ctx.dt = 1e-5;
  for (auto _ : st) {
    set.accumulate(ctx, L.s);
    benchmark::DoNotOptimize(L.s.force.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * set.size());
}

}  // namespace

BENCHMARK(BM_beam_kernel_bare)->Arg(32)->Arg(128);
BENCHMARK(BM_beam_set_accumulate)->Arg(32)->Arg(128);
BENCHMARK_MAIN();
