// ridgedem/run/stable_step_monitor.hpp — the stable-step estimate followed through a run (lib/MODEL.md §6.2).
//
// The step is chosen once, at the start, from the intact lattice; failures soften the lattice and contacts open
// as the ridge forms, so the estimate is repeated at the current state whenever a series row crosses a multiple
// of `interval` seconds (run.stable_step_interval; and at the first row): the series column dt_crit holds the
// latest estimate, /meta gets dt_crit_min, its time and dt_over_dt_crit_max (the run's step against the smallest
// estimate), and progress reports show dt/dt_crit. Evaluating on series rows only makes the column independent
// of how the run is chunked: on resume the latest value and row time come back from the record (resumed()).
// The monitor never changes the step (a run stays bit for bit reproducible and resumable); a run whose step
// exceeds a later estimate is what the ledger monitor and the guard are there for.
#pragma once
#include <limits>
#include <string>

#include "run/observer.hpp"
#include "run/series_table.hpp"

namespace ridgedem::run {

class StableStepMonitor final : public Observer {
 public:
  /// interval [s] between estimates (<= 0: only at the first row).
  explicit StableStepMonitor(double interval) : interval_(interval) {}
  void finish(const integrate::Simulation& sim, io::RunRecord& r, io::RunMeta& meta) override;
  /// After the sampler has dropped the rows past the last good state (it is registered before this monitor).
  void rewind(double, std::int64_t, double, io::RunRecord& r) override { resumed(r); }
  void describe(const integrate::Simulation& sim, Progress& p) const override;
  /// The series column dt_crit [s].
  Column column();
  /// Takes the latest estimate and row time from a resumed run's record.
  void resumed(const io::RunRecord& r);

 private:
  double value(const integrate::Simulation& sim);
  double interval_;
  double latest_ = std::numeric_limits<double>::quiet_NaN();
  double last_row_ = std::numeric_limits<double>::quiet_NaN();  ///< time of the previous row [s]
};

}  // namespace ridgedem::run
