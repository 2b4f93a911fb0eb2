// Rung `io` — case files: the schema refuses every malformed case with the key named, and resolves the rest.
//
// Claim: (1) an unknown section or key (with a "did you mean" hint for near misses), a wrong type, an
// out-of-range value, a word not allowed, a missing required key, a key that does not apply (body.size with
// shape = "prism"), and a bad --set override are refused with an InputError whose key is the offending key
// path (e.g. "body[1].density") and whose message names the value and what was expected; (2) --set overrides
// are applied before validation; (3) the resolved case text (every value explicit) reads back to identical
// values (exact: doubles are written in shortest round-trip form), and is a fixed point of read -> write;
// (4) the schema's physical dimensions give the Cauchy–Froude exponents of MODEL.md §7.4
// (λ^(3M + L + T/2): lengths 1, velocities ½, times ½, densities 0, g 0, angular velocity −½).
// Reference: the schema in lib/scene/case_schema.cpp; TOML v1.0.0 syntax. All checks are exact (string and
// bit equality); there is no tolerance.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "scene/case_schema.hpp"

using namespace ridgedem;

namespace {

const char* kGood = R"(
[run]
duration = 0.5
dt = 1e-3

[[body]]
shape = "box"
size = [1.0, 1.0, 0.5]

[[body]]
shape = "prism"
polygon = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]
thickness = 0.2
position = [3.0, 0.0, 0.0]
density = 900
)";

scene::CaseSpec read(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return io::read_case_text(text, "<test>", ".", overrides, "test");
}

/// Reads `text` and requires an InputError naming `key`; returns the full message.
std::string refused(const std::string& text, const std::string& key, const std::vector<std::string>& overrides = {}) {
  try {
    read(text, overrides);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.key == key);
    return e.what();
  }
  FAIL("case was accepted, expected a refusal naming " << key);
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a valid case resolves with defaults filled", "[io][case]") {
  const auto c = read(kGood);
  REQUIRE(c.bodies.size() == 2);
  CHECK(c.run.dt.value() == 1e-3);
  CHECK(c.run.duration == 0.5);
  CHECK(c.water.density == 1000.0);
  CHECK(c.gravity.g == 9.81);
  CHECK(c.bodies[0].density == 930.0);
  CHECK(c.bodies[1].density == 900.0);  // integer literal accepted for a number
  CHECK(c.bodies[1].polygon.size() == 3);
  CHECK(c.info.name == "test");
  CHECK(c.values.has("output", "snapshot_interval"));
  CHECK_FALSE(c.values.has("body", "polygon", 0));  // not applicable to a box: absent, not defaulted
}

TEST_CASE("unknown sections and keys are refused with a hint", "[io][case]") {
  std::string m = refused(std::string(kGood) + "\n[run2]\nx = 1\n", "run2");
  CHECK(contains(m, "unknown section"));
  CHECK(contains(m, "did you mean [run]"));
  m = refused("[run]\nduration = 1.0\ndtt = 0.1\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.dtt");
  CHECK(contains(m, "did you mean run.dt?"));
  m = refused(std::string(kGood) + "\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\ndensty = 5.0\n", "body[2].densty");
  CHECK(contains(m, "did you mean body.density?"));
  m = refused(std::string("duration = 1.0\n") + kGood, "duration");
  CHECK(contains(m, "run.duration"));
  refused("[run]\nduration = 1.0\n[run.sub]\na = 1\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.sub");
  refused("[[run]]\nduration = 1.0\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run");
  refused("[run]\nduration = 1.0\n[body]\nshape = \"box\"\nsize = [1,1,1]\n", "body");
}

TEST_CASE("wrong types are refused naming the key and the expectation", "[io][case]") {
  std::string m = refused("[run]\nduration = \"long\"\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.duration");
  CHECK(contains(m, "\"long\""));
  CHECK(contains(m, "expected a number > 0.0 [s]"));
  refused("[run]\nduration = 1.0\nseed = 1.5\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.seed");
  refused("[run]\nduration = 1.0\nallow_unstable = 1\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.allow_unstable");
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"box\"\nsize = [1,\"a\",1]\n", "body[0].size");
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"prism\"\npolygon = [1, 2, 3]\nthickness = 1.0\n",
          "body[0].polygon");
  m = refused("[run]\nduration = 1.0\ndt = \"fast\"\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.dt");
  CHECK(contains(m, "\"auto\" or a number > 0.0 [s]"));
}

TEST_CASE("out-of-range values and words not allowed are refused", "[io][case]") {
  refused("[run]\nduration = -1.0\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.duration");
  refused("[run]\nduration = 1.0\ndt = 0.0\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.dt");
  std::string m = refused("[run]\nduration = 1.0\ndt_safety = 1.5\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n",
                          "run.dt_safety");
  CHECK(contains(m, "in (0.0, 1.0]"));
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"box\"\nsize = [1,0,1]\n", "body[0].size");
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"box\"\nsize = [1,1]\n", "body[0].size");
  refused("[run]\nduration = nan\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.duration");
  refused("[run]\nduration = inf\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.duration");
  m = refused("[run]\nduration = 1.0\n[[body]]\nshape = \"sphere\"\n", "body[0].shape");
  CHECK(contains(m, "one of \"box\", \"prism\", \"obj\""));
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\nmotion = \"frozen\"\n", "body[0].motion");
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\norientation_axis = [0,0,0]\n",
          "body[0].orientation_axis");
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"prism\"\npolygon = [[0,0],[0,1],[1,0]]\nthickness = 1.0\n",
          "body[0].polygon");  // clockwise
  refused("[run]\nduration = 1.0\n[gravity]\ndirection = [1.0, 0.0, 0.0]\n[[body]]\nshape = \"box\"\nsize = [1,1,1]\n",
          "gravity.direction");  // water on: gravity must be vertical
}

TEST_CASE("missing required keys and keys that do not apply are refused", "[io][case]") {
  std::string m = refused("[[body]]\nshape = \"box\"\nsize = [1,1,1]\n", "run.duration");
  CHECK(contains(m, "(missing)"));
  CHECK(contains(m, "required"));
  refused("[run]\nduration = 1.0\n[[body]]\nshape = \"box\"\n", "body[0].size");
  refused("[run]\nduration = 1.0\n[[body]]\nsize = [1,1,1]\n", "body[0].shape");
  refused("[run]\nduration = 1.0\n", "body");
  m = refused("[run]\nduration = 1.0\n[[body]]\nshape = \"prism\"\npolygon = [[0,0],[1,0],[0,1]]\nthickness = 1.0\n"
              "size = [1,1,1]\n",
              "body[0].size");
  CHECK(contains(m, "only used when body.shape = \"box\""));
}

TEST_CASE("syntax errors name the file and line", "[io][case]") {
  try {
    read("[run]\nduration = = 1\n");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(contains(e.key, "<test>:2:"));
  }
}

TEST_CASE("--set overrides apply before validation", "[io][case]") {
  auto c = read(kGood, {"run.duration=2.5", "run.dt=auto", "body[1].density=800", "water.enabled=false"});
  CHECK(c.run.duration == 2.5);
  CHECK_FALSE(c.run.dt.has_value());
  CHECK(c.bodies[1].density == 800.0);
  CHECK(c.bodies[0].density == 930.0);
  CHECK_FALSE(c.water.enabled);
  c = read(kGood, {"body.density=700", "case.name=renamed", "output.checkpoint_file=cp.h5"});
  CHECK(c.bodies[0].density == 700.0);
  CHECK(c.bodies[1].density == 700.0);
  CHECK(c.info.name == "renamed");
  c = read(kGood, {"body.1.motion=fixed"});
  CHECK(c.bodies[1].motion == Motion::fixed);

  std::string m = refused(kGood, "--set run.dtt", {"run.dtt=1"});
  CHECK(contains(m, "did you mean run.dt?"));
  refused(kGood, "--set runn.dt", {"runn.dt=1"});
  m = refused(kGood, "--set body[5].density", {"body[5].density=1"});
  CHECK(contains(m, "2 [[body]] table(s)"));
  refused(kGood, "--set run.duration", {"run.duration=long"});
  refused(kGood, "--set", {"run.duration"});
  refused(kGood, "--set duration", {"duration=1"});
  refused(kGood, "run.duration", {"run.duration=-3"});  // type is right, range checked by the schema
}

TEST_CASE("the resolved case text is complete and reads back bit for bit", "[io][case]") {
  const auto c = read(kGood, {"run.duration=0.1234567890123456789", "body[0].position=[0.1, 1e-300, -3.3e7]"});
  const std::string text = io::resolved_case_text(c.values);
  // every applicable key appears explicitly
  for (const auto& k : scene::case_schema().keys()) {
    if (!k.when_key.empty()) continue;
    // optional sections ([ridging], [ice], [contact]) absent from this body case are absent from the text too
    if (const auto* sec = scene::case_schema().section(k.section); sec && sec->optional && !c.values.count(k.section))
      continue;
    // arrays of tables with no table here ([[floe]] in this body case) have no keys to write
    if (const auto* sec = scene::case_schema().section(k.section); sec && sec->array && c.values.count(k.section) == 0)
      continue;
    INFO(k.path());
    CHECK(contains(text, "\n" + k.name + " = "));
  }
  const auto c2 = read(text);
  CHECK(io::first_difference(c.values, c2.values).empty());
  CHECK(io::resolved_case_text(c2.values) == text);
  CHECK(c2.run.duration == c.run.duration);
  CHECK(c2.bodies[0].position == c.bodies[0].position);
  const auto c3 = read(text, {"run.duration=9"});
  CHECK(io::first_difference(c.values, c3.values) == "run.duration");
  CHECK(io::first_difference(c.values, c3.values, {"run.duration"}).empty());
}

TEST_CASE("schema dimensions give the Cauchy-Froude exponents", "[io][schema]") {
  const auto& s = scene::case_schema();
  auto exponent = [&](const char* sec, const char* key) {
    const auto* k = s.key(sec, key);
    REQUIRE(k);
    return k->scale_exponent();
  };
  CHECK(exponent("body", "size") == 1.0);
  CHECK(exponent("body", "position") == 1.0);
  CHECK(exponent("body", "velocity") == 0.5);
  CHECK(exponent("body", "angular_velocity") == -0.5);
  CHECK(exponent("body", "density") == 0.0);
  CHECK(exponent("water", "density") == 0.0);
  CHECK(exponent("gravity", "g") == 0.0);
  CHECK(exponent("run", "duration") == 0.5);
  CHECK(exponent("run", "dt") == 0.5);
  CHECK(exponent("run", "seed") == 0.0);
  CHECK(exponent("output", "checkpoint_wall_interval") == 0.0);  // wall-clock: not scaled
  CHECK(exponent("water", "drag_coefficient") == 0.0);
  // every key has a doc string; every dimensional key a unit
  for (const auto& k : s.keys()) {
    INFO(k.path());
    CHECK_FALSE(k.doc.empty());
    if (k.dim != scene::Dim{}) CHECK_FALSE(k.unit.empty());
  }
  CHECK(contains(s.markdown(), "| `duration` | number | **required** |"));
}
