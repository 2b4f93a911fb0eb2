// ridgedem/run/stable_step_monitor.cpp — see stable_step_monitor.hpp.
#include "run/stable_step_monitor.hpp"

#include <cmath>

namespace ridgedem::run {
namespace {

const io::SeriesColumn* find(const io::RunRecord& r, const char* name) {
  for (const auto& c : r.series)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

double StableStepMonitor::value(const integrate::Simulation& sim) {
  const double t = sim.time();
  const bool first = std::isnan(latest_);
  // A multiple of the interval lies in (last row, this row]; the half-step slack absorbs the round-off of
  // t = n dt against k interval.
  const bool due = interval_ > 0.0 && !std::isnan(last_row_) &&
                   std::floor((t + 0.5 * sim.dt()) / interval_) > std::floor((last_row_ + 0.5 * sim.dt()) / interval_);
  if (first || due) latest_ = sim.current_stable_step().dt_crit;
  last_row_ = t;
  return latest_;
}

Column StableStepMonitor::column() {
  return {"dt_crit", "s", [this](const Sample& s) { return value(s.sim); }};
}

void StableStepMonitor::resumed(const io::RunRecord& r) {
  const io::SeriesColumn* d = find(r, "dt_crit");
  const io::SeriesColumn* t = find(r, "time");
  if (d && t && !d->values.empty() && !t->values.empty()) {
    latest_ = d->values.back();
    last_row_ = t->values.back();
  }
}

void StableStepMonitor::finish(const integrate::Simulation& sim, io::RunRecord& r, io::RunMeta& meta) {
  // The smallest estimate over every row of the run (all chunks: the series travels in the checkpoint).
  const io::SeriesColumn* d = find(r, "dt_crit");
  const io::SeriesColumn* t = find(r, "time");
  if (!d) return;
  double lo = std::numeric_limits<double>::infinity(), t_lo = 0.0;
  for (std::size_t k = 0; k < d->values.size(); ++k)
    if (d->values[k] < lo) {
      lo = d->values[k];
      t_lo = t && k < t->values.size() ? t->values[k] : 0.0;
    }
  if (!std::isfinite(lo)) return;
  meta.extra.push_back({"dt_crit_min", lo});
  meta.extra.push_back({"dt_crit_min_time", t_lo});
  meta.extra.push_back({"dt_over_dt_crit_max", sim.dt() / lo});
}

void StableStepMonitor::describe(const integrate::Simulation& sim, Progress& p) const {
  if (std::isfinite(latest_) && latest_ > 0.0) p.values.emplace_back("dt/dt_crit", sim.dt() / latest_);
}

}  // namespace ridgedem::run
