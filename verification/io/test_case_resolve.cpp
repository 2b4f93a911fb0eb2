// Rung `io` — resolve() and build_scene(): every "auto" filled once, with its origin; errors name the user's key.
//
// Claims: (1) the step build_scene resolves (no Simulation) is bit for bit the step and estimate a Simulation
// computes from the same case, for a ridging case, a [[floe]] + [[body]] case and a [[body]] case; (2) the
// resolved case text with provenance marks defaulted keys "default" and every auto with its rule and value, and
// those values are the bits the built scene uses (k_V, A_ref, skin, G_f, dt); without provenance the text is
// unchanged (plain units); (3) errors raised while building name the key the user wrote (ridging.
// pusher_strip_ratio, ice.density, ice.G_f, floe[0].G_f, contact.stiffness), never an internal field
// (contact.k_v, linear_cohesive.G_f, ridging.pusher_strip, beam.E/nu); (4) a directory given as the case file is refused
// as a directory. All checks are exact (bits or strings); there is no tolerance.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "integrate/simulation.hpp"
#include "io/case_reader.hpp"
#include "scene/scene_builder.hpp"

using namespace ridgedem;

namespace {

const char* kRidging = R"(
[run]
duration = 0.5
seed = 2
[ridging]
h = 0.095
floe_length = 1.5
floe_width = 0.8
velocity = 0.2
rigid_length = 1.5
side_gap = 0.01
[ice]
E = 27e6
sigma_f = 10e3
)";

const char* kFloe = R"(
[run]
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

const char* kBodies = R"(
[run]
duration = 0.5
[[body]]
shape = "box"
size = [1.0, 1.0, 0.5]
[[body]]
shape = "box"
size = [0.5, 0.5, 0.5]
position = [0.0, 0.0, 1.0]
[contact]
stiffness = 1e7
a_ref = 0.25
)";

scene::CaseSpec read(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return io::read_case_text(text, "<test>", ".", overrides, "test");
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// Builds `text` with `overrides` and requires an InputError naming `key`; returns the message.
std::string refused(const std::string& text, const std::string& key, const std::vector<std::string>& overrides) {
  try {
    scene::build_scene(read(text, overrides));
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.key == key);
    return e.what();
  }
  FAIL("case was accepted, expected a refusal naming " << key);
  return "";
}

}  // namespace

TEST_CASE("build_scene resolves the same step as the Simulation, without one", "[io][resolve]") {
  for (const char* text : {kRidging, kFloe, kBodies}) {
    const scene::CaseSpec spec = read(text, {"run.dt=auto"});
    scene::BuiltScene built = scene::build_scene(spec);
    const double dt = built.dt, crit = built.stable_step.dt_crit;
    REQUIRE(std::isfinite(crit));
    CHECK(bits(dt) == bits(spec.run.dt_safety * crit));
    const integrate::Simulation sim(std::move(built.system), scene::simulation_params(spec));  // its own "auto"
    CHECK(bits(sim.stable_step().dt_crit) == bits(crit));
    CHECK(bits(sim.dt()) == bits(dt));
    CHECK(sim.stable_step().where == built.stable_step.where);
  }
}

TEST_CASE("the resolved case records where every value came from", "[io][resolve]") {
  const scene::CaseSpec spec = read(kRidging);
  const scene::BuiltScene built = scene::build_scene(spec);
  REQUIRE(built.ridging);
  const auto& p = built.ridging->params;
  const std::string plain = io::resolved_case_text(spec.values);
  const std::string text = io::resolved_case_text(spec.values, &built.provenance);
  INFO(text);
  CHECK(!contains(plain, " default\n"));
  CHECK(!contains(plain, "auto:"));
  CHECK(contains(text, "\nstiffness = \"auto\"  # [N m^-3] auto: " + std::string(scene::rule::kKv) + " -> " +
                           scene::format_number(p.contact.k_v) + "\n"));
  CHECK(contains(text, "\na_ref = \"auto\"  # [m^2] auto: " + std::string(scene::rule::kAref) + " -> " +
                           scene::format_number(p.contact.a_ref) + "\n"));
  CHECK(contains(text, "\nG_f = \"auto\"  # [J m^-2] auto: " + std::string(scene::rule::kGf) + " -> " +
                           scene::format_number(p.material.G_f) + "\n"));
  CHECK(contains(text, "\ndt = \"auto\"  # [s] auto: " + std::string(scene::rule::kDt) + " -> " +
                           scene::format_number(built.dt) + "\n"));
  CHECK(contains(text, "\nskin_ratio = 0.1  # default; " + std::string(scene::rule::kSkin) + " -> " +
                           scene::format_number(p.contact.skin) + "\n"));
  CHECK(contains(text, "\nfriction = 0.6  # default\n"));
  CHECK(contains(text, "\nE = 2.7e+07  # [Pa]\n"));  // written by the user: no mark
  // The recorded values are the bits the scene uses.
  CHECK(bits(p.contact.skin) == bits(0.1 * (1.5 * 0.095)));
  CHECK(bits(p.contact.k_v) == bits(27e6 / (1.5 * 0.095)));
  // The text with provenance reads back to the same values.
  CHECK(io::first_difference(read(text).values, spec.values).empty());
}

TEST_CASE("errors raised while building name the key the user wrote", "[io][resolve]") {
  std::string m = refused(kRidging, "ridging.pusher_strip_ratio", {"ridging.pusher_strip_ratio=20"});
  CHECK(contains(m, "ridging.floe_length"));
  refused(kRidging, "ice.density", {"ice.density=1100"});
  m = refused(kRidging, "ice.G_f", {"ice.G_f=1e-9"});
  CHECK(contains(m, "fracture energy must exceed"));
  refused(kFloe, "floe[0].G_f", {"floe.G_f=1e-9"});
  // k_V = "auto" = E / d overflows: named as the stiffness the user can set, not as contact.k_v.
  refused(kRidging, "contact.stiffness", {"ice.E=1e308"});
  refused(kFloe, "contact.stiffness", {"floe.E=1e308"});
  // The material and the floe thickness are checked under the keys the user writes, never beam.E/nu.
  refused(kRidging, "ice.nu", {"ice.nu=0.5"});
  refused(kRidging, "ice.E", {"ice.E=0"});
  refused(kFloe, "floe[0].nu", {"floe.nu=-1"});
  refused(kRidging, "ridging.h", {"ridging.h=0"});
  // Beam model names are checked against the registries under the key the user wrote, not "beam damping".
  m = refused(kRidging, "ice.damping", {"ice.damping=\"viscous\""});
  CHECK(contains(m, "stiffness_proportional"));
  refused(kRidging, "ice.criterion", {"ice.criterion=\"tresca\""});
  refused(kFloe, "floe[0].softening", {"floe.softening=\"exponential\""});
}

TEST_CASE("a directory given as the case file is refused as a directory", "[io][resolve]") {
  const auto dir = std::filesystem::temp_directory_path() / "ridgedem_case_dir_test";
  std::filesystem::create_directories(dir);
  try {
    io::read_case_file(dir.string());
    FAIL("a directory was read as a case");
  } catch (const InputError& e) {
    CHECK(e.key == "case file");
    CHECK(contains(e.what(), "is a directory"));
  }
  std::filesystem::remove_all(dir);
  CHECK_THROWS_AS(io::read_case_file((dir / "case.toml").string()), InputError);
}
