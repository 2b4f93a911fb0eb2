// ridgedem/scene/scene_builder.cpp — CaseSpec -> integrate::System (see scene_builder.hpp).
#include "scene/scene_builder.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/obj_import.hpp"

namespace ridgedem::scene {
namespace {

/// run.stable_step (the schema allows only these two names).
integrate::StepEstimate step_estimate(const CaseSpec& spec) {
  return spec.run.stable_step == "bound" ? integrate::StepEstimate::bound : integrate::StepEstimate::spectral;
}

geometry::ConvexPolyhedron input_shape(const CaseSpec& spec, const BodySpec& b, std::size_t i) {
  const Schema& schema = case_schema();
  switch (b.shape) {
    case ShapeKind::box: return geometry::ConvexPolyhedron::box(0.5 * b.size);
    case ShapeKind::prism: return geometry::ConvexPolyhedron::prism(b.polygon, -0.5 * b.thickness, 0.5 * b.thickness);
    case ShapeKind::obj: {
      namespace fs = std::filesystem;
      fs::path p(b.obj_file);
      if (p.is_relative() && !spec.base_dir.empty()) p = fs::path(spec.base_dir) / p;
      const std::string key = schema.display_path("body", i, "obj_file");
      if (!fs::exists(p)) throw InputError(key, "\"" + b.obj_file + "\"", "file not found (looked for " + p.string() + ")");
      auto objects = geometry::import_obj_file(p.string());
      if (objects.empty()) throw InputError(key, "\"" + b.obj_file + "\"", "the file holds no object");
      if (b.obj_object.empty()) {
        if (objects.size() != 1) {
          std::string names;
          for (const auto& o : objects) names += (names.empty() ? "" : ", ") + o.name;
          throw InputError(schema.display_path("body", i, "obj_object"), "\"\"",
                           "the file holds " + std::to_string(objects.size()) + " objects; name one of: " + names);
        }
        return objects[0].shape;
      }
      for (const auto& o : objects)
        if (o.name == b.obj_object) return o.shape;
      std::string names;
      for (const auto& o : objects) names += (names.empty() ? "" : ", ") + o.name;
      throw InputError(schema.display_path("body", i, "obj_object"), "\"" + b.obj_object + "\"",
                       "no such object in " + b.obj_file + " (it holds: " + names + ")");
    }
  }
  throw GeometryError("unknown shape kind");
}

/// The [[floe]] tables of a non-ridging case: particles into `sys`, beams into `lattice`, facts into `out`.
void add_floes(const CaseSpec& spec, integrate::System& sys, Lattice& lattice, BuiltScene& out) {
  const Schema& schema = case_schema();
  sys.exposed_faces.resize(sys.state.size(), 0xFFFFFFFFu);
  for (std::size_t i = 0; i < spec.floes.size(); ++i) {
    const FloeCase& fc = spec.floes[i];
    BuiltFloe floe = add_floe(fc.floe, sys);
    if (floe.tessellation.cells.empty())
      throw InputError(schema.display_path("floe", i, "cell_size"), format_number(fc.floe.tessellation.mean_size),
                       "gives no cell on the floe");
    FloeInfo info;
    info.name = fc.name;
    info.particles = floe.particles;
    info.first_beam = lattice.beams.size();
    info.n_beams = floe.beams.size();
    info.tessellation = floe.tessellation.stats;
    if (fc.floe.motion == Motion::kinematic)
      for (std::int32_t id : floe.particles) sys.set_kinematic_velocity(id, fc.floe.velocity, Vec3::Zero());
    const auto& t = fc.floe.tessellation;
    lattice.add(floe, t.z_top - t.z_bottom, t.mean_size, schema.display_path("floe", i, ""));
    for (std::size_t k = 0; k < floe.particles.size(); ++k) {
      const std::int32_t id = floe.particles[k];
      BodyInfo b;
      b.name = fc.name + ".cell[" + std::to_string(k) + "]";
      b.mass = sys.state.mass[id];
      b.volume = b.mass / fc.floe.density;
      const geometry::Aabb box = sys.shapes->body[sys.state.shape[id]].transformed(sys.state.pose(id)).aabb();
      b.bottom = box.lo.z();
      b.top = box.hi.z();
      b.height = box.hi.z() - box.lo.z();
      b.draft_estimate = spec.water.enabled ? fc.floe.density / spec.water.density * b.height : 0.0;
      out.bodies.push_back(b);
    }
    out.floes.push_back(std::move(info));
  }
  sys.exposed_faces.resize(sys.state.size(), 0xFFFFFFFFu);
}

}  // namespace

BuiltScene build_scene(const CaseSpec& spec) {
  const Schema& schema = case_schema();
  BuiltScene out;
  integrate::System& sys = out.system;
  sys.environment.gravity = spec.gravity.vector();
  sys.environment.water.enabled = spec.water.enabled;
  sys.environment.water.rho_w = spec.water.density;
  sys.environment.water.level = spec.water.level;
  sys.environment.water.drag_coefficient = spec.water.drag_coefficient;
  sys.environment.water.drag_interval = spec.water.drag_interval;

  for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
    const BodySpec& b = spec.bodies[i];
    if (b.motion == Motion::fixed && (b.velocity != Vec3::Zero() || b.angular_velocity != Vec3::Zero()))
      throw InputError(schema.display_path("body", i, "velocity"),
                       format_value(std::vector<double>{b.velocity.x(), b.velocity.y(), b.velocity.z()}),
                       "a body with motion = \"fixed\" cannot move; use motion = \"kinematic\" for a prescribed motion");
    const geometry::ConvexPolyhedron shape = input_shape(spec, b, i);
    const geometry::PrincipalForm pf = geometry::principal_form(shape);
    const Vec3 anchor = b.anchor_centroid ? pf.pose.x : Vec3::Zero();
    const Vec3 x = b.position + b.orientation * (pf.pose.x - anchor);
    const Quat q = (b.orientation * pf.pose.q).normalized();
    const double mass = b.density * pf.mass.volume;
    const Vec3 inertia = b.density * pf.mass.principal_moments;
    const std::int32_t sid = sys.add_shape(pf.body);
    const std::int32_t id = sys.state.add(x, q, mass, inertia, sid, b.motion);
    sys.state.v[id] = b.velocity;
    sys.state.omega[id] = b.angular_velocity;

    BodyInfo info;
    info.name = b.name;
    info.volume = pf.mass.volume;
    info.mass = mass;
    const geometry::Aabb box = pf.body.transformed(Pose{x, q}).aabb();
    info.bottom = box.lo.z();
    info.top = box.hi.z();
    info.height = box.hi.z() - box.lo.z();
    info.draft_estimate = spec.water.enabled ? b.density / spec.water.density * info.height : 0.0;
    out.bodies.push_back(info);
  }
  std::vector<AutoValue> autos = spec.autos;
  if (spec.ridging) {
    out.ridging = build_ridging(spec.ridging->params, sys, &autos);
    const RidgingScene& rs = *out.ridging;
    out.interactions = {rs.beams, rs.coupling, rs.contact};
    for (std::size_t i = 0; i < sys.state.size(); ++i) {
      BodyInfo info;
      info.name = i == static_cast<std::size_t>(rs.rigid) ? "rigid_floe"
                  : rs.is_ice[i]                          ? "ice[" + std::to_string(i) + "]"
                                                          : "side_floe";
      info.mass = sys.state.mass[i];
      info.volume = info.mass / rs.params.ice_density;  // every ridging body has the ice density
      const geometry::Aabb box = sys.shapes->body[sys.state.shape[i]].transformed(sys.state.pose(i)).aabb();
      info.bottom = box.lo.z();
      info.top = box.hi.z();
      info.height = box.hi.z() - box.lo.z();
      info.draft_estimate = spec.water.density > 0 ? rs.params.ice_density / spec.water.density * info.height : 0.0;
      out.bodies.push_back(info);
    }
  } else if (!spec.floes.empty() || spec.contact) {
    Lattice lattice;
    add_floes(spec, sys, lattice, out);
    std::optional<ContactSetup> cs;
    if (spec.contact) cs = ContactSetup{spec.contact->params, spec.contact->skin_ratio, 0.0, {}};
    const bonds::BeamSetOptions options = spec.floes.empty() ? bonds::BeamSetOptions{} : spec.floes.front().beam_options;
    out.interactions = add_interactions(sys, std::move(lattice), options, std::move(cs), autos);
  }
  // The time step: one rule (integrate::choose_step), on the estimate the Simulation will compute.
  out.stable_step = integrate::initial_stable_step(sys, step_estimate(spec));
  out.dt = integrate::choose_step(out.stable_step, spec.run.dt, spec.run.dt_safety, spec.run.allow_unstable);
  if (!spec.run.dt) autos.push_back({"run.dt", out.dt, rule::kDt});
  out.provenance.defaulted = spec.values.defaulted;
  for (const FidelityChange& c : spec.fidelity.changes) out.provenance.fidelity[c.path] = c.note(spec.fidelity.name);
  out.provenance.autos = std::move(autos);
  return out;
}

integrate::SimulationParams simulation_params(const CaseSpec& spec, const BuiltScene& built) {
  integrate::SimulationParams p = simulation_params(spec);
  p.dt_auto = false;
  p.dt = built.dt;
  return p;
}

integrate::SimulationParams simulation_params(const CaseSpec& spec) {
  integrate::SimulationParams p;
  p.dt_auto = !spec.run.dt.has_value();
  p.dt = spec.run.dt.value_or(0.0);
  p.dt_safety = spec.run.dt_safety;
  p.damping_iterations = spec.run.damping_iterations;
  p.allow_unstable = spec.run.allow_unstable;
  p.step_estimate = step_estimate(spec);
  return p;
}

}  // namespace ridgedem::scene
