#include "controller/adrc_torque.hpp"

#include <algorithm>

#include "gear_dynamics/param_check.hpp"
#include "gear_dynamics/tire_slip.hpp"

namespace lgsim {

void AdrcTorqueParams::validate() const {
  validateAdrcShape(r0, h0_s, delta, alpha1, alpha2);
  requireInRange("beta01", "", beta01, 0.0, 1e9, true);
  requireInRange("beta02", "", beta02, 0.0, 1e12, true);
  requireInRange("k1", "", k1, 0.0, 1e9, true);
  requireInRange("k2", "", k2, 0.0, 1e9);
  requireInRange("release_innovation", "radps", release_innovation_radps, 0.0, 1e6);
  requireInRange("release_innovation_slip", "", release_innovation_slip, 0.0, 1.0);
}

double adrcTorqueB0(const ControllerContext& ctx, double ground_speed_mps) {
  return ctx.wheel_radius_m / (ctx.wheel_inertia_kgm2 * std::max(ground_speed_mps, kSlipSpeedFloor_mps));
}

AdrcTorqueController::AdrcTorqueController(AdrcTorqueParams params, ControllerContext ctx)
    : p_(params), ctx_(ctx), valve_copy_(ctx.brake) {
  p_.validate();
}

void AdrcTorqueController::reset(const ControllerInput& first) {
  // As the ADRC (spec 10): v1 = z1 = lambda(0), v2 = z2 = 0, no torque.
  td_ = {};
  td_.v1 = first.sensors.slip;
  eso_ = {};
  eso_.z1 = first.sensors.slip;
  valve_copy_.reset(first.t_s);
  measured_torque_Nm_ = brakeTorqueCapacity(ctx_.brake, first.sensors.brake_pressure_Pa);
  applied_torque_Nm_ = 0.0;
  torque_ceiling_Nm_ = 0.0;
  innovation_releases_ = 0;
  innovation_armed_ = false;
  b0_ = adrcTorqueB0(ctx_, first.sensors.ground_speed_mps);
  t_s_ = first.t_s;
}

double AdrcTorqueController::update(const ControllerInput& in) {
  const double h = ctx_.sample_time_s;
  t_s_ = in.t_s;
  b0_ = adrcTorqueB0(ctx_, in.sensors.ground_speed_mps);
  // The observer's surprise: how far the wheel speed is below the speed its prediction z1 (made last sample for this
  // one) implies, omega r = v (1 - lambda).
  const double shortfall_slip = in.sensors.slip - eso_.z1;
  const double shortfall_radps =
      shortfall_slip * std::max(in.sensors.ground_speed_mps, kSlipSpeedFloor_mps) / ctx_.wheel_radius_m;
  // The ESO's Euler step in two halves: the correction by this sample's slip now, so that the law sees it at once;
  // the prediction in onCommandApplied, with the torque that will act over the coming sample.
  eso_.correct(in.sensors.slip, p_.beta01, p_.beta02, p_.delta, h);
  const double slip_ref = slipReferenceAt(ctx_, in.sensors.ground_speed_mps);
  td_.step(slip_ref, p_.r0, p_.h0_s, h);
  // The torque acting now, for the slip-rate estimate z2 + b0 Tb: (b) the valve copy's, (a) the last command
  // applied, (c) the transducer's reading.
  if (p_.eso_feed == EsoFeed::MeasuredPressure) measured_torque_Nm_ = brakeTorqueCapacity(ctx_.brake, in.sensors.brake_pressure_Pa);
  const double torque_now = p_.eso_feed == EsoFeed::ValveModel         ? valve_copy_.torque()
                            : p_.eso_feed == EsoFeed::MeasuredPressure ? measured_torque_Nm_
                                                                       : applied_torque_Nm_;
  const double e1 = td_.v1 - eso_.z1;
  const double e2 = td_.v2 - (eso_.z2 + b0_ * torque_now);
  const double u0 = p_.k1 * adrc::fal(e1, p_.alpha1, p_.delta) + p_.k2 * adrc::fal(e2, p_.alpha2, p_.delta);
  torque_ceiling_Nm_ = brakeTorqueCapacity(ctx_.brake, std::min(in.pilot_pressure_Pa, ctx_.brake.pressure_max_Pa));
  double torque = std::clamp((u0 - eso_.z2) / b0_, 0.0, torque_ceiling_Nm_);
  // Armed once the slip has first reached the reference: the spin-down at brake application (the observer still
  // catching up from rest) is no reason to let go.
  if (in.sensors.slip >= slip_ref) innovation_armed_ = true;
  const bool innovation_on = p_.release_innovation_radps > 0.0 || p_.release_innovation_slip > 0.0;
  if (innovation_on && innovation_armed_ && shortfall_radps > p_.release_innovation_radps &&
      shortfall_slip > p_.release_innovation_slip) {
    torque = 0.0;  // the step is under the wheel now; the law follows once z2 has it
    ++innovation_releases_;
  }
  return brakePressureForTorque(ctx_.brake, torque);
}

void AdrcTorqueController::onCommandApplied(double applied_Pa) {
  const double h = ctx_.sample_time_s;
  applied_torque_Nm_ = std::min(brakeTorqueCapacity(ctx_.brake, applied_Pa), torque_ceiling_Nm_);
  // The torque the ESO is told will act over [t_k, t_k+1].
  double torque = applied_torque_Nm_;  // (a): the command as applied, after the brake system's overrides
  if (p_.eso_feed == EsoFeed::ValveModel) {
    // (b): the copy's mean torque over the sample (its end value less half the change).
    const double rate = valve_copy_.applyAndAdvance(t_s_, applied_Pa, h);
    torque = valve_copy_.torque() - 0.5 * h * rate;
  } else if (p_.eso_feed == EsoFeed::MeasuredPressure) {
    torque = measured_torque_Nm_;  // (c): the latest reading, held (the transducer cannot read ahead)
  }
  eso_.predict(b0_ * torque, h);
}

}  // namespace lgsim
