#include "controller/linear_adrc.hpp"

#include <algorithm>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void LinearEso::step(double y, double b0_times_u, double wo, double h) {
  const double e = y - z1;
  const double l1 = 3.0 * wo, l2 = 3.0 * wo * wo, l3 = wo * wo * wo;
  const double z1_next = z1 + h * (z2 + l1 * e);
  const double z2_next = z2 + h * (z3 + l2 * e + b0_times_u);
  const double z3_next = z3 + h * (l3 * e);
  z1 = z1_next;
  z2 = z2_next;
  z3 = z3_next;
}

double linearAdrcLaw(double reference, const LinearEso& z, double wc) {
  return wc * wc * (reference - z.z1) - 2.0 * wc * z.z2;
}

void LadrcParams::validate() const {
  requireInRange("observer_bandwidth", "radps", observer_bandwidth_radps, 0.0, 1e5, true);
  requireInRange("controller_bandwidth", "radps", controller_bandwidth_radps, 0.0, 1e5, true);
  requireInRange("b0_speed", "mps", b0_speed_mps, 0.0, 1000.0, true);
}

LinearAdrcController::LinearAdrcController(LadrcParams p, ControllerContext ctx)
    : p_(p), ctx_(ctx), output_(ctx.brake, p.eso_feed) {
  p_.validate();
}

void LinearAdrcController::reset(const ControllerInput& first) {
  eso_ = {};
  eso_.z1 = first.sensors.slip;
  output_.reset(first.t_s);
  output_.primeMeasuredPressure(first.sensors.brake_pressure_Pa);
  pressure_rate_ = 0.0;
}

double LinearAdrcController::update(const ControllerInput& in) {
  const double h = ctx_.sample_time_s;
  y_ = in.sensors.slip;
  if (p_.eso_feed == EsoFeed::MeasuredPressure) pressure_rate_ = output_.measuredRate(in.sensors.brake_pressure_Pa, h);
  const double v = p_.b0_scheduled ? std::max(in.sensors.ground_speed_mps, kSlipSpeedFloor_mps) : p_.b0_speed_mps;
  b0_ = ctx_.wheel_radius_m / (ctx_.wheel_inertia_kgm2 * v);
  // The law acts on z(k), the estimate from the samples before this one; the ESO then steps with this
  // sample's y and the input actually applied over the coming sample (onCommandApplied).
  const double u0 = linearAdrcLaw(slipReferenceAt(ctx_, in.sensors.ground_speed_mps), eso_, p_.controller_bandwidth_radps);
  const double u = (u0 - eso_.z3) / b0_;
  return output_.command(in.t_s, u, in.pilot_pressure_Pa, h);
}

void LinearAdrcController::onCommandApplied(double applied_Pa) {
  const double h = ctx_.sample_time_s;
  double rate = output_.applied(applied_Pa, h);
  // Feed (c): what the transducer saw over the last sample (the best measured stand-in for the coming one).
  if (p_.eso_feed == EsoFeed::MeasuredPressure) rate = pressure_rate_;
  eso_.step(y_, b0_ * rate, p_.observer_bandwidth_radps, h);
}

}  // namespace lgsim
