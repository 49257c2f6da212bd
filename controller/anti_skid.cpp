#include "controller/anti_skid.hpp"

#include <algorithm>

#include "gear_dynamics/tire_slip.hpp"
#include "models/param_check.hpp"

namespace lgsim {

void AntiSkidSettings::validate() const {
  requireInRange("off_speed_mps", off_speed_mps, 0.0, 1000.0);
  requireInRange("spin_up_fraction", spin_up_fraction, 0.0, 1.0, true);
}

AntiSkidBrakeSystem::AntiSkidBrakeSystem(std::unique_ptr<Controller> controller, AntiSkidSettings settings,
                                         ControllerContext context)
    : controller_(std::move(controller)), settings_(settings), context_(context) {}

ControllerInput AntiSkidBrakeSystem::makeInput(const PlantTruth& truth, double pilot_pressure_Pa) const {
  ControllerInput in;
  in.t_s = truth.t_s;
  in.truth = truth;
  in.pilot_pressure_Pa = pilot_pressure_Pa;
  // Ideal sensors (spec 10): the controller sees the tire element's own slip.
  in.sensors.wheel_omega_radps = truth.wheel_omega_radps;
  in.sensors.ground_speed_mps = truth.speed_mps;
  in.sensors.slip = truth.slip;
  return in;
}

void AntiSkidBrakeSystem::reset(const PlantTruth& truth, double pilot_pressure_Pa, bool wheels_rolling) {
  armed_ = wheels_rolling;
  controller_->reset(makeInput(truth, pilot_pressure_Pa));
}

double AntiSkidBrakeSystem::sample(const PlantTruth& truth, double pilot_pressure_Pa) {
  const ControllerInput in = makeInput(truth, pilot_pressure_Pa);
  const double v = in.sensors.ground_speed_mps;
  if (!armed_ && in.sensors.wheel_omega_radps * context_.wheel_radius_m >= settings_.spin_up_fraction * v) armed_ = true;

  const double requested = controller_->update(in);
  double applied = std::clamp(requested, 0.0, pilot_pressure_Pa);
  if (v <= settings_.off_speed_mps) applied = pilot_pressure_Pa;  // anti-skid off: the pilot's pressure
  if (!armed_) applied = 0.0;                                      // touchdown protection
  controller_->onCommandApplied(applied);
  return applied;
}

}  // namespace lgsim
