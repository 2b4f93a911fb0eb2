// ridgedem/integrate/instability_guard.hpp — detection of a run that has gone unstable.
//
// Every `interval` steps (and on demand) the guard checks
//   1. that every particle's x, q, v, omega, force and torque are finite, and
//   2. that H = stored + dissipated − work_in (constant for an exact integrator) has not grown above its minimum
//      over the window (the last `window` checks and this one) by more than rel_tol · S + floor, where
//      S = max over the window's earlier records of (|K| + |beam_elastic| + |contact_elastic| + dissipated +
//      |work_in|) plus the spread (max − min) of U_g + U_b over those records (potentials enter only through
//      their changes, their datum being arbitrary; the current check is left out of S so that a runaway cannot
//      raise its own allowance; at the first check of a run, with one earlier record, the spread runs up to now), and
//      floor = 1e-9 (|U_g| + |U_b|) absorbs round-off. This is a heuristic for runaways; the non-finite test is
//      exact.
//      Why rel_tol = 100 by default: with velocities synchronised to whole steps a STABLE linear oscillation
//      with a = omega dt shows an apparent energy excess of up to a²/(4 − a²) times its conserved leapfrog
//      ("shadow") energy ½ m v^{n−½}·v^{n+½} + U — 4.3 at dt = 0.9 dt_crit, 24 at 0.98, 100 at 0.995 — so a
//      small tolerance would false-alarm close to the limit. Beyond the limit the energy grows by a factor
//      |lambda|^2 per step (|lambda| ≈ 1.09 already at 1.001 dt_crit), i.e. by orders of magnitude within one
//      check interval, so the guard still fires long before overflow. The shadow energy itself cannot serve:
//      for linear systems it stays exactly conserved beyond the limit too.
// An explicit step above the stability limit grows exponentially, so either test fires within a few checks.
// On failure it throws InstabilityError naming when (t, step), where (particle id, position) and why.
// The Simulation snapshots its state at every passed check ("last good state") before the guard can fire,
// so a driver can write a checkpoint of finite data instead of NaNs.
#pragma once
#include <cstdint>
#include <deque>
#include <string>

#include "core/energy_ledger.hpp"
#include "core/particle_state.hpp"

namespace ridgedem::integrate {

struct GuardParams {
  bool enabled = true;
  std::int64_t interval = 100;  ///< steps between checks
  int window = 10;              ///< checks over which energy growth is measured
  double rel_tol = 100.0;       ///< allowed growth of H relative to S over the window (see above)
};

class InstabilityGuard {
 public:
  explicit InstabilityGuard(const GuardParams& p = {}) : p_(p) {}

  const GuardParams& params() const { return p_; }
  bool due(std::int64_t step) const { return p_.enabled && p_.interval > 0 && step % p_.interval == 0; }

  /// Throws InstabilityError if the state is non-finite or the energy grew without a source; otherwise records
  /// this check. `dt` and `dt_crit` only enter the message.
  void check(const ParticleState& s, const EnergyLedger& ledger, double time, std::int64_t step, double dt,
             double dt_crit);

  /// Scans for the first non-finite particle; returns its id or -1. `what` names the offending field.
  static std::int64_t first_non_finite(const ParticleState& s, std::string& what);

  struct Record {
    double H = 0.0, S = 0.0, potential = 0.0;  ///< [J] at one check: H, S (without the U spread), U_g + U_b
  };
  /// The recorded checks (oldest first), for checkpoints.
  const std::deque<Record>& history() const { return h_; }
  void set_history(const std::deque<Record>& h) { h_ = h; }

 private:
  GuardParams p_;
  std::deque<Record> h_;
};

}  // namespace ridgedem::integrate
