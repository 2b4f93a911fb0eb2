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

/// The [[floe]] tables and the contact term of a non-ridging case (see the header).
void build_floes_and_contact(const CaseSpec& spec, integrate::System& sys, BuiltScene& out) {
  const Schema& schema = case_schema();
  sys.exposed_faces.resize(sys.state.size(), 0xFFFFFFFFu);
  std::vector<bonds::Beam> beams;
  std::vector<BeamFaces> faces;
  double face_area_sum = 0.0;
  std::size_t face_count = 0;
  for (std::size_t i = 0; i < spec.floes.size(); ++i) {
    const FloeCase& fc = spec.floes[i];
    BuiltFloe floe = add_floe(fc.floe, sys);
    if (floe.tessellation.cells.empty())
      throw InputError(schema.display_path("floe", i, "cell_size"), format_number(fc.floe.tessellation.mean_size),
                       "gives no cell on the floe");
    FloeInfo info;
    info.name = fc.name;
    info.particles = floe.particles;
    info.first_beam = beams.size();
    info.n_beams = floe.beams.size();
    info.tessellation = floe.tessellation.stats;
    if (fc.floe.motion == Motion::kinematic)
      for (std::int32_t id : floe.particles) sys.set_kinematic_velocity(id, fc.floe.velocity, Vec3::Zero());
    for (const auto& f : floe.tessellation.faces) face_area_sum += f.area;
    face_count += floe.tessellation.faces.size();
    beams.insert(beams.end(), floe.beams.begin(), floe.beams.end());
    faces.insert(faces.end(), floe.beam_faces.begin(), floe.beam_faces.end());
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
  bonds::BeamSet* beam_set = nullptr;
  std::unique_ptr<bonds::BeamSet> beam_term;
  if (!spec.floes.empty()) {
    beam_term = std::make_unique<bonds::BeamSet>(std::move(beams), sys.state, spec.floes.front().beam_options);
    beam_set = beam_term.get();
  }
  // Contact: [contact] (implied with its defaults by [[floe]]).
  contact::ContactParams cp = spec.contact ? spec.contact->params : contact::ContactParams{};
  const double skin_ratio = spec.contact ? spec.contact->skin_ratio : 0.1;
  double ref_length = 0.0;
  if (!spec.floes.empty()) {
    ref_length = spec.floes.front().floe.tessellation.mean_size;
    if (!(cp.k_v > 0.0)) cp.k_v = spec.floes.front().floe.material.E / ref_length;  // MODEL.md §4.3: k_V = E / d̄
    if (!(cp.a_ref > 0.0) && face_count > 0) cp.a_ref = face_area_sum / static_cast<double>(face_count);
    if (!(cp.a_ref > 0.0))  // single-cell floes: the section a cell of size d̄ would have (h d̄ / √3)
      cp.a_ref = (spec.floes.front().floe.tessellation.z_top - spec.floes.front().floe.tessellation.z_bottom) *
                 ref_length / std::sqrt(3.0);
  } else {
    ref_length = std::numeric_limits<double>::infinity();
    for (std::size_t id = 0; id < sys.state.size(); ++id) {
      const geometry::Aabb box = sys.shapes->body[sys.state.shape[id]].aabb();
      ref_length = std::min(ref_length, (box.hi - box.lo).maxCoeff());
    }
  }
  cp.skin = skin_ratio * ref_length;
  auto contact_term = std::make_unique<contact::ContactModel>(*sys.shapes, cp);
  out.interactions.contact = contact_term.get();
  if (beam_set) {
    auto coupling = std::make_unique<BondContactCoupling>(beam_set, contact_term.get(), std::move(faces));
    out.interactions.beams = beam_set;
    out.interactions.coupling = coupling.get();
    sys.terms.push_back(std::move(beam_term));
    sys.terms.push_back(std::move(coupling));
  }
  sys.terms.push_back(std::move(contact_term));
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
  if (!spec.floes.empty() || spec.contact) build_floes_and_contact(spec, sys, out);
  if (spec.ridging) {
    out.ridging = build_ridging(spec.ridging->params, sys);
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
  }
  return out;
}

integrate::SimulationParams simulation_params(const CaseSpec& spec) {
  integrate::SimulationParams p;
  p.dt_auto = !spec.run.dt.has_value();
  p.dt = spec.run.dt.value_or(0.0);
  p.dt_safety = spec.run.dt_safety;
  p.allow_unstable = spec.run.allow_unstable;
  return p;
}

}  // namespace ridgedem::scene
