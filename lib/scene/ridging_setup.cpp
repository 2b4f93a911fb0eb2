// ridgedem/scene/ridging_setup.cpp — builds the ridging scene (see the header).
#include "scene/ridging_setup.hpp"

#include <cmath>

#include "core/error.hpp"
#include "geometry/mass_properties.hpp"

namespace ridgedem::scene {

namespace {

void require_positive(const char* key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(key, std::to_string(v), "must be a positive number");
}
void require_nonnegative(const char* key, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw InputError(key, std::to_string(v), "must be zero or positive");
}

std::int32_t add_fixed(integrate::System& sys, const geometry::ConvexPolyhedron& world, double density) {
  const auto pf = geometry::principal_form(world);
  const std::int32_t shape = sys.add_shape(pf.body);
  return sys.state.add(pf.pose.x, pf.pose.q, density * pf.mass.volume, density * pf.mass.inertia.diagonal(), shape,
                       Motion::fixed);
}

}  // namespace

RidgingScene build_ridging(const RidgingParams& p, integrate::System& sys) {
  require_positive("ridging.h", p.h);
  require_positive("ridging.floe_length", p.floe_length);
  require_positive("ridging.floe_width", p.floe_width);
  require_positive("ridging.cell_size", p.cell_size);
  require_positive("ridging.ice_density", p.ice_density);
  require_positive("water.density", p.water_density);
  if (!(p.ice_density < p.water_density))
    throw InputError("ridging.ice_density", std::to_string(p.ice_density), "must be below the water density to float");
  require_positive("ridging.velocity", p.velocity);
  require_positive("ridging.pusher_strip", p.pusher_strip);
  require_positive("ridging.rigid_thickness", p.rigid_thickness);
  require_positive("ridging.rigid_length", p.rigid_length);
  require_nonnegative("ridging.initial_gap", p.initial_gap);
  require_nonnegative("ridging.front_amplitude", p.front_amplitude);
  if (!(p.rigid_slope_deg > 0.0 && p.rigid_slope_deg <= 90.0))
    throw InputError("ridging.rigid_slope", std::to_string(p.rigid_slope_deg), "must be in (0, 90] degrees");
  if (p.periodic_y && p.side_floes)
    throw InputError("ridging.lateral", "\"periodic\"", "periodic boundaries replace the side floes (set side_floes = false)");
  if (p.periodic_y && !(p.floe_width >= 4.0 * p.cell_size))
    throw InputError("ridging.floe_width", std::to_string(p.floe_width),
                     "a periodic channel needs a width of at least 4 cell sizes (rubble must stay below half the period)");
  if (p.side_floes) {
    require_positive("ridging.side_gap", p.side_gap);
    require_positive("ridging.side_width", p.side_width);
  }
  if (p.pusher_strip >= p.floe_length)
    throw InputError("ridging.pusher_strip", std::to_string(p.pusher_strip), "must be shorter than the floe");
  if (sys.state.size() != 0) throw Error("build_ridging: the system must be empty");

  RidgingScene rs;
  rs.params = p;
  const double draft_ratio = p.ice_density / p.water_density;

  // Deformable floe.
  FloeSpec fs;
  auto& tp = fs.tessellation;
  tp.length = p.floe_length;
  tp.width = p.floe_width;
  tp.z_bottom = p.water_level - draft_ratio * p.h;
  tp.z_top = p.water_level + (1.0 - draft_ratio) * p.h;
  tp.mean_size = p.cell_size;
  tp.seed = p.seed;
  tp.lloyd_tol = p.lloyd_tol;
  tp.lloyd_max_iter = p.lloyd_max_iter;
  tp.lloyd_relaxation = p.lloyd_relaxation;
  tp.periodic_y = p.periodic_y;
  if (p.front_amplitude > 0.0) {
    tp.uneven_front = true;
    tp.front_amplitude = p.front_amplitude;
    tp.front_correlation = p.front_correlation > 0.0 ? p.front_correlation : 3.0 * p.cell_size;
    tp.front_margin = std::max(2.0, p.front_amplitude / p.cell_size + 1.5);
  }
  fs.density = p.ice_density;
  fs.material = p.material;
  fs.motion = Motion::free;
  fs.velocity = Vec3(p.velocity, 0.0, 0.0);
  BuiltFloe floe = add_floe(fs, sys);
  rs.floe = floe.particles;
  rs.tessellation = floe.tessellation.stats;
  for (std::int32_t id : rs.floe) {
    if (sys.state.x[id].x() < p.pusher_strip) {
      sys.state.motion[id] = Motion::kinematic;
      sys.set_kinematic_velocity(id, Vec3(p.velocity, 0.0, 0.0), Vec3::Zero());
      rs.pusher.push_back(id);
    }
  }
  if (rs.pusher.empty())
    throw InputError("ridging.pusher_strip", std::to_string(p.pusher_strip), "selects no cell; make it at least one cell size");
  double x_front = 0.0;
  for (const auto& c : floe.tessellation.cells)
    for (const Vec2& v : c.polygon) x_front = std::max(x_front, v.x());

  // Rigid floe: fixed, hydrostatic level, undercut front ramp, spanning channel and side floes.
  const double tr = p.rigid_thickness;
  const double ztop_r = p.water_level + (1.0 - draft_ratio) * tr;
  const double zbot_r = p.water_level - draft_ratio * tr;
  const double ramp = tr / std::tan(p.rigid_slope_deg * M_PI / 180.0);
  rs.rigid_front_x = x_front + p.initial_gap;
  rs.rigid_bottom_front_x = rs.rigid_front_x + ramp;
  rs.rigid_top = ztop_r;
  rs.rigid_bottom = zbot_r;
  if (!(p.rigid_length > ramp))
    throw InputError("ridging.rigid_length", std::to_string(p.rigid_length),
                     "must exceed the horizontal extent of the sloped edge (" + std::to_string(ramp) + " m)");
  // Periodic: one period of margin each side (see the header); side floes: the rigid floe spans them too.
  const double y_margin = p.periodic_y ? p.floe_width : (p.side_floes ? p.side_gap + p.side_width : 0.0);
  const double y_lo = -y_margin, y_hi = p.floe_width + y_margin;
  {
    // Quadrilateral in the (x, z) plane, counter-clockwise, extruded along y: prism() extrudes along its local
    // z, so build it in (u, v, w) = (x, z, −y) and rotate by +90° about x, which maps (u, v, w) to (u, −w, v).
    const std::vector<Vec2> quad = {{rs.rigid_front_x, ztop_r},
                                    {rs.rigid_bottom_front_x, zbot_r},
                                    {rs.rigid_front_x + p.rigid_length, zbot_r},
                                    {rs.rigid_front_x + p.rigid_length, ztop_r}};
    const auto local = geometry::ConvexPolyhedron::prism(quad, -y_hi, -y_lo);
    const Pose rot{Vec3::Zero(), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()))};
    rs.rigid = add_fixed(sys, local.transformed(rot), p.ice_density);
  }

  // Side floes along the channel, from behind the floe to the end of the rigid floe.
  if (p.side_floes) {
    const double x0 = -p.cell_size, x1 = rs.rigid_front_x + p.rigid_length;
    const double z0 = p.water_level - draft_ratio * p.h, z1 = p.water_level + (1.0 - draft_ratio) * p.h;
    for (int s = 0; s < 2; ++s) {
      const double ya = s == 0 ? -p.side_gap - p.side_width : p.floe_width + p.side_gap;
      const Vec3 half(0.5 * (x1 - x0), 0.5 * p.side_width, 0.5 * (z1 - z0));
      auto box = geometry::ConvexPolyhedron::box(half);
      box.translate(Vec3(0.5 * (x0 + x1), ya + 0.5 * p.side_width, 0.5 * (z0 + z1)));
      rs.side.push_back(add_fixed(sys, box, p.ice_density));
    }
  }
  sys.exposed_faces.resize(sys.state.size(), 0xFFFFFFFFu);
  rs.is_ice.assign(sys.state.size(), 0);
  for (std::int32_t id : rs.floe) rs.is_ice[id] = 1;

  // Force terms: beams, then the bond→contact hand-over, then contacts.
  rs.n_beams = floe.beams.size();
  auto beams = std::make_unique<bonds::BeamSet>(std::move(floe.beams), sys.state, p.beam_options);
  contact::ContactParams cp = p.contact;
  if (!(cp.k_v > 0.0)) cp.k_v = p.material.E / p.cell_size;  // MODEL.md §4.3: k_V = E / l_c
  if (!(cp.a_ref > 0.0)) {
    // MODEL.md §4.3: A_ref = the mean shared-face area of the floe (h b̄), taken from the tessellation.
    double a = 0.0;
    for (const auto& f : floe.tessellation.faces) a += f.area;
    cp.a_ref = floe.tessellation.faces.empty() ? p.h * p.cell_size / std::sqrt(3.0) : a / floe.tessellation.faces.size();
  }
  if (!(cp.skin > 0.0)) cp.skin = 0.1 * p.cell_size;
  auto contact = std::make_unique<contact::ContactModel>(*sys.shapes, cp);
  if (p.periodic_y) {  // minimum-image contacts; the rigid floe spans the channel and is exempt from images
    std::vector<std::uint8_t> y_invariant(sys.state.size(), 0);
    y_invariant[rs.rigid] = 1;
    contact->broad_phase().set_periodic_y(p.floe_width, std::move(y_invariant));
  }
  auto coupling = std::make_unique<BondContactCoupling>(beams.get(), contact.get(), floe.beam_faces);
  rs.beams = beams.get();
  rs.contact = contact.get();
  rs.coupling = coupling.get();
  rs.params.contact = cp;
  sys.terms.push_back(std::move(beams));
  sys.terms.push_back(std::move(coupling));
  sys.terms.push_back(std::move(contact));
  return rs;
}

}  // namespace ridgedem::scene
