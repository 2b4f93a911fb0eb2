// ridgedem/run/progress_reporter.hpp — calls the caller's progress callback at most every `interval` wall
// seconds with the step rate, the estimated time left and the scene's measurements (observer describe()).
#pragma once
#include <chrono>
#include <functional>
#include <vector>

#include "run/observer.hpp"

namespace ridgedem::run {

class ProgressReporter final : public Observer {
 public:
  ProgressReporter(std::function<void(const Progress&)> callback, double duration,
                   std::vector<const Observer*> describers, double interval_s = 0.5);
  Action after_step(const integrate::Simulation& sim, io::RunRecord&) override;
  /// The last report of this invocation (Progress::final set).
  void close(const integrate::Simulation& sim);

 private:
  Progress report(const integrate::Simulation& sim) const;
  using Clock = std::chrono::steady_clock;
  std::function<void(const Progress&)> callback_;
  double duration_;
  std::vector<const Observer*> describers_;
  double interval_;
  Clock::time_point start_, last_;
  std::int64_t first_step_ = -1;
  bool shown_ = false;
};

}  // namespace ridgedem::run
