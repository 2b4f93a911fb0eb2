// ridgedem/integrate/instability_guard.hpp — detection of a run that has gone unstable: a non-finite state
// (exact) or the energy balance H = stored + dissipated − work_in growing beyond a tolerance (a heuristic for
// runaways). Throws InstabilityError naming when, where and why. MODEL.md §6.
#pragma once
#include <cstdint>
#include <deque>
#include <string>

#include "core/energy_ledger.hpp"
#include "core/particle_state.hpp"

namespace ridgedem::integrate {

// The energy test: H may not exceed its minimum over the window (the last `window` checks and this one) by more
// than rel_tol · S + floor, S = max over the window's earlier records of (|K| + |beam_elastic| +
// |contact_elastic| + dissipated + |work_in|) plus the spread of U_g + U_b over them (the current check is left
// out so a runaway cannot raise its own allowance), floor = 1e-9 (|U_g| + |U_b|).
// Why rel_tol = 100: with velocities synchronised to whole steps a STABLE oscillation with a = omega dt shows an
// apparent excess of up to a²/(4 − a²) times its conserved leapfrog energy (4.3 at 0.9 dt_crit, 100 at 0.995),
// while beyond the limit the energy grows by |lambda|² per step (|lambda| ≈ 1.09 at 1.001 dt_crit), i.e. by
// orders of magnitude within one interval. The leapfrog shadow energy cannot serve: for linear systems it stays
// conserved beyond the limit too.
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
