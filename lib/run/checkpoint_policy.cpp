// ridgedem/run/checkpoint_policy.cpp — see checkpoint_policy.hpp.
#include "run/checkpoint_policy.hpp"

namespace ridgedem::run {

CheckpointPolicy::CheckpointPolicy(const CheckpointRules& rules)
    : rules_(rules), start_(Clock::now()), last_(start_) {}

Action CheckpointPolicy::after_step(const integrate::Simulation& sim, io::RunRecord&) {
  const std::int64_t n = sim.step_index();
  const auto now = Clock::now();
  if (rules_.stop_flag && *rules_.stop_flag) {
    reason_ = "interrupt";
    return Action::stop;
  }
  if (rules_.stop_after_step >= 0 && n >= rules_.stop_after_step) {
    reason_ = "test";
    return Action::stop;
  }
  if (rules_.wall_budget_s > 0.0 && std::chrono::duration<double>(now - start_).count() >= rules_.wall_budget_s) {
    reason_ = "budget";
    return Action::stop;
  }
  const bool periodic = rules_.every_steps > 0 && n % rules_.every_steps == 0;
  const bool by_wall = rules_.wall_interval_s > 0.0 &&
                       std::chrono::duration<double>(now - last_).count() >= rules_.wall_interval_s;
  if (periodic || by_wall) {
    reason_ = "periodic";
    return Action::checkpoint;
  }
  return Action::none;
}

}  // namespace ridgedem::run
