// Rung `ridging` — the kinematic far field (`ridging.far_field = "kinematic"`, scene/far_field.hpp, MODEL.md §7.5)
// and the release of prescribed particles (integrate::Simulation::release, MODEL.md §6).
//
// Claims and references:
//  1. Release at rest is seamless. The small S1 floe of ridging_fixture.hpp (6 m long here) floats at its
//     hydrostatic draft and moves with the push velocity v; setting kinematic cells free at t = 0 (by hand,
//     Simulation::release) must not kick them: after 200 steps |v − v e_x| < 0.1 dt g. Reference: the floating
//     equilibrium (the floe is built at the draft ρ_i/ρ_w h). A release that did not add buoyancy (or gravity) to
//     F^n kicks by dt g in the first step; the cells free from the start are printed for comparison.
//     The far field's beams are those of the lattice: every beam's damping coefficients β (configured from the
//     two-particle modes, where a prescribed end counts as infinitely heavy) equal the far-field-off scene's bit
//     for bit, and so does the stable-step estimate (the far field counts as free for it) — a far field set
//     kinematic before its beams were built had β = 0 inside it (undamped once released) and a 2.8× larger step.
//  2. The ledger stays closed through a release. The energies a released cell brings (kinetic, gravity and
//     buoyancy potential) are booked into the prescribed motion's work: the closure (stored + dissipated − work in)
//     is unchanged by a release to 1e-9 of the released energy (round-off of sums of ~10^2 terms), while the
//     released energy itself is far from zero (> 1e-3 J here: without the booking the closure would jump by it).
//  3. A ridging run with the far field (floe 6 m × 2 m, far_field_distance "auto" = 5 l_c = 3.41 m, 0.15 m pushed
//     at 0.2 m/s, through the floe's first failure against the rigid floe): cells start kinematic behind the
//     release line, some are set free as the front breaks (the line moves back), every cell still kinematic at the
//     end (a step on which the rule was applied) lies behind the release line of that state (far_field.hpp),
//     the ridging force rises and beams break, and the energy ledger closes within 3 % of the work in — the
//     end-to-end rung's tolerance (test_end_to_end.cpp), whose reason holds here too; a release whose energies
//     were not booked would miss by the buoyancy potential of the released cells (claim 2: ~0.08 J a cell,
//     against a work in of a few J).
//     Why only 0.15 m: this small floe carries the force of a whole ridge on 2 m of width at 4× the paper's speed.
//     Pushed on, it softens beams 0.45 m in front of the far field's edge at t = 1.05 s (that edge is a clamp — no
//     heave, no pitch — like the pusher strip, where the lattice run of the same floe softens beams at t = 1.2 s),
//     and the rule answers by releasing the whole far field within 0.1 s: it errs towards the full lattice.
//  4. Bit-exact restart across releases: a Simulation restarted from the checkpoint taken mid-run (state arrays,
//     term histories, SimulationCheckpoint with its released list) on a freshly built scene continues with the
//     same bits (positions, released list) as the uninterrupted run — the releases after the restart included.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ridging_fixture.hpp"
#include "scene/far_field.hpp"

using namespace ridgedem;

namespace {

scene::RidgingParams far_field_params() { return verify::far_field_ridging_params(); }

constexpr double kPush = 0.15;  // m pushed in the ridging run (see claim 3)
constexpr double kSafety = 0.8;  // dt = 0.8 x the stable-step estimate (run.dt = "auto")

double closure(const EnergyLedger& e) { return e.stored() + e.dissipated() - e.work_in; }

}  // namespace

TEST_CASE("far field: cells set free at rest keep the push velocity, and the ledger books their energies",
          "[ridging][far_field]") {
  const auto p = far_field_params();
  const auto run = verify::start_ridging(p, kSafety);
  integrate::Simulation& sim = *run->sim;
  const auto& rs = run->rs;
  REQUIRE(rs.far_field.size() > 20);
  {
    auto pl = p;
    pl.far_field_kinematic = false;
    const auto lat = verify::start_ridging(pl, kSafety);
    const auto& bl = lat->rs.beams->beams();
    const auto& bf = rs.beams->beams();
    REQUIRE(bl.size() == bf.size());
    bool same = true;
    for (std::size_t b = 0; b < bl.size(); ++b) same = same && bl[b].beta == bf[b].beta;
    CHECK(same);
    CHECK(lat->sim->dt() == sim.dt());
  }
  // Claim 2: the closure before and after releasing half the far field at t = 0.
  std::vector<std::int32_t> ids;
  for (std::size_t k = 0; k < rs.far_field.size(); k += 2) ids.push_back(rs.far_field[k]);
  std::sort(ids.begin(), ids.end());
  const EnergyLedger e0 = sim.ledger();
  sim.release(ids);
  const EnergyLedger e1 = sim.ledger();
  const double booked = e1.work_in - e0.work_in;
  std::printf("far field release: %zu cells, booked %.6g J, closure %.12g -> %.12g J\n", ids.size(), booked,
              closure(e0), closure(e1));
  CHECK(std::abs(booked) > 1e-3);
  CHECK(std::abs(closure(e1) - closure(e0)) <= 1e-9 * std::abs(booked));
  for (std::int32_t id : ids) REQUIRE(sim.system().state.motion[id] == Motion::free);
  CHECK_THROWS_AS(sim.release({ids.front()}), Error);  // already free

  // Claim 1: no kick.
  for (int k = 0; k < 200; ++k) sim.step();
  double worst = 0.0, worst_kept = 0.0;
  for (std::int32_t id : ids) worst = std::max(worst, (sim.velocity(id) - Vec3(p.velocity, 0, 0)).norm());
  for (std::int32_t id : rs.floe)  // cells free from the start, for comparison
    if (std::find(rs.far_field.begin(), rs.far_field.end(), id) == rs.far_field.end() &&
        sim.system().state.is_free(id))
      worst_kept = std::max(worst_kept, (sim.velocity(id) - Vec3(p.velocity, 0, 0)).norm());
  const double kick = sim.dt() * 9.81;  // what one step without buoyancy (or gravity) would give
  std::printf("far field release: largest |v - v_push| after 200 steps %.3g m/s (free from the start: %.3g m/s; "
              "one step of g: %.3g m/s)\n", worst, worst_kept, kick);
  CHECK(worst < 0.1 * kick);
}

TEST_CASE("far field: a ridging run sets the far field free as the ridge grows; ledger; bit-exact restart",
          "[ridging][far_field]") {
  const auto p = far_field_params();
  const auto run = verify::start_ridging(p, kSafety);
  integrate::Simulation& sim = *run->sim;
  const auto& rs = run->rs;
  const scene::RidgeProbe& probe = *run->probe;
  const auto* ff = dynamic_cast<const scene::FarField*>(sim.system().controller.get());
  REQUIRE(ff != nullptr);
  const std::size_t members = rs.far_field.size();
  REQUIRE(members > 20);
  const double xr0 = ff->release_line(sim.system().state);
  CHECK(xr0 == Approx(rs.rigid_front_x - rs.params.far_field_distance).epsilon(1e-12));

  const double total0 = closure(sim.ledger());
  const double t_end = kPush / p.velocity;
  // End on a step where the controller has just selected (a multiple of its interval): the end state's rule holds.
  const std::int64_t every = ff->interval_steps(sim.dt());
  const std::int64_t n_end = (static_cast<std::int64_t>(std::ceil(t_end / sim.dt() - 0.5)) / every + 1) * every;
  const std::int64_t n_cut = n_end / 2;
  double f_max = 0.0;
  // Checkpoint at n_cut (what run_case writes: dynamic state, term histories, the integrator's checkpoint).
  ParticleState cut_state;
  std::vector<std::vector<std::uint8_t>> cut_terms;
  integrate::SimulationCheckpoint cut_sim;
  std::size_t released_at_cut = 0;
  while (sim.step_index() < n_end) {
    sim.step();
    f_max = std::max(f_max, probe.ridging_force(sim.system().state));
    if (sim.step_index() == n_cut) {
      cut_state = sim.system().state;
      for (const auto& t : sim.system().terms) cut_terms.push_back(t->save_history());
      cut_sim = sim.checkpoint();
      released_at_cut = sim.released().size();
    }
  }
  sim.check();
  const auto& st = sim.system().state;
  std::size_t kinematic = 0, broken = 0;
  for (std::int32_t id : rs.far_field) kinematic += st.motion[id] == Motion::kinematic;
  for (std::size_t b = 0; b < rs.beams->size(); ++b) broken += rs.beams->state(b) == bonds::BondState::broken;
  const double xr1 = ff->release_line(st);
  double rearmost_free = 1e300, frontmost_kin = -1e300;
  for (std::int32_t id : rs.far_field) {
    if (st.motion[id] == Motion::kinematic) frontmost_kin = std::max(frontmost_kin, st.x[id].x());
    else rearmost_free = std::min(rearmost_free, st.x[id].x());
  }
  const EnergyLedger e1 = sim.ledger();
  const double mismatch = closure(e1) - total0;
  std::printf("far field run: %zu members, %zu released (%zu at the cut), %zu still kinematic; release line %.3f -> "
              "%.3f m; frontmost kinematic x %.3f, rearmost released x %.3f; Fmax %.3g N; broken %zu; work in %.4g J, "
              "mismatch %.3g J (%.3g %%)\n",
              members, sim.released().size(), released_at_cut, kinematic, xr0, xr1, frontmost_kin, rearmost_free,
              f_max, broken, e1.work_in, mismatch, 100 * mismatch / e1.work_in);
  CHECK(sim.released().size() > 0);
  CHECK(kinematic > 0);
  CHECK(sim.released().size() + kinematic == members);
  CHECK(xr1 < xr0 - p.cell_size);  // the rubble moved the line back
  CHECK(frontmost_kin <= xr1);
  CHECK(f_max > 0.0);
  CHECK(broken > 0);
  CHECK(std::abs(mismatch) < 0.03 * e1.work_in);

  // Claim 4: restart from the cut on a freshly built scene.
  REQUIRE(released_at_cut < sim.released().size());  // releases happen after the cut too
  integrate::System sys = verify::empty_system();
  scene::RidgingScene rs2 = scene::build_ridging(p, sys);
  rs2.coupling->set_exposed_faces(&sys.exposed_faces);  // as run_case does: the restore fills the drag mask
  ParticleState& s2 = sys.state;
  s2.x = cut_state.x;
  s2.q = cut_state.q;
  s2.v = cut_state.v;
  s2.omega = cut_state.omega;
  s2.force = cut_state.force;
  s2.torque = cut_state.torque;
  for (std::size_t k = 0; k < sys.terms.size(); ++k) {
    sys.terms[k]->restore_history(cut_terms[k]);
    sys.terms[k]->restored(s2);
  }
  integrate::SimulationParams sp;
  sp.dt_auto = true;
  sp.dt_safety = kSafety;
  integrate::Simulation sim2(std::move(sys), sp, cut_sim);
  rs2.coupling->set_exposed_faces(&sim2.system().exposed_faces);
  while (sim2.step_index() < n_end) sim2.step();
  const auto& st2 = sim2.system().state;
  bool same = sim2.released() == sim.released();
  for (std::size_t i = 0; same && i < st.size(); ++i) same = st2.x[i] == st.x[i] && st2.q[i].coeffs() == st.q[i].coeffs();
  CHECK(same);
}
