// Rung `io` — result files, checkpoints and resume.
//
// Claims:
//  (1) A completed run leaves exactly RESULT.h5 (+ RESULT.xdmf): /meta with the layout version and the resolved
//      case text (which reads back to the same case), /series with equal-length datasets each carrying a unit,
//      /snapshots/<k> with x (N×3), q (N×4), v, omega, vertices at the sampling times, /shapes, and an XDMF file
//      that references every snapshot; no ".part" and no checkpoint remain.
//  (2) A refused case (bad value, or dt above the stable-step estimate) writes nothing at all.
//  (3) A run stopped after step k (test hook = what SIGINT does) leaves a complete checkpoint and RESULT.h5.part
//      but no RESULT.h5; resuming from the checkpoint gives a result whose every /series, /snapshots and
//      /shapes dataset is BIT-IDENTICAL to an uninterrupted run with the same thread count (2 here), for stops
//      inside and on sampling intervals and with periodic checkpoints on.
//      A System force term with a history (test term below) is restored from its checkpoint blob: without
//      the restore the resumed run differs (checked), with it the result is bit-identical.
//  (5) An InstabilityError (a test term that turns the force non-finite after step 150; the guard checks
//      every 100 steps) ends the run with Status::unstable, a checkpoint of the last good state (step 100) whose
//      series stop at that state, no result file and the ".part" kept.
//  (4) A resume that changes the case (other than run.duration / threads / checkpoint settings) is refused with
//      the key named.
// Reference: an uninterrupted run of the same case (the oracle is the code itself: restart must be exact).
// Tolerance: none — equality of doubles (==), since checkpoints store IEEE float64 and the Simulation's
// restart does not re-evaluate forces.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"
#include "io/run_driver.hpp"
#include "core/force_term.hpp"
#include "scene/scene_builder.hpp"

using namespace ridgedem;
namespace fs = std::filesystem;
namespace h5 = ridgedem::io::h5;

namespace {

// Three bodies: a free floating box released off equilibrium and spinning (heave, drag, rotation), a kinematic
// box and a fixed prism. 0.3 s at dt = 1 ms = 300 steps; series every 10 ms, snapshots every 50 ms.
const char* kCase = R"(
[run]
dt = 1e-3
duration = 0.3

[[body]]
name = "floater"
shape = "box"
size = [1.0, 0.6, 0.4]
position = [0.0, 0.0, -0.05]
orientation_axis = [1.0, 1.0, 0.0]
orientation_angle = 10.0
velocity = [0.1, 0.0, 0.2]
angular_velocity = [0.3, -0.2, 0.5]

[[body]]
shape = "box"
size = [0.5, 0.5, 0.5]
position = [5.0, 0.0, 0.0]
velocity = [-0.05, 0.0, 0.0]
motion = "kinematic"

[[body]]
shape = "prism"
polygon = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.8]]
thickness = 0.3
position = [-4.0, 0.0, 0.0]
motion = "fixed"

[output]
series_interval = 0.01
snapshot_interval = 0.05
checkpoint_wall_interval = 0.0
)";

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("ridgedem_io_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  static int& counter() { static int c = 0; return c; }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> e;
    for (const auto& d : fs::directory_iterator(path)) e.push_back(d.path().filename().string());
    std::sort(e.begin(), e.end());
    return e;
  }
};

std::string write_case(const TempDir& d, const std::string& text, const std::string& name = "case.toml") {
  std::ofstream(d.file(name)) << text;
  return d.file(name);
}

io::RunOptions options(const std::string& case_path, const std::string& out, std::vector<std::string> sets = {}) {
  io::RunOptions o;
  o.case_path = case_path;
  o.out_path = out;
  o.overrides = std::move(sets);
  o.threads = 2;
  return o;
}

/// Every dataset below `group` (recursively) as name -> doubles.
void collect(hid_t file, const std::string& group, std::map<std::string, std::vector<double>>& out) {
  for (const auto& name : h5::list(file, group)) {
    const std::string p = group + "/" + name;
    H5O_info_t info;
    H5Oget_info_by_name(file, p.c_str(), &info, H5P_DEFAULT);
    if (info.type == H5O_TYPE_GROUP) collect(file, p, out);
    else out[p] = h5::read_dataset<double>(file, p);
  }
}

std::map<std::string, std::vector<double>> datasets(const std::string& path) {
  h5::Id f = h5::open_file(path);
  std::map<std::string, std::vector<double>> out;
  for (const char* g : {io::layout::kSeries, io::layout::kSnapshots, io::layout::kShapes}) collect(f, g, out);
  return out;
}

void require_identical(const std::string& a, const std::string& b) {
  const auto da = datasets(a), db = datasets(b);
  REQUIRE(da.size() == db.size());
  for (const auto& [name, va] : da) {
    INFO(name);
    REQUIRE(db.count(name));
    const auto& vb = db.at(name);
    REQUIRE(va.size() == vb.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < va.size(); ++i) mismatches += (va[i] != vb[i]);
    CHECK(mismatches == 0);
  }
}

/// A weak horizontal spring on body 0 whose stiffness depends on how often it has been evaluated: a force term
/// with a history that must survive a checkpoint (the count is its history blob).
class CountingSpring final : public ForceTerm {
 public:
  explicit CountingSpring(bool restore = true) : restore_(restore) {}
  std::string name() const override { return "counting_spring"; }
  void accumulate(const ForceContext&, ParticleState& s) override {
    const double k = 2.0 * (1.0 + 0.1 * static_cast<double>(count_ % 7));
    s.force[0].x() -= k * s.x[0].x();
    s.force[0].y() -= k * s.x[0].y();
    ++count_;
  }
  void add_to_ledger(EnergyLedger&) const override {}
  std::vector<std::uint8_t> save_history() const override {
    std::vector<std::uint8_t> b(sizeof count_);
    std::memcpy(b.data(), &count_, sizeof count_);
    return b;
  }
  void restore_history(const std::vector<std::uint8_t>& b) override {
    if (restore_ && b.size() == sizeof count_) std::memcpy(&count_, b.data(), sizeof count_);
  }

 private:
  std::int64_t count_ = 0;
  bool restore_;
};

/// Makes the force on body 0 non-finite from step `from` on.
class Blowup final : public ForceTerm {
 public:
  explicit Blowup(std::int64_t from) : from_(from) {}
  std::string name() const override { return "blowup"; }
  void accumulate(const ForceContext& ctx, ParticleState& s) override {
    if (ctx.step >= from_) s.force[0].z() = std::numeric_limits<double>::quiet_NaN();
  }
  void add_to_ledger(EnergyLedger&) const override {}

 private:
  std::int64_t from_;
};

}  // namespace

TEST_CASE("a completed run writes a complete, readable result and nothing else", "[io][result]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string out = d.file("result.h5");
  const auto r = io::run_case(options(c, out));
  REQUIRE(r.status == io::RunReport::Status::completed);
  CHECK(r.steps == 300);
  CHECK(d.entries() == std::vector<std::string>{"case.toml", "result.h5", "result.xdmf"});

  h5::Id f = h5::open_file(out);
  h5::Id meta = h5::open_group(f, io::layout::kMeta);
  CHECK(h5::read_attr_int(meta, "layout_version") == io::layout::kLayoutVersion);
  CHECK(h5::read_attr_int(meta, "threads") == 2);
  CHECK(h5::read_attr_uint(meta, "seed") == 0);
  CHECK(h5::read_attr_double(meta, "wall_time_s") >= 0.0);
  CHECK_FALSE(h5::read_attr_string(meta, "commit").empty());
  CHECK(h5::read_attr_string(meta, "case_name") == fs::path(d.path).filename().string());
  const std::string text = h5::read_attr_string(meta, "case_text");
  const auto orig = io::read_case_file(c);
  const auto back = io::read_case_text(text, "<meta>", d.path.string());
  CHECK(io::first_difference(orig.values, back.values).empty());

  std::vector<hsize_t> dims;
  const auto time = h5::read_dataset<double>(f, "/series/time", &dims);
  REQUIRE(time.size() == 31);  // t = 0, 0.01, ..., 0.3
  CHECK(time.front() == 0.0);
  CHECK(time.back() == Approx(0.3).margin(1e-12));  // 300 sums of dt: round-off only
  for (const auto& name : h5::list(f, io::layout::kSeries)) {
    INFO(name);
    CHECK(h5::read_dataset<double>(f, std::string("/series/") + name).size() == time.size());
    h5::Id ds(H5Dopen2(f, (std::string("/series/") + name).c_str(), H5P_DEFAULT));
    CHECK_FALSE(h5::read_attr_string(ds, "unit").empty());
  }
  const auto snaps = h5::read_dataset<double>(f, "/snapshots/times");
  REQUIRE(snaps.size() == 7);  // t = 0, 0.05, ..., 0.3
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    const std::string g = "/snapshots/" + std::to_string(k);
    h5::Id grp = h5::open_group(f, g);
    CHECK(h5::read_attr_double(grp, "time") == snaps[k]);
    h5::read_dataset<double>(f, g + "/x", &dims);
    CHECK(dims == std::vector<hsize_t>{3, 3});
    h5::read_dataset<double>(f, g + "/q", &dims);
    CHECK(dims == std::vector<hsize_t>{3, 4});
    h5::read_dataset<double>(f, g + "/omega", &dims);
    CHECK(dims == std::vector<hsize_t>{3, 3});
    h5::read_dataset<double>(f, g + "/vertices", &dims);
    CHECK(dims == std::vector<hsize_t>{8 + 8 + 6, 3});
  }
  // the kinematic body moves with its prescribed velocity
  const auto x_end = h5::read_dataset<double>(f, "/snapshots/6/x");
  CHECK(x_end[3] == Approx(5.0 - 0.05 * 0.3).margin(1e-12));
  const auto shape_of_body = h5::read_dataset<std::int32_t>(f, "/shapes/shape_of_body");
  CHECK(shape_of_body.size() == 3);
  CHECK(h5::read_dataset<std::int64_t>(f, "/shapes/face_body").size() == 6 + 6 + 5);

  std::ifstream x(d.file("result.xdmf"));
  std::stringstream ss;
  ss << x.rdbuf();
  const std::string xdmf = ss.str();
  for (std::size_t k = 0; k < snaps.size(); ++k)
    CHECK(xdmf.find("result.h5:/snapshots/" + std::to_string(k) + "/vertices") != std::string::npos);
  CHECK(xdmf.find("TopologyType=\"Mixed\" NumberOfElements=\"17\"") != std::string::npos);
}

TEST_CASE("a refused case writes nothing", "[io][result]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string out = d.file("result.h5");
  CHECK_THROWS_AS(io::run_case(options(c, out, {"run.duration=-1"})), InputError);
  CHECK_THROWS_AS(io::run_case(options(c, out, {"body[0].colour=1"})), InputError);
  // dt far above the heave mode's stable step (~0.4 s): refused by the integrator before any output
  try {
    io::run_case(options(c, out, {"run.dt=2.0", "run.duration=10"}));
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "run.dt");
  }
  CHECK(d.entries() == std::vector<std::string>{"case.toml"});
}

TEST_CASE("an interrupted run resumes bit for bit", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string ref = d.file("reference.h5");
  REQUIRE(io::run_case(options(c, ref)).status == io::RunReport::Status::completed);

  // stop inside a sampling interval (137), on a series sample (150) and on a snapshot (250), with and
  // without periodic checkpoints
  for (const auto& [k, every] : std::vector<std::pair<int, int>>{{137, 0}, {150, 0}, {250, 40}, {1, 0}}) {
    DYNAMIC_SECTION("stop after step " << k << ", checkpoint_every " << every) {
      const std::string out = d.file("run.h5");
      const std::string sets = "output.checkpoint_every=" + std::to_string(every);
      auto o = options(c, out, {sets});
      o.interrupt_after_steps = k;
      const auto r1 = io::run_case(o);
      REQUIRE(r1.status == io::RunReport::Status::interrupted);
      CHECK(r1.steps == k);
      CHECK_FALSE(fs::exists(out));
      CHECK(fs::exists(out + ".part"));
      REQUIRE(fs::exists(r1.checkpoint_path));
      CHECK(r1.checkpoint_path == io::default_checkpoint_path(out));
      const auto cp = io::read_checkpoint(r1.checkpoint_path);
      CHECK(cp.sim.step == k);
      CHECK(cp.threads == 2);

      auto o2 = options(c, out, {sets});
      o2.resume_path = r1.checkpoint_path;
      const auto r2 = io::run_case(o2);
      REQUIRE(r2.status == io::RunReport::Status::completed);
      CHECK(r2.steps == 300);
      CHECK(fs::exists(out));
      CHECK_FALSE(fs::exists(out + ".part"));
      CHECK_FALSE(fs::exists(r1.checkpoint_path));
      require_identical(out, ref);
      fs::remove(out);
      fs::remove(io::ResultWriter::xdmf_path(out));
    }
  }
}

TEST_CASE("a resume must continue the same case", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string out = d.file("run.h5");
  auto o = options(c, out);
  o.interrupt_after_steps = 100;
  const auto r1 = io::run_case(o);
  REQUIRE(r1.status == io::RunReport::Status::interrupted);

  auto o2 = options(c, out, {"body[0].density=900"});
  o2.resume_path = r1.checkpoint_path;
  try {
    io::run_case(o2);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "body[0].density");
  }
  auto o3 = options(c, d.file("elsewhere.h5"));
  o3.resume_path = r1.checkpoint_path;
  CHECK_THROWS_AS(io::run_case(o3), InputError);
  CHECK_FALSE(fs::exists(d.file("elsewhere.h5")));

  // extending the duration is allowed and continues the same trajectory
  auto o4 = options(c, out, {"run.duration=0.35"});
  o4.resume_path = r1.checkpoint_path;
  const auto r4 = io::run_case(o4);
  REQUIRE(r4.status == io::RunReport::Status::completed);
  CHECK(r4.steps == 350);
}

TEST_CASE("force-term histories are checkpointed and restored", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string ref = d.file("reference.h5");
  auto o = options(c, ref);
  o.add_terms = [](integrate::System& s) { s.terms.push_back(std::make_unique<CountingSpring>()); };
  REQUIRE(io::run_case(o).status == io::RunReport::Status::completed);

  for (const bool restore : {true, false}) {
    DYNAMIC_SECTION("restore " << restore) {
      const std::string out = d.file("run.h5");
      auto o1 = options(c, out);
      o1.add_terms = o.add_terms;
      o1.interrupt_after_steps = 123;
      const auto r1 = io::run_case(o1);
      REQUIRE(r1.status == io::RunReport::Status::interrupted);
      const auto cp = io::read_checkpoint(r1.checkpoint_path);
      REQUIRE(cp.terms.size() == 1);
      CHECK(cp.terms[0].name == "counting_spring");
      auto o2 = options(c, out);
      o2.add_terms = [restore](integrate::System& s) { s.terms.push_back(std::make_unique<CountingSpring>(restore)); };
      o2.resume_path = r1.checkpoint_path;
      REQUIRE(io::run_case(o2).status == io::RunReport::Status::completed);
      const auto a = datasets(out), b = datasets(ref);
      if (restore) {
        require_identical(out, ref);
      } else {
        CHECK(a.at("/snapshots/6/x") != b.at("/snapshots/6/x"));  // the oracle can tell a lost history
      }
    }
  }
}

TEST_CASE("an instability leaves a checkpoint of the last good state and no result", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string out = d.file("run.h5");
  auto o = options(c, out);
  o.add_terms = [](integrate::System& s) { s.terms.push_back(std::make_unique<Blowup>(150)); };
  const auto r = io::run_case(o);
  REQUIRE(r.status == io::RunReport::Status::unstable);
  INFO(r.message);
  CHECK(r.message.find("last good state") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(fs::exists(out + ".part"));
  REQUIRE(fs::exists(r.checkpoint_path));
  const auto cp = io::read_checkpoint(r.checkpoint_path);
  CHECK(cp.reason == "instability");
  CHECK(cp.sim.step == 100);
  for (const auto& x : cp.state.force) CHECK(std::isfinite(x.z()));
  REQUIRE(!cp.series.empty());
  CHECK(cp.series.front().values.size() == 11);  // t = 0 .. 0.1
  CHECK(cp.series.front().values.back() <= cp.sim.time);
  CHECK(cp.snapshot_times.size() == 3);          // t = 0, 0.05, 0.1
}

TEST_CASE("bodies are placed by anchor and orientation (box, prism, OBJ)", "[io][scene]") {
  // Exact placement: world = position + R (p - a), a = centroid or the shape's own origin; the OBJ holds two
  // unit cubes, the second at x in [2, 3] (centroid (2.5, 0.5, 0.5)). Tolerance 1e-14: a few rotations of O(1)
  // numbers in double precision.
  TempDir d;
  std::ofstream(d.file("cubes.obj")) << R"(o cubeA
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
o cubeB
v 2 0 0
v 3 0 0
v 3 1 0
v 2 1 0
v 2 0 1
v 3 0 1
v 3 1 1
v 2 1 1
f 9 12 11 10
f 13 14 15 16
f 9 10 14 13
f 10 11 15 14
f 11 12 16 15
f 12 9 13 16
)";
  const std::string text = R"(
[run]
duration = 0.1
[[body]]
shape = "obj"
obj_file = "cubes.obj"
obj_object = "cubeB"
anchor = "origin"
position = [0.0, 0.0, -0.5]
[[body]]
shape = "obj"
obj_file = "cubes.obj"
obj_object = "cubeB"
position = [1.0, 2.0, 3.0]
[[body]]
shape = "box"
size = [2.0, 1.0, 0.5]
anchor = "origin"
position = [0.0, 0.0, 1.0]
orientation_axis = [0.0, 0.0, 1.0]
orientation_angle = 90.0
[[body]]
shape = "prism"
polygon = [[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]]
thickness = 0.5
anchor = "origin"
orientation_axis = [0.0, 0.0, 1.0]
orientation_angle = 180.0
density = 1000.0
)";
  const auto spec = io::read_case_text(text, "<test>", d.path.string());
  const auto built = scene::build_scene(spec);
  const auto& s = built.system.state;
  REQUIRE(s.size() == 4);
  CHECK((s.x[0] - Vec3(2.5, 0.5, 0.0)).norm() < 1e-14);
  CHECK((s.x[1] - Vec3(1.0, 2.0, 3.0)).norm() < 1e-14);
  CHECK((s.x[2] - Vec3(0.0, 0.0, 1.0)).norm() < 1e-14);
  CHECK((s.x[3] - Vec3(-1.0, -1.0, 0.0)).norm() < 1e-14);  // centroid (1, 1) rotated by 180 degrees
  CHECK(s.mass[3] == Approx(1000.0 * 4.5 * 0.5).epsilon(1e-14));
  // the posed box spans 1 m in x and 2 m in y after the 90-degree turn
  const auto box = built.system.shapes->body[2].transformed(Pose{s.x[2], s.q[2]}).aabb();
  CHECK((box.hi - box.lo - Vec3(1.0, 2.0, 0.5)).norm() < 1e-14);
  CHECK(built.bodies[2].draft_estimate == Approx(0.93 * 0.5).epsilon(1e-14));
  // an OBJ file with two objects needs obj_object
  try {
    scene::build_scene(io::read_case_text(text, "<test>", d.path.string(), {"body[1].obj_object=\"\""}));
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "body[1].obj_object");
  }
}
