// Rung `similarity` (scaling of case files) — `ridgedem scale` / scene::scale_case (paper §2.2.2, Eq. 2;
// MODEL.md §7.4; scene/case_scaling.hpp).
//
// Claims and references:
// (1) λ = 4: every dimensional key is multiplied by EXACTLY λ^e = 2^(2e), e = 3M + L + T/2 from the schema's
//     dimension. The reference factor is std::ldexp(1, 2e), computed independently of the code under test;
//     multiplying a double by a power of two is exact (no overflow/underflow here), so the comparison is bit for
//     bit, key by key over the whole schema, for a ridging case and a [[body]] case (vectors, a matrix, a rate
//     with e = -1/2). Keys with e = 0 or `scaled = false` are untouched (bitwise), case.lambda is ×λ.
// (2) Derived "auto" defaults are written as numbers, and those numbers are the bits that case_spec.cpp
//     (tau_f, G_f) and build_ridging (k_V) compute for the unscaled case; run.dt and contact.a_ref "auto" stay.
// (3) Scaling by λ then by 1/λ returns the original: bit for bit for λ = 4 (powers of two both ways); for
//     λ = 10 to 8 ulp — each way is at most three correctly rounded operations (λ·λ, ·sqrt λ, x·f or x/f, each
//     ≤ ½ ulp) plus the representation error of 0.1 (≤ ½ ulp), so ≤ 8 half-ulps in all; a wrong exponent would be
//     off by a factor ≥ √10.
// (4) The stable-step estimate is similar too: the λ = 4 twin's estimate is exactly 2× (bit for bit, same
//     argument as the lead's similarity rung), so a fixed dt below the estimate stays accepted after scaling, and
//     a fixed dt above it is refused by check_time_step with a message suggesting run.dt = "auto".
// (5) The output text reads back to the same values (resolved_case_text round trip), and the scaled case is
//     accepted by the ordinary reader.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "integrate/simulation.hpp"
#include "io/case_reader.hpp"
#include "scene/case_scaling.hpp"
#include "scene/scene_builder.hpp"

using namespace ridgedem;
using scene::CaseValues;
using scene::Value;

namespace {

// A tiny ridging case (a few tens of cells) so that the scene builds in well under a second.
const char* kRidging = R"(
[case]
set = "T"
[run]
dt = "auto"
duration = 1.0
seed = 3
[water]
level = 0.0
[ridging]
h = 0.05
floe_length = 0.6
floe_width = 0.45
velocity = 0.1
rigid_length = 0.5
side_gap = 0.01
profile_delta = [0.02, 0.05]
[ice]
E = 27e6
sigma_f = 10e3
[output]
series_interval = 0.01
snapshot_interval = 0.25
checkpoint_every = 1000
)";

// A [[body]] case: vectors (size, position, velocity, angular velocity = a rate, e = -1/2) and a matrix.
const char* kBodies = R"(
[run]
dt = 1e-3
duration = 0.5
[water]
level = 0.25
[[body]]
shape = "box"
size = [2.0, 1.0, 0.5]
position = [0.0, 0.0, -0.1]
velocity = [0.3, 0.0, -0.2]
angular_velocity = [0.0, 0.5, 0.0]
orientation_angle = 10.0
[[body]]
shape = "prism"
polygon = [[0.0, 0.0], [1.5, 0.0], [0.5, 0.75]]
thickness = 0.3
position = [4.0, 0.0, 0.0]
motion = "fixed"
)";

CaseValues read_values(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return io::read_case_text(text, "test", "", overrides, "t").values;
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// Applies `f` to every pair of doubles at the same place in two values of the same shape.
template <class F>
void each_number(const Value& a, const Value& b, F f) {
  REQUIRE(a.index() == b.index());
  if (auto* x = std::get_if<double>(&a)) f(*x, std::get<double>(b));
  if (auto* x = std::get_if<std::vector<double>>(&a)) {
    const auto& y = std::get<std::vector<double>>(b);
    REQUIRE(x->size() == y.size());
    for (std::size_t i = 0; i < x->size(); ++i) f((*x)[i], y[i]);
  }
  if (auto* x = std::get_if<std::vector<std::vector<double>>>(&a)) {
    const auto& y = std::get<std::vector<std::vector<double>>>(b);
    REQUIRE(x->size() == y.size());
    for (std::size_t i = 0; i < x->size(); ++i) {
      REQUIRE((*x)[i].size() == y[i].size());
      for (std::size_t j = 0; j < y[i].size(); ++j) f((*x)[i][j], y[i][j]);
    }
  }
}

/// Key-by-key check of `scaled` against `ref` scaled by 4 with the reference factor 2^(2e). Returns the number
/// of scaled numbers checked.
int check_lambda4(const CaseValues& ref, const CaseValues& scaled) {
  const auto& schema = scene::case_schema();
  int n_scaled = 0;
  REQUIRE(ref.sections.size() == scaled.sections.size());
  for (const auto& [sec, tables] : ref.sections) {
    REQUIRE(scaled.count(sec) == tables.size());
    for (std::size_t ti = 0; ti < tables.size(); ++ti) {
      REQUIRE(scaled.sections.at(sec)[ti].size() == tables[ti].size());
      for (const auto& [key, value] : tables[ti]) {
        const auto* k = schema.key(sec, key);
        REQUIRE(k);
        const Value& out = scaled.at(sec, key, ti);
        INFO(schema.display_path(sec, ti, key) << " = " << scene::format_value(value) << " -> "
                                               << scene::format_value(out));
        if (k->path() == "case.lambda") {
          CHECK(std::get<double>(out) == 4.0 * std::get<double>(value));
          continue;
        }
        const double e = k->scale_exponent();
        if (std::holds_alternative<std::string>(value) || e == 0.0) {
          CHECK(scene::format_value(out) == scene::format_value(value));
          each_number(value, out, [](double a, double b) { CHECK(bits(a) == bits(b)); });
          continue;
        }
        const double f = std::ldexp(1.0, static_cast<int>(2.0 * e));
        REQUIRE(2.0 * e == std::nearbyint(2.0 * e));
        each_number(value, out, [&](double a, double b) {
          CHECK(bits(b) == bits(a * f));
          ++n_scaled;
        });
      }
    }
  }
  return n_scaled;
}

double dt_crit(const scene::CaseSpec& spec) {
  scene::CaseSpec s = spec;
  s.run.dt.reset();  // the estimate itself, whatever dt the case fixes
  return scene::build_scene(s).stable_step.dt_crit;
}

}  // namespace

TEST_CASE("every keyword of the schema has a scaling rule; no dimensional integer") {
  for (const auto& k : scene::case_schema().keys()) {
    INFO(k.path());
    if (k.type == scene::ValueType::integer) CHECK(k.scale_exponent() == 0.0);
    for (const auto& w : k.allowed) {
      if (k.type != scene::ValueType::number_or_keyword) continue;
      bool found = false;
      for (const auto& r : scene::keyword_rules()) found = found || (r.path == k.path() && r.keyword == w);
      CHECK(found);
    }
  }
}

TEST_CASE("scale_power: exact powers of two for lambda = 4, half-integer exponents only") {
  CHECK(scene::scale_power(4.0, 0.5) == 2.0);
  CHECK(scene::scale_power(4.0, 1.5) == 8.0);
  CHECK(scene::scale_power(4.0, 2.0) == 16.0);
  CHECK(scene::scale_power(4.0, -0.5) == 0.5);
  CHECK(scene::scale_power(4.0, -1.0) == 0.25);
  CHECK(scene::scale_power(10.0, 0.5) == std::sqrt(10.0));
  CHECK_THROWS(scene::scale_power(4.0, 1.0 / 3.0));
  CHECK_THROWS(scene::scale_power(-1.0, 1.0));
}

TEST_CASE("lambda = 4 multiplies every dimensional key by exactly 2^(2e); the rest is untouched") {
  for (const char* text : {kRidging, kBodies}) {
    const CaseValues src = read_values(text);
    CaseValues ref = src;
    scene::resolve_derived_defaults(ref);
    const auto scaled = scene::scale_case(src, scene::case_schema(), 4.0);
    const int n = check_lambda4(ref, scaled.values);
    CHECK(n >= 12);  // the fixtures have at least this many dimensional numbers
    // The written text reads back to the same values (and passes the reader's checks).
    const CaseValues back = read_values(io::resolved_case_text(scaled.values));
    CHECK(io::first_difference(back, scaled.values) == "");
  }
  // Spot checks of the exponents that matter most (paper Eq. 2 and MODEL.md §7.4).
  const auto s = scene::scale_case(read_values(kRidging), scene::case_schema(), 4.0).values;
  CHECK(s.number("ridging", "h") == 0.2);
  CHECK(s.number("ice", "E") == 108e6);
  CHECK(s.number("ice", "sigma_f") == 40e3);
  CHECK(s.number("ridging", "velocity") == 0.2);
  CHECK(s.number("contact", "plastic_limit") == 160e3);
  CHECK(s.number("run", "duration") == 2.0);
  CHECK(s.number("output", "series_interval") == 0.02);
  CHECK(s.number("gravity", "g") == 9.81);
  CHECK(s.number("ice", "density") == 930.0);
  CHECK(s.number("contact", "friction") == 0.6);
  CHECK(s.integer("output", "checkpoint_every") == 1000);
  CHECK(s.integer("run", "seed") == 3);
  CHECK(s.number("output", "checkpoint_wall_interval") == 300.0);  // the default: wall-clock time is not scaled
  const auto b = scene::scale_case(read_values(kBodies), scene::case_schema(), 4.0).values;
  CHECK(b.vector("body", "angular_velocity", 0)[1] == 0.25);
  CHECK(b.number("run", "dt") == 2e-3);
  CHECK(b.number("body", "orientation_angle", 0) == 10.0);
  CHECK(b.number("water", "level") == 1.0);
}

TEST_CASE("derived defaults are written as numbers, equal to what the case and the scene compute") {
  const CaseValues src = read_values(kRidging);
  const auto scaled = scene::scale_case(src, scene::case_schema(), 4.0);
  const auto& v = scaled.values;
  REQUIRE(std::holds_alternative<double>(v.at("ice", "tau_f")));
  REQUIRE(std::holds_alternative<double>(v.at("ice", "G_f")));
  REQUIRE(std::holds_alternative<double>(v.at("contact", "stiffness")));
  CHECK(v.string("contact", "a_ref") == "auto");
  CHECK(v.string("run", "dt") == "auto");
  CHECK(v.string("ridging", "rigid_thickness_max") == "none");

  // The unscaled numbers are the bits the code derives from "auto".
  const scene::CaseSpec spec = io::read_case_text(kRidging, "test", "", {}, "t");
  const scene::BuiltScene built = scene::build_scene(spec);
  REQUIRE(built.ridging);
  const auto& p = built.ridging->params;
  CHECK(bits(v.number("ice", "tau_f")) == bits(4.0 * p.material.tau_f));
  CHECK(bits(v.number("ice", "G_f")) == bits(16.0 * p.material.G_f));
  CHECK(bits(v.number("contact", "stiffness")) == bits(p.contact.k_v));
  // ... and the scaled case's scene derives A_ref ("auto") as exactly 16× the original's.
  const scene::CaseSpec spec4 = io::read_case_text(io::resolved_case_text(v), "scaled", "", {}, "t");
  const scene::BuiltScene built4 = scene::build_scene(spec4);
  CHECK(bits(built4.ridging->params.contact.a_ref) == bits(16.0 * p.contact.a_ref));
  CHECK(built4.ridging->floe.size() == built.ridging->floe.size());
  // Notes name each resolved and each kept keyword.
  std::string notes;
  for (const auto& n : scaled.notes) notes += n + "\n";
  CHECK(notes.find("ice.G_f = ") != std::string::npos);
  CHECK(notes.find("contact.a_ref = \"auto\" kept") != std::string::npos);
}

TEST_CASE("scaling by lambda then 1/lambda returns the original values") {
  for (const char* text : {kRidging, kBodies}) {
    CaseValues ref = read_values(text);
    scene::resolve_derived_defaults(ref);
    const auto& schema = scene::case_schema();
    {
      const auto there = scene::scale_case(ref, schema, 4.0);
      const auto back = scene::scale_case(there.values, schema, 0.25);
      CHECK(io::first_difference(back.values, ref) == "");  // bit for bit (shortest round-trip text)
    }
    {
      const auto there = scene::scale_case(ref, schema, 10.0);
      const auto back = scene::scale_case(there.values, schema, 0.1);
      for (const auto& [sec, tables] : ref.sections)
        for (std::size_t ti = 0; ti < tables.size(); ++ti)
          for (const auto& [key, value] : tables[ti]) {
            INFO(sec << "." << key);
            each_number(value, back.values.at(sec, key, ti), [](double a, double b) {
              CHECK(std::fabs(b - a) <= 8.0 * 0.5 * std::numeric_limits<double>::epsilon() * std::fabs(a));
            });
            if (std::holds_alternative<std::string>(value)) CHECK(back.values.string(sec, key, ti) == std::get<std::string>(value));
          }
      // A scaled key really changed on the way (the round trip is not vacuous).
      CHECK(std::fabs(there.values.number("run", "duration") / ref.number("run", "duration") - std::sqrt(10.0)) < 1e-15);
    }
  }
}

TEST_CASE("a fixed dt stays accepted when scaled; one above the scaled estimate is refused, suggesting auto") {
  const scene::CaseSpec spec = io::read_case_text(kRidging, "test", "", {}, "t");
  const double c = dt_crit(spec);
  REQUIRE(std::isfinite(c));
  const auto& schema = scene::case_schema();
  auto scaled_spec = [&](double dt_factor, const std::vector<std::string>& overrides = {}) {
    CaseValues v = spec.values;
    v.sections["run"][0]["dt"] = dt_factor * c;
    const auto s = scene::scale_case(v, schema, 4.0);
    return io::read_case_text(io::resolved_case_text(s.values), "scaled", "", overrides, "t");
  };
  // The estimate is similar: exactly 2× for the λ = 4 twin.
  const scene::CaseSpec ok = scaled_spec(0.9);
  CHECK(bits(dt_crit(ok)) == bits(2.0 * c));
  CHECK(bits(scene::check_time_step(ok)) == bits(2.0 * (0.9 * c)));
  // Above the estimate: refused, naming run.dt and suggesting "auto".
  const scene::CaseSpec bad = scaled_spec(1.1);
  try {
    scene::check_time_step(bad);
    FAIL("a fixed dt above the scaled stable-step estimate was accepted");
  } catch (const InputError& e) {
    CHECK(e.key == "run.dt");
    CHECK(std::string(e.what()).find("run.dt = \"auto\"") != std::string::npos);
  }
  // An override at the new scale that shrinks the cells (as the paper's full-scale cell_size_ratio = 1) lowers
  // the estimate; check_time_step refuses exactly when dt exceeds it.
  const scene::CaseSpec finer = scaled_spec(0.9, {"ridging.cell_size_ratio=0.75"});
  const double c_finer = dt_crit(finer);
  CHECK(c_finer < 2.0 * c);
  if (2.0 * 0.9 * c > c_finer)
    CHECK_THROWS_AS(scene::check_time_step(finer), InputError);
  else
    CHECK_NOTHROW(scene::check_time_step(finer));
}

TEST_CASE("OBJ bodies are refused (their vertices would not be scaled)") {
  CaseValues v = read_values(kBodies);
  v.sections["body"][0]["shape"] = std::string("obj");
  CHECK_THROWS_AS(scene::scale_case(v, scene::case_schema(), 4.0), InputError);
}

TEST_CASE("a [[floe]] case scales from the schema: derived defaults per table, exact for lambda = 4") {
  // Two floes (the second with its own cell size) and a fixed body; every "auto" of a floe is resolved before
  // scaling to the bits the case and the scene compute, then scaled like any value.
  const char* kFloes = R"(
[run]
duration = 0.5
[[floe]]
length = 2.0
width = 1.0
thickness = 0.1
position = [0.0, 0.0, 0.0]
velocity = [0.25, 0.0, 0.0]
E = 27e6
sigma_f = 10e3
[[floe]]
length = 1.0
width = 1.0
thickness = 0.2
cell_size = 0.25
position = [3.0, 0.0, 0.0]
E = 54e6
sigma_f = 20e3
[[body]]
shape = "box"
size = [0.5, 0.5, 1.0]
position = [5.0, 0.5, 0.0]
motion = "fixed"
)";
  const CaseValues src = read_values(kFloes);
  CaseValues ref = src;
  scene::resolve_derived_defaults(ref);
  const auto scaled = scene::scale_case(src, scene::case_schema(), 4.0);
  CHECK(check_lambda4(ref, scaled.values) >= 20);
  const auto& v = scaled.values;
  // floe[0]: cell_size = "auto" = 1.5 h (0.15 m) -> 0.6 m; G_f = sigma_f² d̄ / E -> ×16; tau_f = sigma_f -> ×4.
  const scene::CaseSpec spec = io::read_case_text(kFloes, "test", "", {}, "t");
  CHECK(bits(v.number("floe", "cell_size", 0)) == bits(4.0 * spec.floes[0].floe.tessellation.mean_size));
  CHECK(bits(v.number("floe", "G_f", 0)) == bits(16.0 * spec.floes[0].floe.material.G_f));
  CHECK(bits(v.number("floe", "tau_f", 1)) == bits(4.0 * spec.floes[1].floe.material.tau_f));
  CHECK(v.number("floe", "cell_size", 1) == 1.0);
  CHECK(v.vector("floe", "velocity", 0)[0] == 0.5);
  CHECK(v.vector("floe", "position", 1)[0] == 12.0);
  CHECK(v.integer("floe", "seed", 0) == -1);  // not a physical quantity
  // contact.stiffness = "auto" = E / d̄ of floe[0], dimension M L^-2 T^-2: unchanged by the scaling.
  const scene::BuiltScene built = scene::build_scene(spec);
  REQUIRE(built.interactions.contact);
  CHECK(bits(v.number("contact", "stiffness")) == bits(built.interactions.contact->params().k_v));
  // The scaled case builds the same lattice with every beam 4× longer.
  const scene::BuiltScene built4 = scene::build_scene(io::read_case_text(io::resolved_case_text(v), "s", "", {}, "t"));
  REQUIRE(built4.interactions.beams->size() == built.interactions.beams->size());
  for (std::size_t b = 0; b < built.interactions.beams->size(); ++b)
    REQUIRE(built4.interactions.beams->beam(b).L0 == 4.0 * built.interactions.beams->beam(b).L0);
}
