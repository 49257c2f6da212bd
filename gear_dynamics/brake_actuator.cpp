#include "gear_dynamics/brake_actuator.hpp"

#include <algorithm>
#include <limits>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void BrakeActuatorParams::validate() const {
  requireInRange("delay", "s", delay_s, 0.0, 1.0);
  requireInRange("lag", "s", lag_s, 0.0, 1.0, true);
  requireInRange("rate_limit", "Pa_per_s", rate_limit_Pa_per_s, 0.0, 1e12, true);
  requireInRange("pressure_max", "Pa", pressure_max_Pa, 0.0, 100e6, true);
  requireInRange("return_pressure", "Pa", return_pressure_Pa, 0.0, pressure_max_Pa, false, true);
  requireInRange("torque_gain", "Nm_per_Pa", torque_gain_Nm_per_Pa, 0.0, 1.0, true);
}

double brakePressureForTorque(const BrakeActuatorParams& p, double torque_Nm) {
  if (torque_Nm <= 0.0) return 0.0;
  return torque_Nm / p.torque_gain_Nm_per_Pa + p.return_pressure_Pa;
}

CommandDelayLine::CommandDelayLine(double delay_s, double initial_command_Pa)
    : delay_s_(delay_s), current_(initial_command_Pa) {}

void CommandDelayLine::issue(double t_s, double command_Pa) {
  const double arrives = t_s + delay_s_;
  // A later command that arrives at the same instant replaces the earlier one.
  while (!pending_.empty() && pending_.back().first >= arrives) pending_.pop_back();
  pending_.emplace_back(arrives, command_Pa);
}

double CommandDelayLine::delayedAt(double t_s) {
  while (!pending_.empty() && pending_.front().first <= t_s) {
    current_ = pending_.front().second;
    pending_.pop_front();
  }
  return current_;
}

double CommandDelayLine::nextChangeAfter(double t_s) const {
  for (const auto& [when, value] : pending_) {
    if (when > t_s) return when;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace lgsim
