#include "controller/pbm.hpp"

#include <algorithm>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void PbmParams::validate() const {
  requireInRange("kp", "Pa_per_mps", kp_Pa_per_mps, 0.0, 1e10);
  requireInRange("kd", "Pa_s_per_mps", kd_Pa_s_per_mps, 0.0, 1e10);
  requireInRange("bias_drop", "Pa_per_m", bias_drop_Pa_per_m, 0.0, 1e12);
  requireInRange("bias_creep", "Pa_s", bias_creep_Pa_s, 0.0, 1e12);
  requireInRange("initial_bias_fraction", "", initial_bias_fraction, 0.0, 1.0);
}

PbmController::PbmController(PbmParams p, ControllerContext ctx) : p_(p), ctx_(ctx) { p_.validate(); }

void PbmController::reset(const ControllerInput& first) {
  pilot_Pa_ = first.pilot_pressure_Pa;
  bias_Pa_ = p_.initial_bias_fraction * first.pilot_pressure_Pa;
  const auto& s = first.sensors;
  previous_error_mps_ = s.ground_speed_mps - s.wheel_omega_radps * ctx_.wheel_radius_m - slipReferenceAt(ctx_, s.ground_speed_mps) * s.ground_speed_mps;
}

double PbmController::update(const ControllerInput& in) {
  const double h = ctx_.sample_time_s;
  const auto& s = in.sensors;
  pilot_Pa_ = in.pilot_pressure_Pa;
  const double v = s.ground_speed_mps;
  const double error = v - s.wheel_omega_radps * ctx_.wheel_radius_m - slipReferenceAt(ctx_, v) * v;  // slip-velocity error
  const double error_rate = (error - previous_error_mps_) / h;
  previous_error_mps_ = error;
  // The bias: pulled down in proportion to how far and how long the wheel skids, creeping up between skids.
  if (error > 0.0) {
    bias_Pa_ -= p_.bias_drop_Pa_per_m * error * h;
  } else {
    bias_Pa_ += p_.bias_creep_Pa_s * h;
  }
  bias_Pa_ = std::clamp(bias_Pa_, 0.0, pilot_Pa_);
  // The PD term only releases (it never adds pressure above the bias).
  const double release = std::max(0.0, p_.kp_Pa_per_mps * error + p_.kd_Pa_s_per_mps * error_rate);
  return std::min(pilot_Pa_, bias_Pa_) - release;
}

void PbmController::onCommandApplied(double /*applied_Pa*/) {}

}  // namespace lgsim
