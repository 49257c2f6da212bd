#include "controller/pid.hpp"

#include <algorithm>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void PidParams::validate() const {
  requireInRange("kp", "Pa", kp_Pa, 0.0, 1e12);
  requireInRange("ki", "Pa_per_s", ki_Pa_per_s, 0.0, 1e14);
  requireInRange("kd", "Pa_s", kd_Pa_s, 0.0, 1e12);
}

PidController::PidController(PidParams p, ControllerContext ctx) : p_(p), ctx_(ctx) { p_.validate(); }

void PidController::reset(const ControllerInput& first) {
  integral_Pa_ = 0.0;
  previous_slip_ = first.sensors.slip;
}

double PidController::update(const ControllerInput& in) {
  const double h = ctx_.sample_time_s;
  const double slip = in.sensors.slip;
  const double error = slipReferenceAt(ctx_, in.sensors.ground_speed_mps) - slip;
  const double slip_rate = (slip - previous_slip_) / h;
  previous_slip_ = slip;
  const double without_integral = p_.kp_Pa * error - p_.kd_Pa_s * slip_rate;
  const double candidate = integral_Pa_ + p_.ki_Pa_per_s * error * h;
  const double output = without_integral + candidate;
  // Conditional integration: only integrate when it does not drive a saturated output further out.
  const bool saturated_high = output > in.pilot_pressure_Pa && error > 0.0;
  const bool saturated_low = output < 0.0 && error < 0.0;
  if (!saturated_high && !saturated_low) integral_Pa_ = std::clamp(candidate, 0.0, in.pilot_pressure_Pa);
  return without_integral + integral_Pa_;
}

}  // namespace lgsim
