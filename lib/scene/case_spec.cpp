// ridgedem/scene/case_spec.cpp — resolved CaseValues -> typed CaseSpec, with the cross-key checks.
#include "scene/case_spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bonds/beam_damping.hpp"
#include "bonds/failure_criterion.hpp"
#include "bonds/softening_law.hpp"
#include "core/error.hpp"

namespace ridgedem::scene {
namespace {

Vec3 to_vec3(const std::vector<double>& a) { return Vec3(a[0], a[1], a[2]); }

Vec3 unit_or_throw(const Vec3& v, const std::string& path) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n))
    throw InputError(path, format_value(std::vector<double>{v.x(), v.y(), v.z()}), "expected a non-zero vector");
  return v / n;
}

/// The axis-angle orientation (orientation_axis, orientation_angle in degrees) of table `index` of `sec`.
Quat orientation_of(const CaseValues& v, const char* sec, std::size_t index) {
  const Vec3 axis = unit_or_throw(to_vec3(v.vector(sec, "orientation_axis", index)),
                                  case_schema().display_path(sec, index, "orientation_axis"));
  const double angle = v.number(sec, "orientation_angle", index) * std::numbers::pi / 180.0;
  return Quat(Eigen::AngleAxisd(angle, axis));
}

Motion motion_of(const std::string& s) {
  if (s == "fixed") return Motion::fixed;
  if (s == "kinematic") return Motion::kinematic;
  return Motion::free;
}

/// The ice material of section `sec`[index] ([ice] or a [[floe]] table).
void read_material(const CaseValues& v, const char* sec, std::size_t index, double& density, bonds::BeamMaterial& m,
                   bonds::BeamSetOptions& o) {
  density = v.number(sec, "density", index);
  m.E = v.number(sec, "E", index);
  m.nu = v.number(sec, "nu", index);
  m.sigma_f = v.number(sec, "sigma_f", index);
  // "auto" (NaN here) is filled by resolve() (scene/resolve.hpp).
  const Value& tf = v.at(sec, "tau_f", index);
  m.tau_f = std::holds_alternative<double>(tf) ? std::get<double>(tf) : std::numeric_limits<double>::quiet_NaN();
  const Value& gf = v.at(sec, "G_f", index);
  m.G_f = std::holds_alternative<double>(gf) ? std::get<double>(gf) : std::numeric_limits<double>::quiet_NaN();
  o.damping = v.string(sec, "damping", index);
  o.midpoint_damping = v.string("run", "damping_velocity") == "midpoint";
  o.damping_params = {{"zeta", v.number(sec, "damping_ratio", index)}};
  o.criterion = v.string(sec, "criterion", index);
  o.softening = v.string(sec, "softening", index);
  // The model names are checked here, against the registries, so that the error names the user's key.
  auto known = [&](const char* key, const std::string& name, const std::vector<std::string>& names) {
    if (std::find(names.begin(), names.end(), name) != names.end()) return;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + ("\"" + n + "\"");
    throw InputError(case_schema().display_path(sec, index, key), "\"" + name + "\"", "expected one of " + list);
  };
  known("damping", o.damping, bonds::damping_registry().keys());
  known("criterion", o.criterion, bonds::criterion_registry().keys());
  known("softening", o.softening, bonds::softening_registry().keys());
}

/// [contact] -> ContactParams (0 = "auto" for stiffness and a_ref, filled by resolve() and build_scene).
contact::ContactParams read_contact(const CaseValues& v) {
  auto num_or_auto = [&](const char* key) {
    const Value& x = v.at("contact", key);
    return std::holds_alternative<double>(x) ? std::get<double>(x) : 0.0;
  };
  contact::ContactParams p;
  p.law = v.string("contact", "law");
  p.k_v = num_or_auto("stiffness");
  p.a_ref = num_or_auto("a_ref");
  p.damping_ratio = v.number("contact", "damping_ratio");
  p.plastic_limit = v.number("contact", "plastic_limit");
  p.friction = v.number("contact", "friction");
  p.tangential_ratio = v.number("contact", "tangential_ratio");
  p.torque = v.string("contact", "torque");
  return p;
}

}  // namespace

double floe_cell_size(const CaseValues& v, std::size_t index) {
  const Value& cs = v.at("floe", "cell_size", index);
  return std::holds_alternative<double>(cs) ? std::get<double>(cs) : rule::floe_cell_size(v.number("floe", "thickness", index));
}

CaseSpec case_spec_from_values(CaseValues values, std::string base_dir, std::string source) {
  const Schema& schema = case_schema();
  CaseSpec c;
  const CaseValues& v = values;

  c.info.name = v.string("case", "name");
  c.info.description = v.string("case", "description");
  c.info.set = v.string("case", "set");
  c.info.lambda = v.number("case", "lambda");

  const Value& dt = v.at("run", "dt");
  if (std::holds_alternative<double>(dt)) c.run.dt = std::get<double>(dt);
  c.run.dt_safety = v.number("run", "dt_safety");
  c.run.allow_unstable = v.boolean("run", "allow_unstable");
  c.run.stable_step = v.string("run", "stable_step");
  c.run.stable_step_interval = v.number("run", "stable_step_interval");
  c.run.damping_iterations = static_cast<int>(v.integer("run", "damping_iterations"));
  c.run.ledger_tolerance = v.number("run", "ledger_tolerance");
  c.run.duration = v.number("run", "duration");
  c.run.seed = static_cast<std::uint64_t>(v.integer("run", "seed"));
  c.run.threads = static_cast<int>(v.integer("run", "threads"));

  c.water.enabled = v.boolean("water", "enabled");
  c.water.density = v.number("water", "density");
  c.water.level = v.number("water", "level");
  c.water.drag_coefficient = v.number("water", "drag_coefficient");
  c.water.drag_interval = static_cast<int>(v.integer("water", "drag_interval"));

  c.gravity.g = v.number("gravity", "g");
  c.gravity.direction = unit_or_throw(to_vec3(v.vector("gravity", "direction")), "gravity.direction");
  if (c.water.enabled && c.gravity.g > 0.0 && c.gravity.direction != Vec3(0.0, 0.0, -1.0))
    throw InputError("gravity.direction", format_value(v.at("gravity", "direction")),
                     "expected [0.0, 0.0, -1.0] while water.enabled = true (the still-water surface is normal to z)");

  for (std::size_t i = 0; i < v.count("body"); ++i) {
    BodySpec b;
    b.name = v.string("body", "name", i);
    if (b.name.empty()) b.name = schema.display_path("body", i, "");
    const std::string& shape = v.string("body", "shape", i);
    if (shape == "box") {
      b.shape = ShapeKind::box;
      b.size = to_vec3(v.vector("body", "size", i));
    } else if (shape == "prism") {
      b.shape = ShapeKind::prism;
      for (const auto& row : v.matrix("body", "polygon", i)) b.polygon.emplace_back(row[0], row[1]);
      b.thickness = v.number("body", "thickness", i);
      // Signed area (shoelace): the polygon must be counter-clockwise with positive area.
      double area2 = 0.0;
      for (std::size_t j = 0; j < b.polygon.size(); ++j) {
        const Vec2& p = b.polygon[j];
        const Vec2& q = b.polygon[(j + 1) % b.polygon.size()];
        area2 += p.x() * q.y() - q.x() * p.y();
      }
      if (!(area2 > 0.0))
        throw InputError(schema.display_path("body", i, "polygon"), format_value(v.at("body", "polygon", i)),
                         "expected a counter-clockwise polygon with positive area");
    } else {
      b.shape = ShapeKind::obj;
      b.obj_file = v.string("body", "obj_file", i);
      b.obj_object = v.string("body", "obj_object", i);
    }
    b.anchor_centroid = v.string("body", "anchor", i) == "centroid";
    b.position = to_vec3(v.vector("body", "position", i));
    b.orientation = orientation_of(v, "body", i);
    b.velocity = to_vec3(v.vector("body", "velocity", i));
    b.angular_velocity = to_vec3(v.vector("body", "angular_velocity", i));
    b.density = v.number("body", "density", i);
    b.motion = motion_of(v.string("body", "motion", i));
    c.bodies.push_back(std::move(b));
  }

  if (v.count("ridging")) {
    if (!v.count("ice")) throw InputError("ice", "(missing)", "a [ridging] case needs an [ice] section");
    RidgingCase rc;
    RidgingParams& p = rc.params;
    p.h = v.number("ridging", "h");
    p.floe_length = v.number("ridging", "floe_length");
    p.floe_width = v.number("ridging", "floe_width");
    p.cell_size = v.number("ridging", "cell_size_ratio") * p.h;
    p.seed = c.run.seed;
    p.front_amplitude = v.number("ridging", "front_amplitude_ratio") * p.cell_size;
    p.front_correlation = v.number("ridging", "front_correlation_ratio") * p.cell_size;
    p.lloyd_tol = v.number("ridging", "lloyd_tol");
    p.lloyd_max_iter = static_cast<int>(v.integer("ridging", "lloyd_max_iter"));
    p.lloyd_relaxation = v.number("ridging", "lloyd_relaxation");
    p.velocity = v.number("ridging", "velocity");
    p.pusher_strip = v.number("ridging", "pusher_strip_ratio") * p.cell_size;
    p.rigid_thickness = v.number("ridging", "rigid_thickness_ratio") * p.h;
    if (const Value& tm = v.at("ridging", "rigid_thickness_max"); std::holds_alternative<double>(tm))
      p.rigid_thickness = std::min(p.rigid_thickness, std::get<double>(tm));
    p.rigid_length = v.number("ridging", "rigid_length");
    p.rigid_slope_deg = v.number("ridging", "rigid_slope");
    p.initial_gap = v.number("ridging", "initial_gap_ratio") * p.cell_size;
    p.side_floes = v.string("ridging", "lateral") == "side_floes";
    p.periodic_y = v.string("ridging", "lateral") == "periodic";
    if (p.side_floes) {  // side_gap and side_width_ratio apply only then (schema `when`)
      p.side_gap = v.number("ridging", "side_gap");
      p.side_width = v.number("ridging", "side_width_ratio") * p.cell_size;
    }
    p.water_density = c.water.density;
    p.water_level = c.water.level;
    p.gravity = c.gravity.g;
    p.far_field_kinematic = v.string("ridging", "far_field") == "kinematic";
    if (p.far_field_kinematic) {  // distance and interval apply only then (schema `when`); "auto" stays 0
      if (const auto* d = std::get_if<double>(&v.at("ridging", "far_field_distance"))) p.far_field_distance = *d;
      if (const auto* t = std::get_if<double>(&v.at("ridging", "far_field_interval"))) p.far_field_interval = *t;
    }
    if (!c.water.enabled) throw InputError("water.enabled", "false", "a [ridging] case needs water");
    rc.profile_delta = v.vector("ridging", "profile_delta");
    rc.profile_bin = v.number("ridging", "profile_bin_ratio") * p.cell_size;

    read_material(v, "ice", 0, p.ice_density, p.material, p.beam_options);
    p.contact = read_contact(v);
    c.ridging = std::move(rc);
    if (v.count("body"))
      throw InputError("body", "[[body]]", "a [ridging] case builds its own bodies; remove the [[body]] tables");
    if (v.count("floe"))
      throw InputError("floe", "[[floe]]", "a [ridging] case builds its own floe; remove the [[floe]] tables");
  } else {
    if (v.count("ice")) throw InputError("ice", "[ice]", "only used with [ridging] (a [[floe]] table carries its own material)");
    if (!v.count("body") && !v.count("floe"))
      throw InputError("body", "(none)", "a case needs at least one [[body]] or [[floe]] table, or a [ridging] section");
    const double draft_ratio = c.water.enabled ? 1.0 / c.water.density : 0.0;  // × ρ_i below
    for (std::size_t i = 0; i < v.count("floe"); ++i) {
      FloeCase fc;
      fc.name = v.string("floe", "name", i);
      if (fc.name.empty()) fc.name = schema.display_path("floe", i, "");
      FloeSpec& f = fc.floe;
      const double h = v.number("floe", "thickness", i);
      const double cell = floe_cell_size(v, i);
      read_material(v, "floe", i, f.density, f.material, fc.beam_options);
      if (c.water.enabled && !(f.density < c.water.density))
        throw InputError(schema.display_path("floe", i, "density"), format_number(f.density),
                         "must be below water.density (" + format_number(c.water.density) + ") for the floe to float");
      auto& t = f.tessellation;
      t.length = v.number("floe", "length", i);
      t.width = v.number("floe", "width", i);
      for (const auto& [key, extent] : {std::pair<const char*, double>{"length", t.length}, {"width", t.width}})
        if (extent < cell)
          throw InputError(schema.display_path("floe", i, key), format_number(extent),
                           "must be at least the cell size (" + format_number(cell) +
                               " m): a floe narrower than one Voronoi cell has no meaningful lattice");
      t.z_bottom = -draft_ratio * f.density * h;
      t.z_top = t.z_bottom + h;
      t.mean_size = cell;
      const std::int64_t seed = v.integer("floe", "seed", i);
      t.seed = seed >= 0 ? static_cast<std::uint64_t>(seed) : c.run.seed + i;
      t.lloyd_tol = v.number("floe", "lloyd_tol", i);
      t.lloyd_max_iter = static_cast<int>(v.integer("floe", "lloyd_max_iter", i));
      t.lloyd_relaxation = v.number("floe", "lloyd_relaxation", i);
      const double amp = v.number("floe", "front_amplitude_ratio", i) * cell;
      if (amp > 0.0) {
        // Same construction as the ridging floe (scene/ridging_setup.cpp).
        t.uneven_front = true;
        t.front_amplitude = amp;
        t.front_correlation = v.number("floe", "front_correlation_ratio", i) * cell;
        t.front_margin = std::max(2.0, amp / cell + 1.5);
      }
      f.offset = to_vec3(v.vector("floe", "position", i));
      f.orientation = orientation_of(v, "floe", i);
      f.velocity = to_vec3(v.vector("floe", "velocity", i));
      f.motion = motion_of(v.string("floe", "motion", i));
      if (f.motion == Motion::fixed && f.velocity != Vec3::Zero())
        throw InputError(schema.display_path("floe", i, "velocity"), format_value(v.at("floe", "velocity", i)),
                         "a floe with motion = \"fixed\" cannot move; use motion = \"kinematic\"");
      if (i > 0) {
        const auto& o0 = c.floes.front().beam_options;
        const auto& o = fc.beam_options;
        auto differs = [&](const char* key, const std::string& a, const std::string& b) {
          if (a != b)
            throw InputError(schema.display_path("floe", i, key), "\"" + b + "\"",
                             "differs from floe[0] (\"" + a + "\"): all floes share one beam set and its models");
        };
        differs("damping", o0.damping, o.damping);
        differs("criterion", o0.criterion, o.criterion);
        differs("softening", o0.softening, o.softening);
        if (o0.damping_params.at("zeta") != o.damping_params.at("zeta"))
          throw InputError(schema.display_path("floe", i, "damping_ratio"), format_number(o.damping_params.at("zeta")),
                           "differs from floe[0] (" + format_number(o0.damping_params.at("zeta")) +
                               "): all floes share one beam set and its damping ratio");
      }
      c.floes.push_back(std::move(fc));
    }
    if (v.count("contact")) {
      ContactCase cc;
      cc.params = read_contact(v);
      cc.skin_ratio = v.number("contact", "skin_ratio");
      if (c.floes.empty()) {
        if (!(cc.params.k_v > 0.0))
          throw InputError("contact.stiffness", "\"auto\"", "\"auto\" = E / d̄ needs a [[floe]]; give k_V in N/m^3");
        if (cc.params.law == "volume_potential" && !(cc.params.a_ref > 0.0))
          throw InputError("contact.a_ref", "\"auto\"",
                           "\"auto\" = the mean shared-face area of the floes needs a [[floe]]; give A_ref in m^2");
      }
      c.contact = std::move(cc);
    }
  }

  c.output.series_interval = v.number("output", "series_interval");
  c.output.snapshot_interval = v.number("output", "snapshot_interval");
  c.output.checkpoint_every = v.integer("output", "checkpoint_every");
  c.output.checkpoint_wall_interval = v.number("output", "checkpoint_wall_interval");
  c.output.checkpoint_file = v.string("output", "checkpoint_file");
  c.output.xdmf = v.boolean("output", "xdmf");
  c.output.vertices = v.boolean("output", "vertices");
  if (c.output.xdmf && !c.output.vertices)
    throw InputError("output.xdmf", "true", "needs output.vertices = true (the XDMF file shows the stored vertices)");

  c.values = std::move(values);
  c.base_dir = std::move(base_dir);
  c.source = std::move(source);
  resolve(c);
  return c;
}

}  // namespace ridgedem::scene
