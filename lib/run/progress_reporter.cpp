// ridgedem/run/progress_reporter.cpp — see progress_reporter.hpp.
#include "run/progress_reporter.hpp"

#include <cmath>
#include <limits>

namespace ridgedem::run {

ProgressReporter::ProgressReporter(std::function<void(const Progress&)> callback, double duration,
                                   std::vector<const Observer*> describers, double interval_s)
    : callback_(std::move(callback)), duration_(duration), describers_(std::move(describers)), interval_(interval_s),
      start_(Clock::now()), last_(start_) {}

Progress ProgressReporter::report(const integrate::Simulation& sim) const {
  Progress p;
  p.time = sim.time();
  p.duration = duration_;
  p.step = sim.step_index();
  const double steps = std::ceil(duration_ / sim.dt() - 0.5);
  p.steps_total = steps < 9.0e18 ? static_cast<std::int64_t>(steps) : std::numeric_limits<std::int64_t>::max();
  const double el = std::chrono::duration<double>(Clock::now() - start_).count();
  p.steps_per_second = el > 0 ? static_cast<double>(p.step - first_step_) / el : 0.0;
  p.remaining_s = p.steps_per_second > 0 ? (steps - static_cast<double>(p.step)) / p.steps_per_second : -1.0;
  for (const Observer* o : describers_) o->describe(sim, p);
  return p;
}

Action ProgressReporter::after_step(const integrate::Simulation& sim, io::RunRecord&) {
  if (first_step_ < 0) first_step_ = sim.step_index() - 1;
  if (!callback_) return Action::none;
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() >= interval_) {
    last_ = now;
    callback_(report(sim));
    shown_ = true;
  }
  return Action::none;
}

void ProgressReporter::close(const integrate::Simulation& sim) {
  if (!callback_ || !shown_) return;
  Progress p = report(sim);
  p.final = true;
  callback_(p);
}

}  // namespace ridgedem::run
