#include "controller/basic_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gear_dynamics/param_check.hpp"
#include "models/runway.hpp"

namespace lgsim {

void ConstantPressureParams::validate() const {
  requireInRange("pressure", "Pa", pressure_Pa, 0.0, 1e9);
  if (left_Pa) requireInRange("left", "Pa", *left_Pa, 0.0, 1e9);
  if (right_Pa) requireInRange("right", "Pa", *right_Pa, 0.0, 1e9);
}

double ConstantPressureParams::pressureFor(int channel) const {
  if (channel == kLeftChannel) return left_Pa.value_or(pressure_Pa);
  if (channel == kRightChannel) return right_Pa.value_or(pressure_Pa);
  if (channel != kLumpedChannel) throw std::invalid_argument("constant_pressure: no command for channel " + std::to_string(channel));
  if (sidesDiffer())
    throw std::invalid_argument("constant_pressure: the left and right commands differ; the lumped main gear has one");
  return left_Pa.value_or(pressure_Pa);
}

void BangBangParams::validate() const {
  requireInRange("release_slip", "", release_slip, 0.0, 1.0, true, true);
  requireInRange("reapply_slip", "", reapply_slip, 0.0, release_slip, false, true);
}

BangBangController::BangBangController(BangBangParams p) : p_(p) { p_.validate(); }

double BangBangController::update(const ControllerInput& in) {
  if (in.sensors.slip > p_.release_slip) releasing_ = true;
  if (in.sensors.slip < p_.reapply_slip) releasing_ = false;
  return releasing_ ? 0.0 : in.pilot_pressure_Pa;
}

void OracleParams::validate() const {
  requireInRange("loop_time_constant", "s", loop_time_constant_s, 0.0, 10.0, true);
  requireInRange("slip_margin", "", slip_margin, 0.0, 0.1);
  if (slip_target != 0.0) {
    requireInRange("slip_target", "", slip_target, 0.02, 0.3, false, false, "0 turns it off (the segment's lambda*)");
    requireInRange("slip_margin", "", slip_margin, 0.0, 0.0, false, false,
                   "slip_target is set, and it replaces lambda* - slip_margin");
  }
}

OracleController::OracleController(OracleParams p, ControllerContext ctx) : p_(p), ctx_(ctx) { p_.validate(); }

void OracleController::reset(const ControllerInput& first) {
  previous_speed_mps_ = truth_.speed_mps;
  previous_t_s_ = first.t_s;
}

double OracleController::update(const ControllerInput& in) {
  const PlantTruth& s = truth_;
  const double v = s.speed_mps;
  const double dt = in.t_s - previous_t_s_;
  const double accel = dt > 0.0 ? (v - previous_speed_mps_) / dt : 0.0;
  previous_speed_mps_ = v;
  previous_t_s_ = in.t_s;

  // The segment under the wheel when this command takes effect; a slipperier one ahead wins.
  // Lead: the valve's delay plus about two lags (the rate-limited ramp and the lag itself).
  const double lead_s = ctx_.brake.delay_s + 2.0 * ctx_.brake.lag_s;
  // The runway on this wheel's side (the planar models' lumped wheel: either side, they are equal).
  const RunwaySide side = channelRunwaySide(ctx_.channel);
  const PacejkaCoefficients& now = s.runway->segmentAt(s.wheel_x_m, s.t_s, side).tire;
  const PacejkaCoefficients& ahead = s.runway->segmentAt(s.wheel_x_m + v * lead_s, s.t_s + lead_s, side).tire;
  const PacejkaCoefficients& target_tire = ahead.peakMu() < now.peakMu() ? ahead : now;
  const double slip_target = p_.slip_target > 0.0 ? std::min(p_.slip_target, target_tire.peakSlip())
                                                  : target_tire.peakSlip() - p_.slip_margin;
  const double r = s.rolling_radius_m;
  const double omega_target = v * (1.0 - slip_target) / r;
  const double omega_target_rate = accel * (1.0 - slip_target) / r;
  const double J = ctx_.wheel_inertia_kgm2;
  // The tire torque of the surface the command is meant for: on a slipperier segment ahead, the torque
  // the tire will be able to take there.
  const double tire_torque = target_tire.mu(s.slip) * s.main_load_per_wheel_N * r;
  const double torque = tire_torque - ctx_.wheel_bearing_damping_Nms * s.wheel_omega_radps - J * omega_target_rate -
                        J * (omega_target - s.wheel_omega_radps) / p_.loop_time_constant_s;
  return brakePressureForTorque(ctx_.brake, torque);  // a full release when torque <= 0
}

}  // namespace lgsim
