#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include "floe/floe_fixtures.hpp"
using namespace ridgedem;
using namespace ridgedem::verify::floe;
TEST_CASE("explore moduli") {
  bonds::BeamMaterial mat; mat.E = 1e9; mat.nu = 0.3;
  const double h = 1.0;
  for (double dd : {1.5, 1.0}) for (double Wc : {8.0}) for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    auto t0 = std::chrono::steady_clock::now();
    const double d = dd; Patch p = make_patch(3 * Wc * d, Wc * d, h, d, seed, mat, -0.5 * h);
    auto t1 = std::chrono::steady_clock::now(); std::printf("tess %.2f s, %zu cells\n", std::chrono::duration<double>(t1 - t0).count(), p.sys.state.size()); std::fflush(stdout);
    auto T = measure_tension(p, 1e5);
    auto t2 = std::chrono::steady_clock::now();
    auto B = measure_bending(p, 1e5);
    auto t3 = std::chrono::steady_clock::now();
    const double D = mat.E * h * h * h / (12 * (1 - 0.09));
    std::printf("W=%g cells=%zu beams=%zu dmean=%.3f rear=%zu front=%zu | E/E=%.4f nu=%.3f it=%lld conv=%d res=%.2e | EI/EI=%.4f nub=%.3f D/D=%.4f it=%lld conv=%d | t %.2f %.2f %.2f\n",
      Wc, p.sys.state.size(), p.floe.beams.size(), p.floe.tessellation.stats.mean_neighbour_distance, p.rear.size(), p.front.size(),
      T.E_eff / mat.E, T.nu_eff, (long long)T.dr.iterations, T.dr.converged, T.dr.residual / T.dr.reference,
      B.EI_eff / (mat.E * p.W * h * h * h / 12), B.nu_b, B.D_eff / D, (long long)B.dr.iterations, B.dr.converged,
      std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(), std::chrono::duration<double>(t3 - t2).count()); std::fflush(stdout);
  }
}
