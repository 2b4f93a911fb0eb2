// Rung `contact` — contact across a periodic boundary along y (broad_phase.hpp set_periodic_y,
// periodic_image.hpp; the ridging scene's `lateral = "periodic"`).
//
// Claims and independent references:
//  1. Broad phase = brute force over images. At every rebuild the candidate list equals, as a set of (pair,
//     shift), the all-pairs brute force "box_i overlaps box_j + s W e_y" over the AABBs inflated by skin/2, for
//     every integer s in a range far wider than the bodies drift (|s| <= 6), minus pairs of two non-free bodies
//     and excluded pairs, with y-invariant bodies met only at s = 0; between rebuilds every pair whose CURRENT
//     (shifted) AABBs overlap is listed with that shift. Bodies start anywhere in y ∈ [−2W, 3W] (positions
//     are never wrapped) and move and spin across the seam; a y-invariant slab spans the channel. Exact set
//     equality: no tolerance. This fails if a seam pair is missed, reported twice or with the wrong shift.
//  2. A contact across the seam is the contact without the seam: body B at y_B near W touching body A near y = 0
//     through B's image, against the same two bodies with B placed at y_B − W in a non-periodic model. Over a
//     prescribed sliding, rotating trajectory (elastic, viscous, plastic-capped and frictional history all
//     active) the forces and torques on both bodies agree to 1e-9 of the force scale. Why not bit-identical:
//     the two scenes pose B's vertices from centroids that differ by W, so vertex coordinates differ by ~1 ulp
//     of W (~2e-16 m); the overlap volume, whose depth is ~1e-3 m, then differs by ~1e-13 relative, amplified by
//     the clipping's conditioning; 1e-9 leaves a wide margin while a wrong shift (an O(1) error) or a torque
//     about the wrong centroid (an error ~ W × force) fails by many orders.
#include <catch2/catch.hpp>
#include <algorithm>
#include <set>
#include <tuple>

#include "contact/broad_phase.hpp"
#include "contact/contact_history.hpp"
#include "contact/contact_model.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "geometry/mass_properties.hpp"

using namespace ridgedem;
using namespace ridgedem::contact;

namespace {

Quat random_rotation(Rng& rng) {
  return Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
}

using Cand = std::pair<std::uint64_t, std::int32_t>;

std::vector<Cand> brute(const ParticleState& s, const std::vector<geometry::Aabb>& box, double W,
                        const std::vector<std::uint8_t>& inv, const BroadPhase::Exclusion& ex) {
  std::vector<Cand> out;
  const std::int32_t n = static_cast<std::int32_t>(s.size());
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j) {
      if (!s.is_free(i) && !s.is_free(j)) continue;
      if (ex && ex(i, j)) continue;
      const bool invariant = inv[i] || inv[j];
      for (int sh = -6; sh <= 6; ++sh) {
        if (invariant && sh != 0) continue;
        geometry::Aabb bj = box[j];
        bj.lo.y() += sh * W;
        bj.hi.y() += sh * W;
        if (box[i].overlaps(bj)) out.emplace_back(pair_key(i, j), sh);
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<geometry::Aabb> inflated(const geometry::PosedShapes& sh, double h) {
  auto b = sh.aabb;
  for (auto& a : b) {
    a.lo.array() -= h;
    a.hi.array() += h;
  }
  return b;
}

}  // namespace

TEST_CASE("periodic broad phase equals brute force over images", "[contact][broad][periodic]") {
  const double W = 2.0, skin = 0.04, dt = 2e-3;
  Rng rng(17);
  ParticleState s;
  geometry::PosedShapes shapes;
  std::vector<Vec3> v, w;
  shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(0.1, 0.07, 0.05)));
  shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(0.2, 0.2, 0.02)));   // thin plate
  shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(0.5, 12.0, 0.1)));  // y-invariant slab
  for (int k = 0; k < 250; ++k) {
    const int shape = k % 3 == 0 ? 1 : 0;
    const Motion m = k % 17 == 0 ? Motion::fixed : (k % 23 == 0 ? Motion::kinematic : Motion::free);
    s.add(Vec3(rng.uniform(0, 2.5), rng.uniform(-2 * W, 3 * W), rng.uniform(0, 0.6)), random_rotation(rng), 1.0,
          Vec3::Ones(), shape, m);
    v.push_back(Vec3(rng.uniform(-1, 1), rng.uniform(-2, 2), rng.uniform(-0.5, 0.5)));
    w.push_back(Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)));
  }
  const std::int32_t slab = s.add(Vec3(1.2, 0.5 * W, 0.3), Quat::Identity(), 1.0, Vec3::Ones(), 2, Motion::fixed);
  v.push_back(Vec3::Zero());
  w.push_back(Vec3::Zero());
  std::vector<std::uint8_t> inv(s.size(), 0);
  inv[slab] = 1;
  const BroadPhase::Exclusion ex = [](std::int32_t i, std::int32_t j) { return (i + 3 * j) % 7 == 0; };

  BroadPhase bp(skin);
  bp.set_exclusion(ex);
  bp.set_periodic_y(W, inv);
  int rebuilds = 0, seam_pairs = 0, slab_pairs = 0;
  for (int step = 0; step < 250; ++step) {
    shapes.update(s);
    const bool rebuilt = bp.update(s, shapes);
    const auto& keys = bp.pairs();
    REQUIRE(bp.shifts().size() == keys.size());
    REQUIRE(std::is_sorted(keys.begin(), keys.end()));
    REQUIRE(std::adjacent_find(keys.begin(), keys.end()) == keys.end());
    std::vector<Cand> list;
    for (std::size_t k = 0; k < keys.size(); ++k) list.emplace_back(keys[k], bp.shifts()[k]);
    if (rebuilt) {
      ++rebuilds;
      REQUIRE(list == brute(s, inflated(shapes, 0.5 * skin), W, inv, ex));
      for (const auto& c : list) {
        seam_pairs += c.second != 0;
        slab_pairs += key_second(c.first) == slab;
      }
    }
    for (const auto& c : brute(s, shapes.aabb, W, inv, ex)) REQUIRE(std::binary_search(list.begin(), list.end(), c));
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.motion[i] == Motion::fixed) continue;
      s.x[i] += dt * v[i];
      const Vec3 th = dt * w[i];
      const double a = th.norm();
      if (a > 0) s.q[i] = (Quat(Eigen::AngleAxisd(a, th / a)) * s.q[i]).normalized();
    }
  }
  INFO("rebuilds " << rebuilds << ", seam candidates " << seam_pairs << ", slab candidates " << slab_pairs);
  CHECK(rebuilds >= 5);
  CHECK(seam_pairs > 0);
  CHECK(slab_pairs > 0);
  CHECK(bp.rebuilds() == rebuilds);

  // A body wider than half the period that is not y-invariant is refused.
  ParticleState s2;
  geometry::PosedShapes sh2;
  sh2.body.push_back(geometry::ConvexPolyhedron::box(Vec3(0.1, 0.6 * W, 0.1)));
  s2.add(Vec3::Zero(), Quat::Identity(), 1.0, Vec3::Ones(), 0, Motion::free);
  sh2.update(s2);
  BroadPhase bp2(0.0);
  bp2.set_periodic_y(W);
  CHECK_THROWS_AS(bp2.update(s2, sh2), GeometryError);
}

TEST_CASE("a contact across the seam gives the force of the same pair without the seam", "[contact][periodic]") {
  const double W = 1.5;
  ContactParams cp;
  cp.k_v = 2.7e8;
  cp.damping_ratio = 0.3;
  cp.plastic_limit = 4e4;
  cp.friction = 0.6;
  cp.tangential_ratio = 0.5;
  cp.skin = 0.01;
  cp.torque = "exact";
  // Two hexagonal prisms: A near y = 0, B near y = W (its image at y_B − W touches A).
  std::vector<Vec2> hex;
  for (int k = 0; k < 6; ++k) hex.emplace_back(0.08 * std::cos(k * M_PI / 3 + 0.1), 0.07 * std::sin(k * M_PI / 3 + 0.1));
  const auto prism = geometry::ConvexPolyhedron::prism(hex, -0.05, 0.05);
  const auto pf = geometry::principal_form(prism);

  struct World {
    ParticleState s;
    geometry::PosedShapes shapes;
    std::unique_ptr<ContactModel> model;
  };
  auto make = [&](bool periodic) {
    World wd;
    wd.shapes.body.push_back(pf.body);
    wd.s.add(Vec3::Zero(), Quat::Identity(), 5.0, Vec3(0.01, 0.01, 0.02), 0, Motion::free);
    wd.s.add(Vec3::Zero(), Quat::Identity(), 4.0, Vec3(0.01, 0.01, 0.02), 0, Motion::free);
    wd.model = std::make_unique<ContactModel>(wd.shapes, cp);
    if (periodic) wd.model->broad_phase().set_periodic_y(W);
    return wd;
  };
  World per = make(true), flat = make(false);
  const double dt = 1e-4;
  double fscale = 0.0, worst = 0.0;
  int touching_steps = 0;
  for (int n = 0; n < 400; ++n) {
    const double t = n * dt;
    // A fixed trajectory: B approaches A (overlap grows to ~1/10 of the size), slides along x and spins.
    const Vec3 xa(0.0, 0.02, 0.0);
    const Vec3 xb_unwrapped(0.3 * t, 0.02 - 0.15 + 0.02 * t / (400 * dt) + 0.1 * t, 0.001 * std::sin(50 * t));
    const Quat qa(Eigen::AngleAxisd(0.2 * t, Vec3::UnitZ()));
    const Quat qb(Eigen::AngleAxisd(0.5 + 3.0 * t, Vec3(0.1, 0.2, 1.0).normalized()));
    const Vec3 va(0, 0, 0), vb(0.3, 0.12, 0.05 * std::cos(50 * t));
    const Vec3 wa(0, 0, 0.2), wb = 3.0 * Vec3(0.1, 0.2, 1.0).normalized();
    for (int k = 0; k < 2; ++k) {
      World& wd = k == 0 ? per : flat;
      ParticleState& s = wd.s;
      s.x[0] = xa;
      s.q[0] = qa;
      s.v[0] = va;
      s.omega[0] = wa;
      s.x[1] = xb_unwrapped + (k == 0 ? Vec3(0.0, W, 0.0) : Vec3::Zero());
      s.q[1] = qb;
      s.v[1] = vb;
      s.omega[1] = wb;
      for (std::size_t p = 0; p < 2; ++p) {
        s.force[p].setZero();
        s.torque[p].setZero();
      }
      wd.shapes.update(s);
      wd.model->accumulate(ForceContext{t, dt, n}, s);
    }
    touching_steps += per.model->carrying_contacts() > 0;
    REQUIRE(per.model->carrying_contacts() == flat.model->carrying_contacts());
    for (std::size_t p = 0; p < 2; ++p) {
      fscale = std::max(fscale, flat.s.force[p].norm());
      worst = std::max(worst, (per.s.force[p] - flat.s.force[p]).norm());
      worst = std::max(worst, (per.s.torque[p] - flat.s.torque[p]).norm() / 0.1);  // torque / body size
    }
  }
  INFO("steps in contact " << touching_steps << ", force scale " << fscale << " N, worst difference " << worst);
  REQUIRE(touching_steps > 100);
  REQUIRE(fscale > 0.0);
  CHECK(worst <= 1e-9 * fscale);
  CHECK(per.model->dissipated_friction() > 0.0);
  CHECK(std::abs(per.model->dissipated_friction() - flat.model->dissipated_friction()) <=
        1e-9 * flat.model->dissipated_friction());
}
