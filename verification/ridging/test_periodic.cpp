// Rung `ridging` — the periodic lateral boundary (`ridging.lateral = "periodic"`, scene/ridging_setup.hpp): beams
// across the seam and a short periodic ridging run.
//
// Claims and independent references:
//  1. Seamless lattice. A y-periodic floe (scene/floe_builder.hpp on a periodic_y tessellation) has beams across
//     the seam that join cell i to the image of cell j at x_j ± W e_y (Beam::image, offset = ±W e_y), with the
//     rest length of the unwrapped neighbour, L0 = |c_j + shift W e_y − c_i|. Under the affine field
//     x -> F x with F = [[1 + e, 0, 0], [γ, 1, 0], [0, 0, 1]] (F e_y = e_y, so the period and every image offset
//     are preserved — the only affine maps a fixed period admits besides translations) every beam, seam or not,
//     carries exactly the axial force of its own chord: N = E A (l² − L0²)/((l + L0) L0) with l = |F d0|
//     (beam.hpp; analytic, no relaxation). Tolerance 1e-9 of E A e: u = (l² − L0²)/(l + L0) is evaluated in two
//     ways whose round-off is ~1e-16 L0 against u ~ e L0 = 1e-4 L0. A seam beam that used x_j instead of its
//     image would carry a force ~W/d̄ × E A, far outside. For γ = 0 this is the uniform-tension statement: the
//     beam strain N/(E A) = e cos²θ0 + O(e²) at the seam exactly as inside (checked to 2 e², the O(e²) term).
//  2. Translation invariance: translating the stretched floe by (0.37 m, W, 0) leaves every beam load unchanged
//     to 1e-9 of the largest load (round-off of positions ~1e-16 × W against chords ~d̄).
//  3. A short periodic ridging run (the small S1 scene of ridging_fixture.hpp, lateral periodic, 0.5 m pushed
//     at 0.2 m/s): no side floes, the rigid floe spans y ∈ [−W, 2W]; the run stays finite (sim.check()), the
//     ridging force rises from zero, contacts across the seam occur (candidates with a nonzero image shift), and
//     the energy ledger closes within 3 % of the work in. Before the run, every beam across the seam is found
//     by the periodic broad phase with the image shift of the beam's offset, and excluded from contact (the
//     beam-joined exclusion works across the seam), and the ridge profile is the same when the whole floe is
//     moved by whole periods along y (the probe's lines test boxes modulo W), the end-to-end rung's tolerance (an image pair that
//     created or lost energy — e.g. a torque about the wrong centroid — would break the balance).
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ridging_fixture.hpp"
#include "scene/floe_builder.hpp"

using namespace ridgedem;

namespace {

struct PeriodicFloe {
  integrate::System sys;
  scene::BuiltFloe floe;
  double W = 0.0;
};

PeriodicFloe periodic_floe() {
  PeriodicFloe pf;
  const double h = 0.095;
  scene::FloeSpec spec;
  auto& tp = spec.tessellation;
  tp.length = 2.0;
  tp.width = 1.2;
  tp.z_bottom = -0.93 * h;
  tp.z_top = 0.07 * h;
  tp.mean_size = 1.5 * h;
  tp.seed = 4;
  tp.lloyd_relaxation = 1.8;
  tp.periodic_y = true;
  spec.density = 930.0;
  spec.material.E = 27e6;
  spec.material.nu = 0.3;
  pf.W = tp.width;
  pf.floe = scene::add_floe(spec, pf.sys);
  return pf;
}

}  // namespace

TEST_CASE("periodic floe: seam beams join the images, affine stretch gives each beam its chord's force",
          "[ridging][periodic][beam]") {
  PeriodicFloe pf = periodic_floe();
  ParticleState& s = pf.sys.state;
  const auto& tess = pf.floe.tessellation;
  int seam = 0;
  for (std::size_t b = 0; b < pf.floe.beams.size(); ++b) {
    const bonds::Beam& bm = pf.floe.beams[b];
    const auto& f = tess.faces[b];
    REQUIRE(bm.image == (f.shift != 0));
    if (!bm.image) continue;
    ++seam;
    CHECK(bm.offset.isApprox(Vec3(0.0, f.shift * pf.W, 0.0), 1e-15));
    const Vec2 d = tess.cells[f.j].centroid + Vec2(0.0, f.shift * pf.W) - tess.cells[f.i].centroid;
    CHECK(std::abs(bm.L0 - d.norm()) <= 1e-12 * bm.L0);
  }
  INFO("seam beams " << seam << " of " << pf.floe.beams.size());
  REQUIRE(seam >= static_cast<int>(2.0 / (1.5 * 0.095)));

  bonds::BeamSet beams(pf.floe.beams, s);
  const std::vector<Vec3> x0 = s.x;
  auto loads_under = [&](const Mat3& F, const Vec3& t) {
    for (std::size_t k = 0; k < s.size(); ++k) {
      s.x[k] = F * x0[k] + t;
      s.force[k].setZero();
      s.torque[k].setZero();
    }
    beams.accumulate(ForceContext{0.0, 1e-5, 0}, s);
    std::vector<bonds::EndLoads> out;
    for (std::size_t b = 0; b < beams.size(); ++b) out.push_back(beams.loads(b));
    return out;
  };
  const double e = 1e-4;
  for (const double gamma : {0.0, 0.7e-4}) {
    Mat3 F = Mat3::Identity();
    F(0, 0) += e;
    F(1, 0) = gamma;
    const auto L = loads_under(F, Vec3::Zero());
    double worst = 0.0, worst_strain_seam = 0.0, worst_strain_inner = 0.0;
    for (std::size_t b = 0; b < beams.size(); ++b) {
      const bonds::Beam& bm = beams.beam(b);
      const Vec3 d0 = bonds::node2_position(bm, x0[bm.j]) - x0[bm.i];
      const Vec3 d = F * d0;
      const double l = d.norm();
      const double N_pred = bm.k_ax * (l * l - bm.L0 * bm.L0) / (l + bm.L0);
      const double N = L[b].f1.dot(d / l);
      worst = std::max(worst, std::abs(N - N_pred) / (bm.E * bm.sec.A * e));
      if (gamma == 0.0) {  // uniform tension: strain e cos^2(theta0) up to O(e^2)
        const double c = d0.x() / d0.norm();
        const double dev = std::abs(N / (bm.E * bm.sec.A) - e * c * c);
        (bm.image ? worst_strain_seam : worst_strain_inner) = std::max(bm.image ? worst_strain_seam : worst_strain_inner, dev);
      }
    }
    INFO("gamma " << gamma << ": worst |N - N_pred| / (E A e) = " << worst << "; strain deviation seam "
                  << worst_strain_seam << ", interior " << worst_strain_inner);
    CHECK(worst <= 1e-9);
    CHECK(worst_strain_seam <= 2.0 * e * e);
    CHECK(worst_strain_inner <= 2.0 * e * e);
  }
  // 2. Translation by one period (and along x) changes nothing.
  Mat3 F = Mat3::Identity();
  F(0, 0) += e;
  F(1, 0) = 0.5e-4;
  const auto A = loads_under(F, Vec3::Zero());
  const auto B = loads_under(F, Vec3(0.37, pf.W, 0.0));
  double fmax = 0.0, diff = 0.0;
  for (std::size_t b = 0; b < A.size(); ++b) {
    fmax = std::max({fmax, A[b].f1.norm(), A[b].m1.norm() / 0.1, A[b].m2.norm() / 0.1});
    diff = std::max({diff, (A[b].f1 - B[b].f1).norm(), (A[b].m1 - B[b].m1).norm() / 0.1,
                     (A[b].m2 - B[b].m2).norm() / 0.1});
  }
  INFO("largest load " << fmax << ", largest change under translation " << diff);
  CHECK(diff <= 1e-9 * fmax);
}

TEST_CASE("short periodic ridging run: runs, force rises, seam contacts, ledger closes", "[ridging][periodic]") {
  auto p = verify::small_ridging_params(0.2);
  p.side_floes = false;
  p.periodic_y = true;
  integrate::System sys = verify::empty_system();
  scene::RidgingScene rs = scene::build_ridging(p, sys);
  REQUIRE(rs.side.empty());
  const geometry::Aabb rigid_box =
      sys.shapes->body[sys.state.shape[rs.rigid]].transformed(sys.state.pose(rs.rigid)).aabb();
  CHECK(rigid_box.lo.y() <= -p.floe_width + 1e-9);
  CHECK(rigid_box.hi.y() >= 2.0 * p.floe_width - 1e-9);
  std::size_t image_beams = 0;
  for (const auto& bm : rs.beams->beams()) image_beams += bm.image;
  REQUIRE(image_beams > 0);
  REQUIRE(rs.contact->broad_phase().periodic());
  {
    // Seam neighbours are found by minimum image with the shift of their beam, and excluded while it is intact.
    geometry::PosedShapes ps = *sys.shapes;
    ps.update(sys.state);
    contact::BroadPhase raw(0.1 * p.cell_size);
    std::vector<std::uint8_t> inv(sys.state.size(), 0);
    inv[rs.rigid] = 1;
    raw.set_periodic_y(p.floe_width, inv);
    raw.update(sys.state, ps);
    contact::BroadPhase& used = rs.contact->broad_phase();
    used.update(sys.state, ps);
    int checked = 0;
    for (const auto& bm : rs.beams->beams()) {
      if (!bm.image) continue;
      if (!sys.state.is_free(bm.i) && !sys.state.is_free(bm.j)) continue;  // two pusher cells: never candidates
      const std::uint64_t key = contact::pair_key(std::min(bm.i, bm.j), std::max(bm.i, bm.j));
      const auto it = std::lower_bound(raw.pairs().begin(), raw.pairs().end(), key);
      REQUIRE((it != raw.pairs().end() && *it == key));
      const std::int32_t sh = raw.shifts()[it - raw.pairs().begin()];
      CHECK(sh * p.floe_width == (bm.i < bm.j ? bm.offset.y() : -bm.offset.y()));
      CHECK(!std::binary_search(used.pairs().begin(), used.pairs().end(), key));
      ++checked;
    }
    CHECK(checked > 0);
    used.invalidate();
  }

  {
    // The profile lines see the floe modulo W: the whole floe translated by ±W (and by 3W) along y gives the
    // same profile bit for bit (the boxes move by whole periods; the line test wraps them back).
    geometry::PosedShapes ps = *sys.shapes;
    ps.update(sys.state);
    scene::RidgeProbe probe0(rs);
    const scene::RidgeProfile ref = probe0.profile(sys.state, ps, 0.0);
    for (const double shift : {p.floe_width, -p.floe_width, 3.0 * p.floe_width}) {
      ParticleState moved = sys.state;
      for (std::int32_t id : rs.floe) moved.x[id].y() += shift;
      geometry::PosedShapes pm = *sys.shapes;
      pm.update(moved);
      const scene::RidgeProfile got = probe0.profile(moved, pm, 0.0);
      for (int l = 0; l < 3; ++l)
        for (std::size_t b = 0; b < ref.x.size(); ++b) {
          const double a = ref.bottom[l][b], c = got.bottom[l][b];
          REQUIRE(((std::isnan(a) && std::isnan(c)) || std::abs(a - c) < 1e-12));
        }
    }
  }

  integrate::SimulationParams sp;
  sp.dt_auto = true;
  sp.dt_safety = 0.5;
  integrate::Simulation sim(std::move(sys), sp);
  rs.coupling->set_exposed_faces(&sim.system().exposed_faces);
  scene::RidgeProbe probe(rs);
  const EnergyLedger e0 = sim.ledger();
  const double total0 = e0.stored() + e0.dissipated() - e0.work_in;
  const double f_first = probe.ridging_force(sim.system().state);
  double f_max = 0.0;
  std::size_t seam_candidates = 0, seam_touching = 0;
  const double t_end = 0.5 / p.velocity;
  std::int64_t n = 0;
  const auto w0 = std::chrono::steady_clock::now();
  while (sim.time() < t_end - 0.5 * sim.dt()) {
    sim.step();
    f_max = std::max(f_max, probe.ridging_force(sim.system().state));
    if (++n % 200 == 0) {
      const auto& bp = rs.contact->broad_phase();
      const auto& recs = rs.contact->history().records();
      for (std::size_t k = 0; k < recs.size(); ++k) {
        if (bp.shift_of(k, recs[k].key) == 0) continue;
        ++seam_candidates;
        seam_touching += recs[k].touching;
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  sim.check();
  std::size_t broken = 0;
  for (std::size_t b = 0; b < rs.beams->size(); ++b) broken += rs.beams->state(b) == bonds::BondState::broken;
  const EnergyLedger e1 = sim.ledger();
  const double mismatch = e1.stored() + e1.dissipated() - e1.work_in - total0;
  std::printf("periodic ridging: %zu particles, %zu beams (%zu across the seam), dt %.3e s, %lld steps, %.2f s wall; "
              "Fmax %.3g N; broken %zu; seam candidates %zu (touching %zu, sampled every 200 steps); work in %.4g J, "
              "mismatch %.3g J (%.3g %%)\n",
              sim.system().state.size(), rs.beams->size(), image_beams, sim.dt(), static_cast<long long>(n), wall,
              f_max, broken, seam_candidates, seam_touching, e1.work_in, mismatch, 100 * mismatch / e1.work_in);
  CHECK(f_first == 0.0);
  CHECK(f_max > 0.0);
  CHECK(seam_candidates > 0);
  REQUIRE(e1.work_in > 0.0);
  CHECK(std::abs(mismatch) < 0.03 * e1.work_in);
}
