// Rung `io` — result files, checkpoints and resume.
//
// Claims:
//  (1) A completed run leaves exactly RESULT.h5 (+ RESULT.xdmf): /meta with the layout version and the resolved
//      case text (which reads back to the same case), /series with equal-length datasets each carrying a unit,
//      /snapshots/<k> with x (N×3), q (N×4), v, omega, vertices at the sampling times, /shapes, and an XDMF file
//      that references every snapshot; no ".part" and no checkpoint remain.
//  (2) A refused case (bad value, or dt above the stable-step estimate) writes nothing at all.
//  (3) A run stopped after step k (test hook = what SIGINT and the wall budget do) leaves a complete checkpoint
//      and nothing else; resuming from the checkpoint gives a result whose every /series, /snapshots and
//      /shapes dataset is BIT-IDENTICAL to an uninterrupted run with the same thread count (2 here), for stops
//      inside and on sampling intervals and with periodic checkpoints on.
//      A System force term with a history (test term below) is restored from its checkpoint blob: without
//      the restore the resumed run differs (checked), with it the result is bit-identical.
//  (5) An InstabilityError (a test term that turns the force non-finite after step 150; the guard checks
//      every 100 steps) ends the run with Status::unstable, a checkpoint of the last good state (step 100) in
//      CP.unstable.h5 whose series stop at that state, no result file, and the last regular checkpoint kept.
//  (6) The checkpoint alone continues the run: moved to another folder with nothing else, resumed without the
//      case file into a result in a third folder, in three chunks, the result is bit-identical; the resolved
//      case (with the --set overrides of the first chunk) is in the checkpoint, so the continuation ends at the
//      original end. A damaged checkpoint (bytes overwritten inside a dataset) is refused.
//  (7) Paths and threads are checked before anything runs: --out naming the case file, another non-result file
//      or a directory, a checkpoint folder that does not exist, a thread count out of range (the same rule for
//      --threads and run.threads) are refused with the key named and nothing written.
//  (4) A resume that changes the case (other than run.duration / threads / checkpoint settings) is refused with
//      the key named.
//  (8) A resume may change the step (run.dt, lib/MODEL.md §6): at half the step from t = 0.1 s it runs to the end
//      in 100 + 400 steps, stays finite, and ends within a few times the two steps' own difference of the
//      uninterrupted runs at either step (tolerance below); a step above the estimate without
//      run.allow_unstable and a key that is not safe at a restart (output.snapshot_interval) are refused by name.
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

#include "common/result_compare.hpp"
#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"
#include "core/force_term.hpp"
#include "run/run_case.hpp"
#include "run/run_setup.hpp"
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

run::RunOptions options(const std::string& case_path, const std::string& out, std::vector<std::string> sets = {}) {
  run::RunOptions o;
  o.case_path = case_path;
  o.out_path = out;
  o.overrides = std::move(sets);
  o.threads = 2;
  return o;
}

std::map<std::string, std::vector<double>> datasets(const std::string& path) { return verify::result_datasets(path); }
void require_identical(const std::string& a, const std::string& b) { verify::require_identical_results(a, b); }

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
  const auto r = run::run_case(options(c, out));
  REQUIRE(r.status == run::RunReport::Status::completed);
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
  CHECK_THROWS_AS(run::run_case(options(c, out, {"run.duration=-1"})), InputError);
  CHECK_THROWS_AS(run::run_case(options(c, out, {"body[0].colour=1"})), InputError);
  // dt far above the heave mode's stable step (~0.4 s): refused by the integrator before any output
  try {
    run::run_case(options(c, out, {"run.dt=2.0", "run.duration=10"}));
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
  REQUIRE(run::run_case(options(c, ref)).status == run::RunReport::Status::completed);

  // stop inside a sampling interval (137), on a series sample (150) and on a snapshot (250), with and
  // without periodic checkpoints
  for (const auto& [k, every] : std::vector<std::pair<int, int>>{{137, 0}, {150, 0}, {250, 40}, {1, 0}}) {
    DYNAMIC_SECTION("stop after step " << k << ", checkpoint_every " << every) {
      const std::string out = d.file("run.h5");
      const std::string sets = "output.checkpoint_every=" + std::to_string(every);
      auto o = options(c, out, {sets});
      o.interrupt_after_steps = k;
      const auto r1 = run::run_case(o);
      REQUIRE(r1.status == run::RunReport::Status::unfinished);
      CHECK(r1.steps == k);
      CHECK_FALSE(fs::exists(out));
      CHECK_FALSE(fs::exists(out + ".part"));
      REQUIRE(fs::exists(r1.checkpoint_path));
      CHECK(r1.checkpoint_path == run::default_checkpoint_path(out));
      const auto cp = io::read_checkpoint(r1.checkpoint_path);
      CHECK(cp.sim.step == k);
      CHECK(cp.threads == 2);

      auto o2 = options(c, out, {sets});
      o2.resume_path = r1.checkpoint_path;
      const auto r2 = run::run_case(o2);
      REQUIRE(r2.status == run::RunReport::Status::completed);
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
  const auto r1 = run::run_case(o);
  REQUIRE(r1.status == run::RunReport::Status::unfinished);

  auto o2 = options(c, out, {"body[0].density=900"});
  o2.resume_path = r1.checkpoint_path;
  try {
    run::run_case(o2);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "body[0].density");
  }
  // only run.duration, run.threads and output.checkpoint_* may be set on a resume, and the duration not below
  // the time reached
  auto o3 = options("", out, {"water.density=1020"});
  o3.resume_path = r1.checkpoint_path;
  try {
    run::run_case(o3);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "water.density");
  }
  auto o5 = options("", out, {"run.duration=0.05"});
  o5.resume_path = r1.checkpoint_path;
  try {
    run::run_case(o5);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "run.duration");
  }
  CHECK_FALSE(fs::exists(out));

  // extending the duration is allowed and continues the same trajectory
  auto o4 = options(c, out, {"run.duration=0.35"});
  o4.resume_path = r1.checkpoint_path;
  const auto r4 = run::run_case(o4);
  REQUIRE(r4.status == run::RunReport::Status::completed);
  CHECK(r4.steps == 350);
}

TEST_CASE("a resume may continue with another step", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string coarse = d.file("coarse.h5"), fine = d.file("fine.h5");
  REQUIRE(run::run_case(options(c, coarse)).status == run::RunReport::Status::completed);
  REQUIRE(run::run_case(options(c, fine, {"run.dt=5e-4"})).status == run::RunReport::Status::completed);
  const std::string out = d.file("run.h5");
  auto o = options(c, out);
  o.interrupt_after_steps = 100;
  const auto r1 = run::run_case(o);
  REQUIRE(r1.status == run::RunReport::Status::unfinished);

  for (const std::string& bad : {std::string("output.snapshot_interval=0"), std::string("run.dt=0.5")}) {
    auto ob = options("", out, {bad});
    ob.resume_path = r1.checkpoint_path;
    try {
      run::run_case(ob);
      FAIL("accepted " << bad);
    } catch (const InputError& e) {
      CHECK(e.key == bad.substr(0, bad.find('=')));
    }
  }
  CHECK_FALSE(fs::exists(out));

  auto o2 = options("", out, {"run.dt=5e-4"});
  o2.resume_path = r1.checkpoint_path;
  const auto r2 = run::run_case(o2);
  REQUIRE(r2.status == run::RunReport::Status::completed);
  CHECK(r2.dt == 5e-4);
  CHECK(r2.steps == 100 + 400);
  const auto a = datasets(out), ref_c = datasets(coarse), ref_f = datasets(fine);
  const auto &x = a.at("/snapshots/6/x"), &xc = ref_c.at("/snapshots/6/x"), &xf = ref_f.at("/snapshots/6/x");
  REQUIRE(x.size() == xc.size());
  // Tolerance: the resumed run is the coarse run to t = 0.1 s and a fine one after it, so at t = 0.3 s it lies
  // between the two up to their own difference (second order: |xc - xf| ~ dt^2); 3x that plus 1e-12 m allows
  // for the step change's one-step kink (measured: off = 1.2e-6 m, spread 9.9e-6 m). Without the re-centred
  // half-step velocities the kink is first order: off = 1.2e-4 m (checked once with the shift set to 0).
  double spread = 0.0, off = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    REQUIRE(std::isfinite(x[k]));
    spread = std::max(spread, std::abs(xc[k] - xf[k]));
    off = std::max(off, std::min(std::abs(x[k] - xc[k]), std::abs(x[k] - xf[k])));
  }
  INFO("spread " << spread << " m, off " << off << " m");
  CHECK(spread > 0.0);
  CHECK(off <= 3.0 * spread + 1e-12);
}

TEST_CASE("force-term histories are checkpointed and restored", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const std::string ref = d.file("reference.h5");
  auto o = options(c, ref);
  o.add_terms = [](integrate::System& s) { s.terms.push_back(std::make_unique<CountingSpring>()); };
  REQUIRE(run::run_case(o).status == run::RunReport::Status::completed);

  for (const bool restore : {true, false}) {
    DYNAMIC_SECTION("restore " << restore) {
      const std::string out = d.file("run.h5");
      auto o1 = options(c, out);
      o1.add_terms = o.add_terms;
      o1.interrupt_after_steps = 123;
      const auto r1 = run::run_case(o1);
      REQUIRE(r1.status == run::RunReport::Status::unfinished);
      const auto cp = io::read_checkpoint(r1.checkpoint_path);
      REQUIRE(cp.terms.size() == 1);
      CHECK(cp.terms[0].name == "counting_spring");
      auto o2 = options(c, out);
      o2.add_terms = [restore](integrate::System& s) { s.terms.push_back(std::make_unique<CountingSpring>(restore)); };
      o2.resume_path = r1.checkpoint_path;
      REQUIRE(run::run_case(o2).status == run::RunReport::Status::completed);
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
  auto o = options(c, out, {"output.checkpoint_every=60"});
  o.add_terms = [](integrate::System& s) { s.terms.push_back(std::make_unique<Blowup>(150)); };
  const auto r = run::run_case(o);
  REQUIRE(r.status == run::RunReport::Status::unstable);
  INFO(r.message);
  CHECK(r.message.find("last good state") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(out + ".part"));
  REQUIRE(fs::exists(r.checkpoint_path));
  CHECK(r.checkpoint_path == run::unstable_checkpoint_path(run::default_checkpoint_path(out)));
  const auto cp = io::read_checkpoint(r.checkpoint_path);
  CHECK(cp.reason == "instability");
  CHECK(cp.sim.step == 100);
  for (const auto& x : cp.state.force) CHECK(std::isfinite(x.z()));
  REQUIRE(!cp.record.series.empty());
  CHECK(cp.record.series.front().values.size() == 11);  // t = 0 .. 0.1
  CHECK(cp.record.series.front().values.back() <= cp.sim.time);
  CHECK(cp.record.snapshots.size() == 3);                // t = 0, 0.05, 0.1
  // the last regular checkpoint (step 120) is kept as it was
  const auto regular = io::read_checkpoint(run::default_checkpoint_path(out));
  CHECK(regular.reason == "periodic");
  CHECK(regular.sim.step == 120);
  // a non-finite state is never written as a checkpoint
  io::Checkpoint bad = regular;
  bad.state.x[0].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(io::write_checkpoint(run::default_checkpoint_path(out), bad), Error);
  CHECK(io::read_checkpoint(run::default_checkpoint_path(out)).sim.step == 120);
}

/// Byte address of the first chunk of a packed dataset in the file (to damage it on purpose).
haddr_t chunk_address(const std::string& file, const std::string& dataset) {
  h5::Id f = h5::open_file(file);
  h5::Id ds(H5Dopen2(f, dataset.c_str(), H5P_DEFAULT));
  const hsize_t offset[2] = {0, 0};
  unsigned mask = 0;
  haddr_t addr = 0;
  hsize_t size = 0;
  REQUIRE(H5Dget_chunk_info_by_coord(ds, offset, &mask, &addr, &size) >= 0);
  REQUIRE(size > 8);
  return addr + size / 2;
}

TEST_CASE("the checkpoint alone continues the run, in any folder and in chunks", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  // reference: uninterrupted, with an override (the checkpoint must carry it)
  const std::vector<std::string> sets = {"run.duration=0.25"};
  const std::string ref = d.file("reference.h5");
  REQUIRE(run::run_case(options(c, ref, sets)).status == run::RunReport::Status::completed);

  // chunk 1: from the case; stops at step 70
  fs::create_directories(d.path / "a");
  auto o1 = options(c, d.file("a/run.h5"), sets);
  o1.interrupt_after_steps = 70;
  const auto r1 = run::run_case(o1);
  REQUIRE(r1.status == run::RunReport::Status::unfinished);
  CHECK(r1.message.find("continue with: ridgedem run --resume") != std::string::npos);
  CHECK(d.entries() == std::vector<std::string>{"a", "case.toml", "reference.h5", "reference.xdmf"});

  // move the checkpoint alone to another folder; chunk 2 resumes it there without the case, to step 160
  fs::create_directories(d.path / "b");
  const std::string moved = d.file("b/moved.h5");
  fs::rename(r1.checkpoint_path, moved);
  fs::remove_all(d.path / "a");
  auto o2 = options("", "", {});
  o2.resume_path = moved;
  o2.interrupt_after_steps = 160;
  const auto r2 = run::run_case(o2);
  REQUIRE(r2.status == run::RunReport::Status::unfinished);
  CHECK(r2.checkpoint_path == fs::absolute(moved).string());

  // chunk 3: into a result in a third folder; ends at the original end (0.25 s) and removes the checkpoint
  fs::create_directories(d.path / "c");
  auto o3 = options("", d.file("c/final.h5"), {});
  o3.resume_path = moved;
  const auto r3 = run::run_case(o3);
  REQUIRE(r3.status == run::RunReport::Status::completed);
  CHECK(r3.steps == 250);
  CHECK_FALSE(fs::exists(moved));
  require_identical(d.file("c/final.h5"), ref);
}

TEST_CASE("a damaged checkpoint is refused", "[io][checkpoint]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  auto o = options(c, d.file("run.h5"));
  o.interrupt_after_steps = 100;
  const auto r = run::run_case(o);
  REQUIRE(r.status == run::RunReport::Status::unfinished);
  const std::string ckp = r.checkpoint_path;
  REQUIRE_NOTHROW(io::read_checkpoint(ckp));
  const haddr_t at = chunk_address(ckp, "/state/x");
  {
    std::fstream f(ckp, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(at));
    const char junk[4] = {'\x5a', '\x5a', '\x5a', '\x5a'};
    f.write(junk, sizeof junk);
  }
  try {
    io::read_checkpoint(ckp);
    FAIL("a damaged checkpoint was read");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("damaged") != std::string::npos);
  }
  auto o2 = options("", d.file("run.h5"));
  o2.resume_path = ckp;
  CHECK_THROWS_AS(run::run_case(o2), Error);
  CHECK_FALSE(fs::exists(d.file("run.h5")));
}

TEST_CASE("paths and thread counts are checked before anything runs", "[io][result]") {
  TempDir d;
  const std::string c = write_case(d, kCase);
  const auto refused_key = [&](run::RunOptions o) {
    try {
      run::run_case(o);
    } catch (const InputError& e) {
      return e.key;
    }
    return std::string("(accepted)");
  };
  const std::string before = [&] { std::ifstream i(c); std::stringstream ss; ss << i.rdbuf(); return ss.str(); }();
  CHECK(refused_key(options(c, c)) == "--out");  // the case itself
  std::ifstream i(c);
  std::stringstream now;
  now << i.rdbuf();
  CHECK(now.str() == before);
  std::ofstream(d.file("notes.txt")) << "mine";
  CHECK(refused_key(options(c, d.file("notes.txt"))) == "--out");
  fs::create_directories(d.path / "folder");
  CHECK(refused_key(options(c, d.file("folder"))) == "--out");
  CHECK(refused_key(options(c, d.file("missing/r.h5"))) == "--out");
  auto o = options(c, d.file("r.h5"));
  o.checkpoint_path = d.file("missing/cp.h5");
  CHECK(refused_key(o) == "--checkpoint");
  CHECK(refused_key(options(c, d.file("r.h5"), {"output.checkpoint_file=\"missing/cp.h5\""})) == "output.checkpoint_file");
  auto t = options(c, d.file("r.h5"));
  t.threads = 5000;
  CHECK(refused_key(t) == "--threads");
  CHECK(refused_key(options(c, d.file("r.h5"), {"run.threads=5000"})) == "run.threads");
  std::vector<std::string> warnings;
  CHECK(run::apply_threads(0, "--threads", warnings) >= 1);  // 0 = all cores, for both spellings
  CHECK(warnings.empty());
  run::apply_threads(4096, "--threads", warnings);
  CHECK(warnings.size() == 1);  // more threads than cores: warned
  run::apply_threads(2, "--threads", warnings);
  CHECK(d.entries() == std::vector<std::string>{"case.toml", "folder", "notes.txt"});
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
