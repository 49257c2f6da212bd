// A run that cannot progress ends with a message instead of never ending (issue "Reliability"): parameters
// inside their ranges can still make the equations so stiff that an explicit integrator needs millions of
// steps per simulated second. Both models report their integrator's progress here; a window of simulated
// time that costs more steps (or wall time) than its budget ends the run with SimulationError (exit 1)
// naming the time, the rate, the budget's key and the parameters likely to blame (docs/model.md section 4.5).
#pragma once

#include <chrono>
#include <string>

namespace lgsim {

/// The budget of one run (scenario keys `reduced_model.max_steps_per_sim_s`, `max_wall_s_per_sim_s`, and the
/// same under `multibody`). 0 switches a limit off.
struct ProgressBudgetLimits {
  double max_steps_per_sim_s = 0.0;   ///< integrator steps attempted per simulated second [1/s]
  double max_wall_s_per_sim_s = 0.0;  ///< wall time per simulated second [s/s]
};

class ProgressBudget {
 public:
  /// The budget is measured over windows of this much simulated time: a window may not cost more than
  /// limit x window, so a stiff run ends after limit x window steps however little time it advances.
  static constexpr double kWindow_s = 0.1;

  /// `key_prefix` names the scenario section ("reduced_model"), `suspects` what to check ("gear.main.wheel...").
  ProgressBudget(const ProgressBudgetLimits& limits, std::string key_prefix, std::string suspects);

  /// The integrator has reached `t_s` after `steps` attempted steps (since the run's start). Throws
  /// SimulationError when the window that holds t_s is over its budget.
  void check(double t_s, long steps);

 private:
  using Clock = std::chrono::steady_clock;
  [[noreturn]] void fail(const std::string& what, double t_s, const std::string& key, double limit,
                         const std::string& diagnosis) const;

  ProgressBudgetLimits limits_;
  std::string key_prefix_, suspects_;
  double window_t_s_ = 0.0;
  long window_steps_ = 0;
  Clock::time_point window_wall_;
};

}  // namespace lgsim
