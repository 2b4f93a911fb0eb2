// ridgedem/run/ledger_monitor.hpp — the energy ledger's closure as a stability test (lib/MODEL.md §6).
//
// H = stored + dissipated − work_in is constant for an exact integrator. Its drift since the start,
//   closure = (H(t) − H(0)) / (work_in(t) + S_0),   S_0 = kinetic + beam and contact elastic energy at t = 0,
// is the share of the energy put in that the scheme made up. An explicit step above the stability limit of a
// fracturing lattice need not run away: the growing mode breaks the bonds it lives in and the energy it creates
// is booked as fracture, so the windowed runaway test of the instability guard never fires while the ledger
// drifts (cases/mini at 6.5e-4 s: 172 % of the work in; tolerance and its reason: lib/MODEL.md §6). Checked every `interval` steps once the energy put in
// exceeds `floor`; a closure above `tolerance` throws InstabilityError (the run stops with its last good state).
// Energy made up is positive drift; negative drift (numerical dissipation) is reported, never refused.
// rebase(sim): from then on the test measures from that state instead of t = 0 — H(0), S_0 and work_in(0)
// replaced by H, S and work_in now. run_case calls it when a resume changes the step (lib/MODEL.md §6): the new
// step's made-up energy is judged against what is put in after the change, not diluted by the run's history
// (a rubble pile pushed for 40 s has taken in ~200x the work of a 0.1 s probe). /meta/ledger_closure stays the
// whole run's.
#pragma once
#include <cstdint>

#include "run/observer.hpp"

namespace ridgedem::run {

class LedgerMonitor final : public Observer {
 public:
  LedgerMonitor(double tolerance, std::int64_t interval) : tol_(tolerance), interval_(interval) {}
  Action after_step(const integrate::Simulation& sim, io::RunRecord& r) override;
  void finish(const integrate::Simulation& sim, io::RunRecord& r, io::RunMeta& meta) override;

  /// The closure at the current state from the record's first series row (NaN before there is energy put in).
  static double closure(const integrate::Simulation& sim, const io::RunRecord& r);
  /// Measure the test's drift from the current state of `sim` on (see file comment).
  void rebase(const integrate::Simulation& sim);

 private:
  /// The drift the test applies: closure() or, after rebase(), the same from the rebased state.
  double tested(const integrate::Simulation& sim, const io::RunRecord& r) const;

  double tol_;
  std::int64_t interval_;
  bool rebased_ = false;
  LedgerStart start_;  ///< H, work_in and S at rebase()
};

}  // namespace ridgedem::run
