// needs: overlap integrate
// temporary diagnostic (removed before the report)
#include <catch2/catch.hpp>
#include <cstdio>
#include <omp.h>
#include "voronoi_box_scene.hpp"
using namespace ridgedem;
using namespace ridgedem::verify;
TEST_CASE("diag") {
  const std::string obj = std::string(RIDGEDEM_SHARED_DIR) + "/bench/voronoi-box-512.obj";
  std::vector<std::vector<double>> rec[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    auto vb = make_voronoi_box(obj, voronoi_box_params());
    auto* cm = vb.contact;
    // before the Simulation: forces of one evaluation
    integrate::Simulation sim(std::move(vb.sys), sim_params(1e-4));
    for (int k = 0; k < 100; ++k) {
      std::vector<double> r;
      for (const auto& c : cm->history().records()) { r.push_back(c.f_n); r.push_back(c.volume); r.push_back(c.f_t.x()); }
      for (const auto& f : sim.system().state.force) r.push_back(f.x());
      for (const auto& x : sim.system().state.x) r.push_back(x.x());
      rec[t].push_back(r);
      sim.step();
    }
  }
  for (int k = 0; k < 100; ++k) {
    const auto& a = rec[0][k]; const auto& b = rec[1][k];
    std::size_t first = a.size(); int ndiff = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) if (a[i] != b[i]) { if (first == a.size()) first = i; ++ndiff; }
    if (ndiff) std::printf("step %d sizes %zu %zu ndiff %d first %zu\n", k, a.size(), b.size(), ndiff, first);
    if (ndiff) { std::printf("  a %.17g b %.17g\n", a[first], b[first]); }
  }
}
