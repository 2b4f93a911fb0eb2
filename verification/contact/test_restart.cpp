// needs: overlap integrate
// Rung `contact` — checkpoint exactness of the contact term (ContactModel::save_history / restore_history).
//
// Claim: a run with contacts that is checkpointed at step N (particle state + Simulation::checkpoint() + the
// contact term's history blob) and resumed in a freshly built System and ContactModel continues BIT FOR BIT
// like the uninterrupted run: positions, orientations, half-step velocities, forces and torques, the stored
// contact energy and the cumulative viscous, plastic and frictional dissipation are identical (==, no
// tolerance). Reference: the uninterrupted run itself; the claim is exact because the blob carries every piece
// of per-pair state (V_p, f_t, A_ref, f_rest of the trapezoidal viscous booking, the per-contact energies) and
// the cumulative totals, and the broad phase rebuilt at the restart yields a (possibly different) superset of
// the touching pairs whose extra candidates contribute exact zeros (contact_model.hpp).
// The scene must exercise all of that history, so it is not the benchmark's elastic pile: the 512-cell Voronoi
// box with the default energy-conserving law and exact torque, damping zeta_c = 0.2, a plastic limit of 20 kPa
// (below the ~30 kPa contact pressure of the initial 0.1 % overlaps, so many contacts yield), Coulomb friction
// tan 0.5 and a 0.2 mm skin so that the Verlet list is rebuilt after the restart at a different step than in the
// reference. The test checks that V_p > 0, f_t != 0, plastic and frictional dissipation > 0 at the checkpoint
// and that a rebuild happens after it, so it can fail if any of those parts of the history were dropped.
// Also: restore_history(save_history()) reproduces the blob byte for byte, and a truncated blob throws.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "voronoi_box_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
const std::string kObj = std::string(RIDGEDEM_DATA_DIR) + "/voronoi-box-512.obj";

contact::ContactParams restart_params() {
  contact::ContactParams p;
  p.law = "volume_potential";
  p.k_v = 1e8;
  p.damping_ratio = 0.2;
  p.plastic_limit = 2e4;
  p.friction = std::tan(0.5);
  p.tangential_ratio = 0.5;
  p.torque = "exact";
  p.skin = 2e-4;
  return p;
}

void require_same_state(const ParticleState& a, const ParticleState& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("particle " << i);
    REQUIRE((a.x[i].array() == b.x[i].array()).all());
    REQUIRE(a.q[i].coeffs() == b.q[i].coeffs());
    REQUIRE((a.v[i].array() == b.v[i].array()).all());
    REQUIRE((a.omega[i].array() == b.omega[i].array()).all());
    REQUIRE((a.force[i].array() == b.force[i].array()).all());
    REQUIRE((a.torque[i].array() == b.torque[i].array()).all());
  }
}
}  // namespace

TEST_CASE("contact run resumed from a checkpoint continues bit for bit", "[contact][restart]") {
  const int n_before = 40, n_after = 60;
  // Imported once (the OBJ import is not reproducible bit for bit between calls: voronoi_box_scene.hpp); a
  // restart re-creates the System from the same case data, which this models.
  const auto cells = geometry::import_obj_file(kObj);
  auto ref_vb = make_voronoi_box(cells, restart_params());
  auto* ref_cm = ref_vb.contact;
  integrate::Simulation ref(std::move(ref_vb.sys), sim_params(1e-4));
  for (int k = 0; k < n_before; ++k) ref.step();

  // Checkpoint: what run/run_case writes (state, integrator checkpoint, term histories).
  const ParticleState saved_state = ref.system().state;
  const integrate::SimulationCheckpoint cp = ref.checkpoint();
  const std::vector<std::uint8_t> blob = ref_cm->save_history();

  // The history in the checkpoint is non-trivial.
  std::size_t plastic = 0, sliding = 0;
  for (const auto& r : ref_cm->history().records()) {
    plastic += r.v_p > 0.0 ? 1 : 0;
    sliding += r.f_t.squaredNorm() > 0.0 ? 1 : 0;
  }
  INFO("records " << ref_cm->history().size() << ", with V_p > 0: " << plastic << ", with f_t != 0: " << sliding);
  REQUIRE(plastic > 100);
  REQUIRE(sliding > 1000);
  REQUIRE(ref_cm->dissipated_plastic() > 0.0);
  REQUIRE(ref_cm->dissipated_friction() > 0.0);
  REQUIRE(ref_cm->dissipated_viscous() != 0.0);

  const auto rebuilds_at_checkpoint = ref_cm->broad_phase().rebuilds();
  for (int k = 0; k < n_after; ++k) ref.step();
  REQUIRE(ref_cm->broad_phase().rebuilds() > rebuilds_at_checkpoint);  // the reference rebuilt on its own schedule

  // Resume in a freshly built system and model.
  auto vb = make_voronoi_box(cells, restart_params());
  auto* cm = vb.contact;
  vb.sys.state = saved_state;
  cm->restore_history(blob);
  REQUIRE(cm->save_history() == blob);
  integrate::Simulation again(std::move(vb.sys), sim_params(1e-4), cp);
  for (int k = 0; k < n_after; ++k) again.step();

  require_same_state(ref.system().state, again.system().state);
  REQUIRE(again.step_index() == ref.step_index());
  REQUIRE(cm->stored() == ref_cm->stored());
  REQUIRE(cm->dissipated_viscous() == ref_cm->dissipated_viscous());
  REQUIRE(cm->dissipated_plastic() == ref_cm->dissipated_plastic());
  REQUIRE(cm->dissipated_friction() == ref_cm->dissipated_friction());
  REQUIRE(cm->carrying_contacts() == ref_cm->carrying_contacts());
  const auto La = again.ledger(), Lr = ref.ledger();
  REQUIRE(La.kinetic == Lr.kinetic);
  REQUIRE(La.contact_elastic == Lr.contact_elastic);
  // Every touching record matches the reference's record of the same pair, field by field.
  std::size_t touching = 0;
  for (const auto& r : ref_cm->history().records()) {
    if (!r.touching) continue;
    ++touching;
    const auto* o = cm->history().find(contact::key_first(r.key), contact::key_second(r.key));
    REQUIRE(o != nullptr);
    REQUIRE(o->v_p == r.v_p);
    REQUIRE((o->f_t.array() == r.f_t.array()).all());
    REQUIRE(o->a_ref == r.a_ref);
    REQUIRE(o->f_rest == r.f_rest);
    REQUIRE(o->w_viscous == r.w_viscous);
    REQUIRE(o->w_plastic == r.w_plastic);
    REQUIRE(o->w_friction == r.w_friction);
  }
  REQUIRE(touching > 1000);
}

TEST_CASE("a malformed contact history blob is rejected", "[contact][restart]") {
  const auto cells = geometry::import_obj_file(kObj);
  auto vb = make_voronoi_box(cells, restart_params());
  integrate::Simulation sim(std::move(vb.sys), sim_params(1e-4));
  sim.step();
  auto blob = vb.contact->save_history();
  auto cut = blob;
  cut.resize(blob.size() / 2);
  auto fresh = make_voronoi_box(cells, restart_params());
  REQUIRE_THROWS_AS(fresh.contact->restore_history(cut), Error);
  auto longer = blob;
  longer.push_back(0);
  REQUIRE_THROWS_AS(fresh.contact->restore_history(longer), Error);
  fresh.contact->restore_history(blob);
  REQUIRE(fresh.contact->save_history() == blob);
}
