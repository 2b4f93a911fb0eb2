// ridgedem/run/checkpoint_policy.hpp — when the loop writes a checkpoint and when it stops early: every N steps,
// every T wall seconds, when this invocation's wall budget is spent, on a stop request (SIGINT/SIGTERM), and at a
// test hook's step. A stop always checkpoints first.
#pragma once
#include <chrono>
#include <csignal>
#include <cstdint>
#include <string>

#include "run/observer.hpp"

namespace ridgedem::run {

struct CheckpointRules {
  std::int64_t every_steps = 0;     ///< 0 = off
  double wall_interval_s = 0.0;     ///< 0 = off
  double wall_budget_s = 0.0;       ///< 0 = no budget: this invocation works until the run is done
  std::int64_t stop_after_step = -1;  ///< test hook (−1 = off)
  const volatile std::sig_atomic_t* stop_flag = nullptr;
};

class CheckpointPolicy final : public Observer {
 public:
  explicit CheckpointPolicy(const CheckpointRules& rules);
  Action after_step(const integrate::Simulation& sim, io::RunRecord&) override;
  /// Why the last Action::stop / Action::checkpoint was asked: "interrupt", "budget", "test", "periodic".
  const std::string& reason() const { return reason_; }
  /// Restarts the wall-interval clock (after a checkpoint was written).
  void written() { last_ = Clock::now(); }

 private:
  using Clock = std::chrono::steady_clock;
  CheckpointRules rules_;
  Clock::time_point start_, last_;
  std::string reason_;
};

}  // namespace ridgedem::run
