// Rung `io` — run.fidelity (scene/fidelity.hpp): a named preset changes exactly its listed keys, --set beats it,
// an unknown name is refused by name, and results say which fidelity made them.
//
// Claims:
//  (1) For every preset and several cases (lab/S1 and mini from cases/, a [[floe]] case, a [[body]] case), the
//      resolved values differ from the same case read WITHOUT the preset (read_resolved_case_text with the same
//      run.fidelity) in exactly the keys CaseSpec::fidelity.changes lists, each one an entry of the preset,
//      now holding the entry's value; "fast" sets every entry whose key applies, "paper" only keys the case file
//      leaves out (lab/S1 gives run.dt = 2e-5: paper keeps it, fast makes it "auto").
//  (2) A key given with --set wins over either preset (and is listed as kept); a case file's own value wins over
//      "paper" but not over "fast", whose change says what the case gave.
//  (3) run.fidelity = "slow" is an InputError naming run.fidelity, the value and the allowed words.
//  (4) The resolved text with provenance marks a replaced key "from run.fidelity = fast (the case gives 0.001)";
//      it reads back to the same case; a resolved text without run.fidelity (an older build's) says so.
//  (5) A run records /meta fidelity and fidelity_changes; a run under "fast" with --set run.dt, stopped and
//      resumed from its checkpoint, keeps the --set step (the checkpoint's case is not put through the preset
//      again) and its /meta keeps the changes of the first chunk.
// Reference: the definition of the presets (fidelity_presets()). Tolerance: none — exact strings and bits.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/hdf5_file.hpp"
#include "run/run_case.hpp"
#include "scene/fidelity.hpp"
#include "scene/scene_builder.hpp"

using namespace ridgedem;
namespace fs = std::filesystem;
namespace h5 = ridgedem::io::h5;

namespace {

const char* kFloe = R"(
[run]
dt = 1e-3
duration = 0.5
[[floe]]
length = 1.0
width = 0.6
thickness = 0.095
E = 27e6
sigma_f = 10e3
[[body]]
shape = "box"
size = [0.2, 0.2, 1.0]
position = [1.2, 0.3, 0.0]
motion = "fixed"
)";

// One floating box: no [contact] section, so contact.torque does not apply.
const char* kBody = R"(
[run]
dt = 1e-3
duration = 0.05
[[body]]
shape = "box"
size = [1.0, 0.6, 0.4]
position = [0.0, 0.0, -0.05]
[output]
series_interval = 0.01
snapshot_interval = 0.05
)";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Source {
  std::string name, text;
};

std::vector<Source> sources() {
  const std::string dir = std::string(RIDGEDEM_SOURCE_DIR) + "/cases/";
  return {{"lab/S1", slurp(dir + "lab/S1/case.toml")}, {"mini", slurp(dir + "mini/case.toml")},
          {"floe", kFloe}, {"body", kBody}};
}

/// Every key path where a and b differ.
std::set<std::string> differences(const scene::CaseValues& a, const scene::CaseValues& b) {
  std::set<std::string> out;
  std::vector<std::string> ignore;
  for (std::string d = io::first_difference(a, b); !d.empty(); d = io::first_difference(a, b, ignore)) {
    out.insert(d);
    ignore.push_back(d);  // plain sections only differ here (the presets name no array key)
    REQUIRE(out.size() < 100);
  }
  return out;
}

const scene::FidelityEntry* entry(const scene::FidelityPreset& p, const std::string& path) {
  for (const auto& e : p.entries)
    if (e.path == path) return &e;
  return nullptr;
}

}  // namespace

TEST_CASE("a preset changes exactly its listed keys", "[io][fidelity]") {
  REQUIRE(scene::fidelity_names() == std::vector<std::string>{"paper", "fast"});
  REQUIRE(scene::case_schema().key("run", "fidelity")->default_value == scene::Value{std::string("paper")});
  for (const auto& src : sources()) {
    for (const auto& preset : scene::fidelity_presets()) {
      INFO(src.name << " under run.fidelity = " << preset.name);
      const std::vector<std::string> set = {"run.fidelity=" + preset.name};
      const scene::CaseSpec with = io::read_case_text(src.text, src.name, ".", set);
      const scene::CaseSpec without = io::read_resolved_case_text(src.text, src.name, ".", set);
      CHECK(with.fidelity.name == preset.name);
      CHECK(with.values.string("run", "fidelity") == preset.name);
      CHECK(with.fidelity.kept.empty());
      std::set<std::string> listed;
      for (const auto& c : with.fidelity.changes) {
        listed.insert(c.path);
        const scene::FidelityEntry* e = entry(preset, c.path);
        REQUIRE(e != nullptr);
        const auto dot = c.path.find('.');
        CHECK(scene::format_value(with.values.at(c.path.substr(0, dot), c.path.substr(dot + 1))) ==
              scene::format_value(e->value));
        CHECK(scene::format_value(without.values.at(c.path.substr(0, dot), c.path.substr(dot + 1))) ==
              scene::format_value(c.was));
        CHECK(c.reason == e->reason);
        CHECK(with.values.defaulted.count(c.path) == 0);
      }
      // Keys a listed entry brings in through the schema's `when` (ridging.far_field = "kinematic" makes
      // far_field_distance and far_field_interval apply) appear with their defaults and are not changes.
      std::set<std::string> diff = differences(with.values, without.values);
      for (auto it = diff.begin(); it != diff.end();) {
        const auto dot = it->find('.');
        const scene::KeyDef* k = scene::case_schema().key(it->substr(0, dot), it->substr(dot + 1));
        const bool implied = !listed.count(*it) && k && !k->when_key.empty() &&
                             listed.count(it->substr(0, dot) + "." + k->when_key) &&
                             !without.values.has(it->substr(0, dot), it->substr(dot + 1)) &&
                             with.values.defaulted.count(*it);
        it = implied ? diff.erase(it) : std::next(it);
      }
      CHECK(diff == listed);
      // Every entry whose key applies holds its value under "fast"; under "paper" where the case is silent.
      for (const auto& e : preset.entries) {
        const auto dot = e.path.find('.');
        const std::string sec = e.path.substr(0, dot), key = e.path.substr(dot + 1);
        if (!with.values.has(sec, key)) {
          CHECK_FALSE(without.values.has(sec, key));
          continue;
        }
        const bool applies = preset.over_case || without.values.defaulted.count(e.path);
        CHECK((scene::format_value(with.values.at(sec, key)) == scene::format_value(e.value)) ==
              (applies || scene::format_value(without.values.at(sec, key)) == scene::format_value(e.value)));
      }
    }
  }
  // The concrete cases the presets were written for.
  const std::string s1 = sources()[0].text;
  const scene::CaseSpec paper = io::read_case_text(s1, "lab/S1", ".");
  const scene::CaseSpec fast = io::read_case_text(s1, "lab/S1", ".", {"run.fidelity=fast"});
  CHECK(paper.fidelity.name == "paper");
  CHECK(paper.run.dt == std::optional<double>(2e-5));  // the paper's step, as the case file gives it
  CHECK(paper.values.string("contact", "torque") == "centroid");
  CHECK_FALSE(fast.run.dt.has_value());  // "auto"
  CHECK(fast.values.string("contact", "torque") == "exact");
  CHECK(fast.values.string("ridging", "far_field") == "kinematic");
  CHECK(fast.values.string("run", "damping_velocity") == "midpoint");
  CHECK(paper.values.string("run", "damping_velocity") == "lagged");
  CHECK(fast.values.integer("water", "drag_interval") == 8);
  CHECK(paper.values.integer("water", "drag_interval") == 1);
  REQUIRE(fast.fidelity.changes.size() == 4);  // torque: "exact" is already the schema default
  CHECK(fast.fidelity.changes[0].path == "run.dt");
  CHECK(fast.fidelity.changes[0].case_gave);
  CHECK(fast.fidelity.changes[1].path == "run.damping_velocity");
  CHECK_FALSE(fast.fidelity.changes[1].case_gave);
  CHECK(fast.fidelity.changes[2].path == "ridging.far_field");
  CHECK_FALSE(fast.fidelity.changes[2].case_gave);
  CHECK(fast.fidelity.changes[3].path == "water.drag_interval");
  CHECK_FALSE(fast.fidelity.changes[3].case_gave);
  CHECK(fast.fidelity.summary() ==
        "run.dt = \"auto\" from run.fidelity = fast (the case gives 2e-05)\n"
        "run.damping_velocity = \"midpoint\" from run.fidelity = fast (the default is \"lagged\")\n"
        "ridging.far_field = \"kinematic\" from run.fidelity = fast (the default is \"lattice\")\n"
        "water.drag_interval = 8 from run.fidelity = fast (the default is 1)\n");
  REQUIRE(paper.fidelity.changes.size() == 1);
  CHECK(paper.fidelity.changes[0].path == "contact.torque");
  CHECK_FALSE(paper.fidelity.changes[0].case_gave);
  CHECK(paper.fidelity.changes[0].note("paper") == "from run.fidelity = paper (the default is \"exact\")");
}

TEST_CASE("--set beats the preset; the case file beats paper but not fast", "[io][fidelity]") {
  const std::string s1 = sources()[0].text;
  {
    const scene::CaseSpec c = io::read_case_text(
        s1, "lab/S1", ".",
        {"run.fidelity=fast", "run.dt=1e-5", "ridging.far_field=lattice", "run.damping_velocity=lagged",
         "water.drag_interval=1"});
    CHECK(c.run.dt == std::optional<double>(1e-5));
    CHECK(c.values.string("ridging", "far_field") == "lattice");
    CHECK(c.values.string("run", "damping_velocity") == "lagged");
    CHECK(c.fidelity.changes.empty());
    CHECK(c.fidelity.kept ==
          std::vector<std::string>{"run.dt", "run.damping_velocity", "ridging.far_field", "water.drag_interval"});
    CHECK(c.fidelity.summary() ==
          "run.dt: --set wins over run.fidelity = fast\nrun.damping_velocity: --set wins over run.fidelity = fast\n"
          "ridging.far_field: --set wins over run.fidelity = fast\nwater.drag_interval: --set wins over "
          "run.fidelity = fast\n");
  }
  {
    const scene::CaseSpec c = io::read_case_text(s1, "lab/S1", ".", {"contact.torque=exact"});
    CHECK(c.values.string("contact", "torque") == "exact");
    CHECK(c.fidelity.kept == std::vector<std::string>{"contact.torque"});
  }
  {
    const scene::CaseSpec c =
        io::read_case_text(s1, "lab/S1", ".", {"run.fidelity=fast", "contact.torque=centroid"});
    CHECK(c.values.string("contact", "torque") == "centroid");
    CHECK_FALSE(c.run.dt.has_value());
  }
  // A case file that gives the key.
  const std::string own = std::string(kFloe) + "[contact]\ntorque = \"centroid\"\n";
  const std::string own_exact = std::string(kFloe) + "[contact]\ntorque = \"exact\"\n";
  CHECK(io::read_case_text(own_exact, "own", ".").values.string("contact", "torque") == "exact");
  CHECK(io::read_case_text(own_exact, "own", ".").fidelity.changes.empty());
  const scene::CaseSpec f = io::read_case_text(own, "own", ".", {"run.fidelity=fast"});
  CHECK(f.values.string("contact", "torque") == "exact");
  CHECK(f.fidelity.summary() ==
        "run.dt = \"auto\" from run.fidelity = fast (the case gives 0.001)\n"
        "run.damping_velocity = \"midpoint\" from run.fidelity = fast (the default is \"lagged\")\n"
        "water.drag_interval = 8 from run.fidelity = fast (the default is 1)\n"
        "contact.torque = \"exact\" from run.fidelity = fast (the case gives \"centroid\")\n");
}

TEST_CASE("an unknown fidelity is refused by name", "[io][fidelity]") {
  try {
    io::read_case_text(kFloe, "floe", ".", {"run.fidelity=slow"});
    FAIL("run.fidelity = slow was accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "run.fidelity");
    CHECK(e.value.find("slow") != std::string::npos);
    CHECK(e.reason.find("paper") != std::string::npos);
    CHECK(e.reason.find("fast") != std::string::npos);
  }
  std::string upper = kFloe;  // the words are case-sensitive, as every other word of the schema
  upper.replace(upper.find("[run]\n"), 6, "[run]\nfidelity = \"Paper\"\n");
  CHECK_THROWS_AS(io::read_case_text(upper, "floe", "."), InputError);
}

TEST_CASE("provenance names the fidelity", "[io][fidelity]") {
  const scene::CaseSpec spec = io::read_case_text(kFloe, "floe", ".", {"run.fidelity=fast"});
  const scene::BuiltScene built = scene::build_scene(spec);
  CHECK(built.provenance.origin("run.dt").rfind("from run.fidelity = fast (the case gives 0.001); auto: ", 0) == 0);
  const std::string text = io::resolved_case_text(spec.values, &built.provenance);
  CHECK(text.find("fidelity = \"fast\"\n") != std::string::npos);
  CHECK(text.find("dt = \"auto\"  # [s] from run.fidelity = fast (the case gives 0.001); auto: ") != std::string::npos);
  // Read back, the resolved text is the same case (the preset's values are in it).
  const scene::CaseSpec back = io::read_resolved_case_text(io::resolved_case_text(spec.values), "back", ".");
  CHECK(io::first_difference(spec.values, back.values).empty());
  CHECK(back.fidelity.name == "fast");
  // A resolved text from before run.fidelity (a checkpoint of an older build) says so instead of "paper".
  CHECK(io::read_resolved_case_text(kFloe, "old", ".").fidelity.name == "none (resolved before run.fidelity)");
}

TEST_CASE("results record the fidelity; a resume keeps the first chunk's", "[io][fidelity]") {
  const fs::path dir = fs::temp_directory_path() / ("ridgedem_fidelity_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string case_file = (dir / "case.toml").string();
  std::ofstream(case_file) << kBody;
  auto meta = [](const std::string& path, const char* name) {
    h5::Id f = h5::open_file(path);
    h5::Id g = h5::open_group(f, "/meta");
    return h5::read_attr_string(g, name);
  };
  {
    run::RunOptions o;
    o.case_path = case_file;
    o.out_path = (dir / "a.h5").string();
    o.threads = 1;
    REQUIRE(run::run_case(o).status == run::RunReport::Status::completed);
    CHECK(meta(o.out_path, "fidelity") == "paper");
    CHECK(meta(o.out_path, "fidelity_changes").empty());  // no [contact]: paper's torque does not apply
  }
  // fast with the step from --set, stopped after 20 steps and resumed from the checkpoint alone.
  run::RunOptions o;
  o.case_path = case_file;
  o.overrides = {"run.fidelity=fast", "run.dt=5e-4"};
  o.out_path = (dir / "b.h5").string();
  o.threads = 1;
  o.interrupt_after_steps = 20;
  const run::RunReport first = run::run_case(o);
  REQUIRE(first.status == run::RunReport::Status::unfinished);
  CHECK(first.dt == 5e-4);
  run::RunOptions r;
  r.resume_path = first.checkpoint_path;
  r.threads = 1;
  const run::RunReport second = run::run_case(r);
  REQUIRE(second.status == run::RunReport::Status::completed);
  CHECK(second.dt == 5e-4);
  CHECK(second.steps == 100);  // 0.05 s at 5e-4 s, not at the auto step
  // The case in force is still the first chunk's: the --set step, not the preset's "auto".
  CHECK(meta(second.result_path, "case_text").find("\ndt = 5e-04  # [s]\n") != std::string::npos);
  CHECK(meta(second.result_path, "fidelity") == "fast");
  CHECK(meta(second.result_path, "fidelity_changes") ==
        "run.damping_velocity = \"midpoint\" from run.fidelity = fast (the default is \"lagged\")\n"
        "water.drag_interval = 8 from run.fidelity = fast (the default is 1)\n"
        "run.dt: --set wins over run.fidelity = fast\n");
  fs::remove_all(dir);
}
