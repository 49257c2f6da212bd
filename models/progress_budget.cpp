#include "models/progress_budget.hpp"

#include <sstream>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

ProgressBudget::ProgressBudget(const ProgressBudgetLimits& limits, std::string key_prefix, std::string suspects)
    : limits_(limits), key_prefix_(std::move(key_prefix)), suspects_(std::move(suspects)), window_wall_(Clock::now()) {}

void ProgressBudget::check(double t_s, long steps) {
  const double span = t_s - window_t_s_;
  const long window_steps = steps - window_steps_;
  const Clock::time_point now = Clock::now();
  const double wall = std::chrono::duration<double>(now - window_wall_).count();
  auto rate = [&](double amount, const char* unit) {
    std::ostringstream m;
    m.precision(2);
    if (span > 1e-12 * kWindow_s)
      m << amount / span << " " << unit << " per simulated second";
    else
      m << amount << " " << unit << " without the simulated time advancing";
    return m.str();
  };
  if (limits_.max_steps_per_sim_s > 0.0 && double(window_steps) > limits_.max_steps_per_sim_s * kWindow_s)
    fail("the integrator took " + rate(double(window_steps), "steps"), t_s, "max_steps_per_sim_s",
         limits_.max_steps_per_sim_s, "the equations are too stiff to finish");
  if (limits_.max_wall_s_per_sim_s > 0.0 && wall > limits_.max_wall_s_per_sim_s * kWindow_s)
    fail("the run took " + rate(wall, "s of wall time"), t_s, "max_wall_s_per_sim_s", limits_.max_wall_s_per_sim_s,
         "the run is too slow to finish (stiff equations, or a machine far slower than expected)");
  if (span >= kWindow_s) {  // the next window starts here
    window_t_s_ = t_s;
    window_steps_ = steps;
    window_wall_ = now;
  }
}

void ProgressBudget::fail(const std::string& what, double t_s, const std::string& key, double limit,
                          const std::string& diagnosis) const {
  std::ostringstream m;
  m << what << " at t = " << t_s << " s (budget " << key_prefix_ << "." << key << " = " << limit << "): " << diagnosis
    << "; check " << suspects_;
  throw SimulationError(m.str());
}

}  // namespace lgsim
