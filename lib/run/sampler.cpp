// ridgedem/run/sampler.cpp — series rows and snapshots (see sampler.hpp).
#include "run/sampler.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ridgedem::run {
namespace {

/// Sample index of time t for interval I: floor((t + dt/2) / I).
std::int64_t sample_index(double t, double dt, double interval) {
  return static_cast<std::int64_t>(std::floor((t + 0.5 * dt) / interval));
}

}  // namespace

Sampler::Sampler(std::vector<Column> columns, double series_interval, double snapshot_interval,
                 const bonds::BeamSet* beams)
    : columns_(std::move(columns)), series_interval_(series_interval), snapshot_interval_(snapshot_interval),
      beams_(beams) {}

std::vector<io::SeriesColumn> Sampler::empty_series() const {
  std::vector<io::SeriesColumn> s;
  for (const Column& c : columns_) s.push_back({c.name, c.unit, {}});
  return s;
}

void Sampler::take_row(const integrate::Simulation& sim, io::RunRecord& r) const {
  if (r.series.size() != columns_.size())
    throw Error("result series: the record has " + std::to_string(r.series.size()) + " columns, the run " +
                std::to_string(columns_.size()));
  const Sample s(sim);
  for (std::size_t c = 0; c < columns_.size(); ++c) r.series[c].values.push_back(columns_[c].value(s));
}

void Sampler::take_snapshot(const integrate::Simulation& sim, io::RunRecord& r) const {
  const ParticleState& st = sim.system().state;
  io::StateSnapshot s;
  s.time = sim.time();
  s.step = sim.step_index();
  s.x = st.x;
  s.q = st.q;
  s.v.resize(st.size());
  s.omega.resize(st.size());
  for (std::size_t i = 0; i < st.size(); ++i) {
    s.v[i] = sim.velocity(i);
    s.omega[i] = sim.angular_velocity(i);
  }
  if (beams_) {
    s.beam_state.resize(beams_->size());
    s.beam_damage.resize(beams_->size());
    for (std::size_t b = 0; b < beams_->size(); ++b) {
      s.beam_state[b] = static_cast<std::uint8_t>(beams_->state(b));
      s.beam_damage[b] = beams_->beam(b).D;
    }
  }
  r.snapshots.push_back(std::move(s));
}

void Sampler::sample(const integrate::Simulation& sim, io::RunRecord& r) {
  const double t = sim.time(), dt = sim.dt();
  if (series_interval_ <= 0.0) {
    take_row(sim, r);
    r.next_series = sim.step_index() + 1;
  } else if (const auto k = sample_index(t, dt, series_interval_); k >= r.next_series) {
    take_row(sim, r);
    r.next_series = k + 1;
  }
  if (snapshot_interval_ <= 0.0) {
    if (sim.step_index() == 0 && r.next_snapshot == 0) {
      take_snapshot(sim, r);
      r.next_snapshot = 1;
    }
  } else if (const auto k = sample_index(t, dt, snapshot_interval_); k >= r.next_snapshot) {
    take_snapshot(sim, r);
    r.next_snapshot = k + 1;
  }
}

void Sampler::rewind(double t, std::int64_t step, double dt, io::RunRecord& r) {
  std::size_t rows = 0;
  const auto& time = r.series.front().values;
  while (rows < time.size() && time[rows] <= t) ++rows;
  for (auto& c : r.series) c.values.resize(rows);
  std::size_t snaps = 0;
  while (snaps < r.snapshots.size() && r.snapshots[snaps].time <= t) ++snaps;
  r.snapshots.resize(snaps);
  r.next_series = series_interval_ > 0 ? sample_index(t, dt, series_interval_) + 1
                                       : step + 1;
  r.next_snapshot = snapshot_interval_ > 0 ? sample_index(t, dt, snapshot_interval_) + 1 : 1;
}

void Sampler::finish(const integrate::Simulation& sim, io::RunRecord& r, io::RunMeta&) {
  const auto& time = r.series.front().values;
  if (time.empty() || time.back() != sim.time()) take_row(sim, r);
  if (r.snapshots.empty() || r.snapshots.back().time != sim.time()) take_snapshot(sim, r);
}

}  // namespace ridgedem::run
