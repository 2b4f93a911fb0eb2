// Rung `io` — generic [[floe]] case sections and the beam data of the result file (issue 4).
//
// Claims:
//  (1) Placement. A [[floe]] table builds the tessellated, bonded floe of scene/floe_builder.hpp in the floe's
//      own frame and places it by world = position + R(axis, angle) · own: a floe turned 90° about z and moved
//      has every cell centroid at exactly that image of the unturned floe's centroids (the same seed gives the
//      same tessellation). Reference: the rotation applied by hand; tolerance 1e-12 m on metre-sized floes
//      (a handful of round-offs in the polyhedral centroid of a posed prism, far below any physical scale).
//  (2) Waterline convention. The floe's own z is measured from the waterline of the floe floating at rest
//      (bottom at −ρ_i/ρ_w h), so position.z = water.level gives a floe in exact hydrostatic equilibrium: after
//      0.1 s the fastest cell moves slower than 1e-9 m/s. Reference: Archimedes (each prism's submerged volume
//      A·ρ_i/ρ_w·h displaces its own weight). Tolerance: the residual is round-off (≈1e-16 g per step × 1400
//      steps ≈ 1e-12 m/s); 1e-9 leaves room for the floating-point buoyancy clip, while a wrong convention
//      (origin at the bottom: 7 % of h out of equilibrium) accelerates the cells by ≈ 0.6 m/s² within the first
//      step and fails by many orders of magnitude.
//  (3) Kinematic floe. motion = "kinematic" moves every cell with `velocity`: a rigid motion, so the
//      co-rotational beams store only round-off energy (< 1e-12 J; a cell left behind would store ~J) and none
//      fails, and every cell is displaced by v·t (to 1e-12 m). With no free body nothing limits the step, so
//      dt = "auto" is refused with a clear error, and the instability guard's round-off floor includes the
//      prescribed bodies' kinetic energy (a kinematic floe's ~1e-21 J of beam round-off is not an instability).
//  (4) Result file. A floe driven into a fixed pier writes /beams (one row per beam: nodes, L0, section, initial
//      face centroid, floe index) and, in every snapshot, beam_state (B entries in {0, 1, 2}, never decreasing:
//      a beam does not heal) and beam_damage (in [0, 1]); the final snapshot's broken count equals the last
//      n_broken of /series and the number of "broken" events in /failures. The floe breaks against the pier
//      (n_broken > 0): the test fails if the contact or the failure pipeline is not wired for [[floe]] cases.
//  (5) Bad input names the key: floes with different beam models or damping ratios, [[floe]] beside [ridging],
//      contact.stiffness = "auto" with bodies only, a floe denser than the water, an unknown floe key, a floe
//      narrower than one cell.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"
#include "run/run_case.hpp"
#include "integrate/simulation.hpp"
#include "scene/scene_builder.hpp"

using namespace ridgedem;
namespace fs = std::filesystem;
namespace h5 = ridgedem::io::h5;

namespace {

std::string floe_case(const std::string& floe_extra, const std::string& extra = "", double duration = 0.1) {
  return R"(
[run]
dt = "auto"
duration = )" + std::to_string(duration) + R"(
seed = 5

[[floe]]
name = "f"
length = 1.2
width = 0.8
thickness = 0.1
cell_size = 0.15
E = 27e6
sigma_f = 10e3
)" + floe_extra + "\n" + extra;
}

scene::CaseSpec spec_of(const std::string& text) { return io::read_case_text(text, "<test>", ""); }

std::string key_of_error(const std::string& text) {
  try {
    scene::build_scene(spec_of(text));
  } catch (const InputError& e) {
    return e.key;
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a [[floe]] is placed by position and axis-angle orientation", "[io][floe]") {
  const scene::BuiltScene a = scene::build_scene(spec_of(floe_case("")));
  const scene::BuiltScene b = scene::build_scene(
      spec_of(floe_case("position = [3.0, -1.0, 0.0]\norientation_axis = [0.0, 0.0, 1.0]\norientation_angle = 90.0")));
  REQUIRE(a.floes.size() == 1);
  REQUIRE(a.system.state.size() == a.floes[0].particles.size());
  REQUIRE(a.system.state.size() == b.system.state.size());
  REQUIRE(a.floes[0].n_beams > a.system.state.size());  // a connected lattice: more beams than cells
  REQUIRE(a.interactions.beams != nullptr);
  REQUIRE(a.interactions.beams->size() == a.floes[0].n_beams);
  const Quat r(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));
  double err = 0.0;
  for (std::size_t i = 0; i < a.system.state.size(); ++i)
    err = std::max(err, (b.system.state.x[i] - (Vec3(3.0, -1.0, 0.0) + r * a.system.state.x[i])).norm());
  INFO("max centroid placement error " << err << " m");
  CHECK(err < 1e-12);
  // The lattice is the same: equal beam lengths.
  for (std::size_t k = 0; k < a.interactions.beams->size(); ++k)
    REQUIRE(std::abs(a.interactions.beams->beam(k).L0 - b.interactions.beams->beam(k).L0) < 1e-12);
}

TEST_CASE("a [[floe]] at position.z = water.level floats in equilibrium", "[io][floe]") {
  const scene::CaseSpec spec = spec_of(floe_case("position = [0.0, 0.0, 0.25]", "[water]\nlevel = 0.25\n"));
  scene::BuiltScene built = scene::build_scene(spec);
  integrate::Simulation sim(std::move(built.system), scene::simulation_params(spec));
  while (sim.time() < 0.1) sim.step();
  double vmax = 0.0;
  for (std::size_t i = 0; i < sim.system().state.size(); ++i) vmax = std::max(vmax, sim.velocity(i).norm());
  INFO("steps " << sim.step_index() << ", fastest cell " << vmax << " m/s");
  CHECK(vmax < 1e-9);
  // The draft itself: bottom at z_w − ρ_i/ρ_w h.
  double zmin = 1e9;
  for (const auto& w : sim.system().shapes->world) zmin = std::min(zmin, w.aabb().lo.z());
  CHECK(std::abs(zmin - (0.25 - 0.93 * 0.1)) < 1e-12);
}

TEST_CASE("a kinematic [[floe]] moves rigidly and breaks nothing", "[io][floe]") {
  // No free body: nothing limits the step, so "auto" is refused (checked) and a step is given.
  std::string text = floe_case("motion = \"kinematic\"\nvelocity = [0.5, 0.2, 0.0]");
  CHECK_THROWS_AS(integrate::Simulation(scene::build_scene(spec_of(text)).system,
                                        scene::simulation_params(spec_of(text))),
                  InputError);
  text.replace(text.find("dt = \"auto\""), std::string("dt = \"auto\"").size(), "dt = 1e-4");
  const scene::CaseSpec spec = spec_of(text);
  scene::BuiltScene built = scene::build_scene(spec);
  const std::vector<Vec3> x0 = built.system.state.x;
  bonds::BeamSet* beams = built.interactions.beams;
  integrate::Simulation sim(std::move(built.system), scene::simulation_params(spec));
  while (sim.time() < 0.05) sim.step();
  double err = 0.0;
  for (std::size_t i = 0; i < x0.size(); ++i)
    err = std::max(err, (sim.system().state.x[i] - (x0[i] + sim.time() * Vec3(0.5, 0.2, 0.0))).norm());
  CHECK(err < 1e-12);
  CHECK(beams->events().empty());
  // Round-off only: cells drift apart by ~1e-14 m over 500 steps, i.e. k_ax d² ≈ 2.7e6 N/m × 1e-28 m² per beam;
  // any real relative motion (a cell not following the prescribed velocity) stretches beams by ~v t ≈ cm, J.
  INFO("beam elastic energy " << beams->elastic_energy() << " J");
  CHECK(beams->elastic_energy() < 1e-12);
}

TEST_CASE("a floe driven into a fixed pier: /beams, beam states in snapshots, failures", "[io][floe]") {
  const fs::path dir = fs::temp_directory_path() / ("ridgedem_floe_case_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path case_path = dir / "case.toml";
  {
    std::ofstream o(case_path);
    o << floe_case("position = [-1.25, -0.4, 0.0]\nvelocity = [0.4, 0.0, 0.0]",
                   "[[body]]\nshape = \"box\"\nsize = [0.2, 0.2, 0.6]\nmotion = \"fixed\"\n\n[output]\n"
                   "series_interval = 0.01\nsnapshot_interval = 0.05\nxdmf = false\nvertices = false\n",
                   0.5);
  }
  run::RunOptions opt;
  opt.case_path = case_path.string();
  opt.out_path = (dir / "r.h5").string();
  opt.threads = 2;
  const run::RunReport rep = run::run_case(opt);
  INFO(rep.message);
  REQUIRE(rep.status == run::RunReport::Status::completed);

  h5::Id f = h5::open_file(opt.out_path);
  h5::Id beams = h5::open_group(f, io::layout::kBeams);
  const auto bi = h5::read_dataset<double>(beams, "i");
  const std::size_t nb = bi.size();
  REQUIRE(nb > 100);
  std::vector<hsize_t> dims;
  const auto x0 = h5::read_dataset<double>(beams, "x0", &dims);
  REQUIRE(dims == std::vector<hsize_t>{nb, 3});
  for (const double L : h5::read_dataset<double>(beams, "L0")) REQUIRE(L > 0.0);

  h5::Id snaps = h5::open_group(f, io::layout::kSnapshots);
  const std::int64_t ns = h5::read_attr_int(snaps, "count");
  REQUIRE(ns >= 10);
  std::vector<std::uint8_t> prev(nb, 0);
  std::size_t broken_last = 0;
  for (std::int64_t k = 0; k < ns; ++k) {
    h5::Id g = h5::open_group(snaps, std::to_string(k));
    const auto st = h5::read_dataset<std::uint8_t>(g, "beam_state");
    const auto dmg = h5::read_dataset<double>(g, "beam_damage");
    REQUIRE(st.size() == nb);
    REQUIRE(dmg.size() == nb);
    broken_last = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      REQUIRE(st[b] <= 2);
      REQUIRE(st[b] >= prev[b]);  // no healing
      REQUIRE((dmg[b] >= 0.0 && dmg[b] <= 1.0));
      broken_last += st[b] == 2;
    }
    prev = st;
  }
  h5::Id series = h5::open_group(f, io::layout::kSeries);
  const auto n_broken = h5::read_dataset<double>(series, "n_broken");
  const auto n_contacts = h5::read_dataset<double>(series, "n_contacts");
  INFO("broken at the end: " << broken_last << " of " << nb << " beams");
  CHECK(broken_last > 0);
  CHECK(n_broken.back() == static_cast<double>(broken_last));
  double max_contacts = 0.0;
  for (double c : n_contacts) max_contacts = std::max(max_contacts, c);
  CHECK(max_contacts > 0.0);
  h5::Id fail = h5::open_group(f, io::layout::kFailures);
  const auto kind = h5::read_dataset<double>(fail, "kind");
  std::size_t broken_events = 0;
  for (double k : kind) broken_events += k == 1.0;
  CHECK(broken_events == broken_last);
  CHECK(!h5::exists(fail, "delta"));  // delta = v t is a ridging quantity
  f = h5::Id();
  fs::remove_all(dir);
}

TEST_CASE("bad [[floe]] input is refused naming the key", "[io][floe]") {
  const std::string two = floe_case("") + R"(
[[floe]]
length = 1.0
width = 1.0
thickness = 0.1
position = [0.0, 3.0, 0.0]
E = 27e6
sigma_f = 10e3
)";
  CHECK(key_of_error(two) == "(no error)");
  CHECK(key_of_error(two + "damping_ratio = 0.5\n") == "floe[1].damping_ratio");
  CHECK(key_of_error(two + "softening = \"brittle\"\n") == "floe[1].softening");
  CHECK(key_of_error(floe_case("density = 1000.0")) == "floe[0].density");
  CHECK(key_of_error(floe_case("lenght = 1.0")) == "floe[0].lenght");
  std::string wide_cells = floe_case("");
  wide_cells.replace(wide_cells.find("cell_size = 0.15"), 16, "cell_size = 0.90");
  CHECK(key_of_error(wide_cells) == "floe[0].width");  // width 0.8 m < one cell of 0.9 m
  CHECK(key_of_error(floe_case("", "[ridging]\nh = 0.1\nfloe_length = 2.0\nfloe_width = 1.0\nvelocity = 0.1\n"
                                   "rigid_length = 2.0\nside_gap = 0.01\n[ice]\nE = 27e6\nsigma_f = 10e3\n")) == "floe");
  const std::string bodies_only = R"(
[run]
duration = 0.1
dt = 1e-4
[[body]]
shape = "box"
size = [1.0, 1.0, 1.0]
[contact]
friction = 0.5
)";
  CHECK(key_of_error(bodies_only) == "contact.stiffness");
  CHECK(key_of_error(bodies_only + "stiffness = 1e8\n") == "contact.a_ref");
  CHECK(key_of_error(bodies_only + "stiffness = 1e8\nlaw = \"volume_linear\"\n") == "(no error)");
}
