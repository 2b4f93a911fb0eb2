// ridgedem/run/observer.hpp — what the run loop calls around the Simulation. A scene kind registers its set of
// observers (run/scene_observers.hpp); the loop itself never asks what kind of scene it runs.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "integrate/simulation.hpp"
#include "io/result_writer.hpp"
#include "io/run_record.hpp"

namespace ridgedem::run {

/// What an observer asks of the loop after a step.
enum class Action { none = 0, checkpoint = 1, stop = 2 };

/// A progress report for the user (rendered by the caller, e.g. the CLI's status line).
struct Progress {
  double time = 0.0, duration = 0.0;          ///< simulated [s]
  std::int64_t step = 0, steps_total = 0;
  double steps_per_second = 0.0;              ///< in this invocation
  double remaining_s = -1.0;                  ///< estimated wall seconds left (−1 unknown)
  std::vector<std::pair<std::string, double>> values;  ///< scene measurements, e.g. {"delta", 1.2}, {"F", 310}
  bool final = false;                         ///< the last report of this invocation
};

class Observer {
 public:
  virtual ~Observer() = default;
  /// Before the first step of a fresh run (not on resume): initial samples and groups (e.g. /beams).
  virtual void start(const integrate::Simulation&, io::RunRecord&) {}
  /// After every step.
  virtual Action after_step(const integrate::Simulation&, io::RunRecord&) { return Action::none; }
  /// Drops whatever it recorded after time t (an instability rolls the run back to its last good state).
  virtual void rewind(double /*t*/, std::int64_t /*step*/, double /*dt*/, io::RunRecord&) {}
  /// When the run completes: final samples, groups (e.g. /failures) and /meta attributes.
  virtual void finish(const integrate::Simulation&, io::RunRecord&, io::RunMeta&) {}
  /// Adds the scene's measurements to a progress report.
  virtual void describe(const integrate::Simulation&, Progress&) const {}
};

}  // namespace ridgedem::run
