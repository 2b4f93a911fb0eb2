// ridgedem/run/sampler.hpp — the series rows and state snapshots of a run at fixed intervals of simulated time.
//
// With interval I > 0 a row (snapshot) is taken after the step at time t whenever k_t = floor((t + dt/2) / I)
// has reached the next index k, which then becomes k_t + 1; the state at t = 0 is sampled; the final state is
// always sampled. I = 0: series every step; snapshots first and last only.
#pragma once
#include <vector>

#include "bonds/beam_set.hpp"
#include "run/observer.hpp"
#include "run/series_table.hpp"

namespace ridgedem::run {

class Sampler final : public Observer {
 public:
  Sampler(std::vector<Column> columns, double series_interval, double snapshot_interval,
          const bonds::BeamSet* beams);
  /// The record's series columns (names and units, no rows) for a fresh run.
  std::vector<io::SeriesColumn> empty_series() const;

  void start(const integrate::Simulation& sim, io::RunRecord& r) override { sample(sim, r); }
  Action after_step(const integrate::Simulation& sim, io::RunRecord& r) override {
    sample(sim, r);
    return Action::none;
  }
  void rewind(double t, std::int64_t step, double dt, io::RunRecord& r) override;
  void finish(const integrate::Simulation& sim, io::RunRecord& r, io::RunMeta&) override;

 private:
  void sample(const integrate::Simulation& sim, io::RunRecord& r);
  void take_row(const integrate::Simulation& sim, io::RunRecord& r) const;
  void take_snapshot(const integrate::Simulation& sim, io::RunRecord& r) const;

  std::vector<Column> columns_;
  double series_interval_, snapshot_interval_;
  const bonds::BeamSet* beams_;
};

}  // namespace ridgedem::run
