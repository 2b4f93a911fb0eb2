// ridgedem/scene/case_spec.cpp — resolved CaseValues -> typed CaseSpec, with the cross-key checks.
#include "scene/case_spec.hpp"

#include <cmath>
#include <numbers>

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

Motion motion_of(const std::string& s) {
  if (s == "fixed") return Motion::fixed;
  if (s == "kinematic") return Motion::kinematic;
  return Motion::free;
}

}  // namespace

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
  c.run.duration = v.number("run", "duration");
  c.run.seed = static_cast<std::uint64_t>(v.integer("run", "seed"));
  c.run.threads = static_cast<int>(v.integer("run", "threads"));

  c.water.enabled = v.boolean("water", "enabled");
  c.water.density = v.number("water", "density");
  c.water.level = v.number("water", "level");
  c.water.drag_coefficient = v.number("water", "drag_coefficient");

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
    const Vec3 axis = unit_or_throw(to_vec3(v.vector("body", "orientation_axis", i)),
                                    schema.display_path("body", i, "orientation_axis"));
    const double angle = v.number("body", "orientation_angle", i) * std::numbers::pi / 180.0;
    b.orientation = Quat(Eigen::AngleAxisd(angle, axis));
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
    p.side_gap = v.number("ridging", "side_gap");
    p.side_width = v.number("ridging", "side_width_ratio") * p.cell_size;
    p.water_density = c.water.density;
    p.water_level = c.water.level;
    if (!c.water.enabled) throw InputError("water.enabled", "false", "a [ridging] case needs water");
    rc.profile_delta = v.vector("ridging", "profile_delta");
    rc.profile_bin = v.number("ridging", "profile_bin_ratio") * p.cell_size;

    p.ice_density = v.number("ice", "density");
    p.material.E = v.number("ice", "E");
    p.material.nu = v.number("ice", "nu");
    p.material.sigma_f = v.number("ice", "sigma_f");
    const Value& tf = v.at("ice", "tau_f");
    p.material.tau_f = std::holds_alternative<double>(tf) ? std::get<double>(tf) : p.material.sigma_f;
    const Value& gf = v.at("ice", "G_f");
    // "auto": model.md §3.5 option B (w_c = u_0 at the mean beam length d̄); bonds/ takes G_f as the total
    // dissipated energy per unit area, sigma_f^2 d̄/(2E) + sigma_f u_0/2 = sigma_f^2 d̄ / E.
    p.material.G_f = std::holds_alternative<double>(gf)
                         ? std::get<double>(gf)
                         : p.material.sigma_f * p.material.sigma_f * p.cell_size / p.material.E;
    p.beam_options.damping = v.string("ice", "damping");
    p.beam_options.damping_params = {{"zeta", v.number("ice", "damping_ratio")}};
    p.beam_options.criterion = v.string("ice", "criterion");
    p.beam_options.softening = v.string("ice", "softening");

    auto num_or_auto = [&](const char* key) {  // 0 = "auto": derived in build_ridging
      const Value& x = v.at("contact", key);
      return std::holds_alternative<double>(x) ? std::get<double>(x) : 0.0;
    };
    p.contact.law = v.string("contact", "law");
    p.contact.k_v = num_or_auto("stiffness");
    p.contact.a_ref = num_or_auto("a_ref");
    p.contact.damping_ratio = v.number("contact", "damping_ratio");
    p.contact.plastic_limit = v.number("contact", "plastic_limit");
    p.contact.friction = v.number("contact", "friction");
    p.contact.tangential_ratio = v.number("contact", "tangential_ratio");
    p.contact.torque = v.string("contact", "torque");
    p.contact.skin = v.number("contact", "skin_ratio") * p.cell_size;
    c.ridging = std::move(rc);
    if (v.count("body"))
      throw InputError("body", "[[body]]", "a [ridging] case builds its own bodies; remove the [[body]] tables");
  } else {
    if (v.count("ice")) throw InputError("ice", "[ice]", "only used with [ridging]");
    if (v.count("contact")) throw InputError("contact", "[contact]", "only used with [ridging]");
    if (!v.count("body")) throw InputError("body", "(none)", "a case needs at least one [[body]] table or a [ridging] section");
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
  return c;
}

}  // namespace ridgedem::scene
