// Rung `regression` — the thickness-law fit of a small committed ensemble stays inside its recorded band.
//
// Claim: re-analysing verification/regression/data/ensemble/*.csv (SYNTHETIC for now; provenance in
// data/README.md) exactly as `ridgedem analyze ... --thickness-ensemble --phase-start 40` does (read with
// io/result_reader, phase II from δ = 40 m at full scale, F̄_II/L per run, GSL fits) reproduces the slope of the
// linear fit and the free exponent with its 95 % interval within the bands of data/thickness_band.csv.
// Why the bands: see the header of thickness_band.csv (deterministic analysis; bands absorb only immaterial
// changes). A failure means the analysis changed materially: find out why, and regenerate the reference only
// with the command in data/README.md and a stated reason.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/ensemble.hpp"
#include "analysis/thickness_law.hpp"
#include "io/result_reader.hpp"

namespace fs = std::filesystem;
using namespace ridgedem;

namespace {
struct Band { double ref, lo, hi; };

std::map<std::string, Band> read_bands(const fs::path& p) {
  std::ifstream in(p);
  REQUIRE(in.good());
  std::map<std::string, Band> b;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::stringstream ss(line);
    std::string name, v;
    std::getline(ss, name, ',');
    Band x{};
    std::getline(ss, v, ','); x.ref = std::stod(v);
    std::getline(ss, v, ','); x.lo = std::stod(v);
    std::getline(ss, v, ','); x.hi = std::stod(v);
    b[name] = x;
  }
  return b;
}
}  // namespace

TEST_CASE("thickness-law fit of the committed ensemble stays in its band", "[regression]") {
  const fs::path dir = fs::path(RIDGEDEM_SOURCE_DIR) / "verification/regression/data";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir / "ensemble"))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() == 8);
  std::vector<double> h, q;
  for (const auto& f : files) {
    const auto d = io::read_result(f.string());
    analysis::ForceRecord r;
    r.meta.set = d.meta.set;
    r.meta.lambda = d.meta.lambda;
    r.meta.h = d.meta.h;
    r.meta.L = d.meta.ridge_length;
    r.meta.source = f.string();
    r.delta = d.series.at("delta").values;
    r.F = d.series.at("F").values;
    REQUIRE(d.meta.lambda == 10.0);  // full-scale records: the paper's windows apply unscaled
    analysis::PhaseOptions opt = analysis::paper_phase_options(1.0);
    opt.fixed_start = 40.0;
    const auto p = analysis::thickness_point(r, opt);
    h.push_back(p.h);
    q.push_back(p.q);
  }
  const auto fit = analysis::fit_thickness_law(h, q, 0.95);
  const auto band = read_bands(dir / "thickness_band.csv");
  auto check = [&](const std::string& name, double v) {
    INFO(name << " = " << v << ", band [" << band.at(name).lo << ", " << band.at(name).hi << "], reference "
              << band.at(name).ref << "; " << fit.verdict);
    CHECK(v >= band.at(name).lo);
    CHECK(v <= band.at(name).hi);
  };
  check("slope", fit.linear.a);
  check("intercept", fit.linear.b);
  check("exponent", fit.power.exponent);
  check("exponent_lo", fit.power.exponent_lo);
  check("exponent_hi", fit.power.exponent_hi);
}
