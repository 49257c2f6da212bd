#include "controller/adrc.hpp"

#include <algorithm>
#include <cmath>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void validateAdrcShape(double r0, double h0_s, double delta, double alpha1, double alpha2) {
  requireInRange("r0", "", r0, 0.0, 1e9, true);
  requireInRange("h0", "s", h0_s, 0.0, 1.0, true);
  requireInRange("delta", "", delta, 0.0, 1.0, true);
  requireInRange("alpha1", "", alpha1, 0.0, 2.0, true);
  requireInRange("alpha2", "", alpha2, 0.0, 2.0, true);
}

void AdrcParams::validate() const {
  validateAdrcShape(r0, h0_s, delta, alpha1, alpha2);
  requireInRange("beta01", "", beta01, 0.0, 1e9, true);
  requireInRange("beta02", "", beta02, 0.0, 1e12, true);
  requireInRange("beta03", "", beta03, 0.0, 1e15, true);
  requireInRange("k1", "", k1, 0.0, 1e12, true);
  requireInRange("k2", "", k2, 0.0, 1e12);
  requireInRange("b0_speed", "mps", b0_speed_mps, 0.0, 1000.0, true);
  requireInRange("measurement_td_h0", "s", measurement_td_h0_s, 0.0, 1.0);
  requireInRange("measurement_td_r0", "", measurement_td_r0, 0.0, 1e12, true);
  requireInRange("measurement_td_speed", "mps", measurement_td_speed_mps, 0.0, 1000.0);
}

double AdrcParams::measurementFilterTime(double speed_mps, double h_s) const {
  if (!(measurement_td_h0_s > 0.0)) return 0.0;
  // h is the discrete TD's deadbeat case; below it the linear zone rings (double pole at 1 - h/h0 < 0) and below
  // h/2 it is unstable, so both branches floor at h.
  if (!(measurement_td_speed_mps > 0.0)) return std::max(h_s, measurement_td_h0_s);
  return std::max(h_s, measurement_td_h0_s * measurement_td_speed_mps / std::max(speed_mps, kSlipSpeedFloor_mps));
}

AdrcParams AdrcParams::withGains(const std::array<double, 5>& g) const {
  AdrcParams p = *this;
  p.k1 = g[0];
  p.k2 = g[1];
  p.beta01 = g[2];
  p.beta02 = g[3];
  p.beta03 = g[4];
  return p;
}

const char* toString(AdrcB0Mode m) { return m == AdrcB0Mode::Scheduled ? "scheduled" : "constant"; }
const char* toString(AdrcCompensation c) { return c == AdrcCompensation::Canonical ? "canonical" : "printed"; }

AdrcController::AdrcController(AdrcParams params, ControllerContext ctx)
    : p_(params), ctx_(ctx), output_(ctx.brake, params.eso_feed) {
  p_.validate();
}

double AdrcController::inputGain(double measured_speed_mps) const {
  // b0 = r / (Jw v): from lambda = 1 - omega r / v, lambda'' ~ -(r/v) omega'' = (r/(Jw v)) Tb_dot + f.
  const double v = p_.b0_mode == AdrcB0Mode::Scheduled ? std::max(measured_speed_mps, kSlipSpeedFloor_mps)
                                                       : p_.b0_speed_mps;
  return ctx_.wheel_radius_m / (ctx_.wheel_inertia_kgm2 * v);
}

void AdrcController::reset(const ControllerInput& first) {
  // Spec 10: v1 = z1 = lambda(0), v2 = z2 = z3 = 0, Tc = 0.
  td_ = {};
  td_.v1 = first.sensors.slip;
  eso_ = {};
  eso_.z1 = first.sensors.slip;
  measurement_td_ = {};
  measurement_td_.v1 = first.sensors.slip;
  output_.reset(first.t_s);
  output_.primeMeasuredPressure(first.sensors.brake_pressure_Pa);
  eso_input_rate_ = 0.0;
  b0_ = inputGain(first.sensors.ground_speed_mps);
}

double AdrcController::update(const ControllerInput& in) {
  const double h = ctx_.sample_time_s;
  // The slip the ESO sees: as measured, or through the measurement TD (the pre-filter against the wheel-speed
  // noise and quantisation, which the ESO would otherwise differentiate).
  double y = in.sensors.slip;
  if (const double h0 = p_.measurementFilterTime(in.sensors.ground_speed_mps, h); h0 > 0.0) {
    measurement_td_.step(y, p_.measurement_td_r0, h0, h);
    y = measurement_td_.v1;
  }
  b0_ = inputGain(in.sensors.ground_speed_mps);

  // Feed (c): the torque rate over the last sample as the pressure transducer saw it (spec 11).
  if (p_.eso_feed == EsoFeed::MeasuredPressure) eso_input_rate_ = output_.measuredRate(in.sensors.brake_pressure_Pa, h);
  // ESO (Eq. 18), fed the torque rate that acted over the last sample.
  eso_.step(y, b0_ * eso_input_rate_, adrc::EsoGains{p_.beta01, p_.beta02, p_.beta03, p_.delta}, h);
  // TD (Eq. 17): the arranged transient toward lambda_ref.
  td_.step(slipReferenceAt(ctx_, in.sensors.ground_speed_mps), p_.r0, p_.h0_s, h);
  // NLSEF (Eq. 19).
  const double e1 = td_.v1 - eso_.z1;
  const double e2 = td_.v2 - eso_.z2;
  const double u0 = p_.k1 * adrc::fal(e1, p_.alpha1, p_.delta) + p_.k2 * adrc::fal(e2, p_.alpha2, p_.delta);
  // Compensation (Eq. 20 and its canonical form).
  const double u = p_.compensation == AdrcCompensation::Canonical ? (u0 - eso_.z3) / b0_ : u0 - eso_.z3 / b0_;

  // Integrated to a torque command saturated at the pilot's ceiling (no windup), sent as pressure.
  return output_.command(in.t_s, u, in.pilot_pressure_Pa, h);
}

void AdrcController::onCommandApplied(double applied_Pa) {
  eso_input_rate_ = output_.applied(applied_Pa, ctx_.sample_time_s);
}

}  // namespace lgsim
