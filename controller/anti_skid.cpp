#include "controller/anti_skid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gear_dynamics/errors.hpp"
#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void AntiSkidSettings::validate() const {
  requireInRange("off_speed", "mps", off_speed_mps, 0.0, 1000.0);
  requireInRange("spin_up_fraction", "", spin_up_fraction, 0.0, 1.0, true);
  requireInRange("locked_wheel_slip", "", locked_wheel_slip, 0.0, 1.0, true);
  requireInRange("locked_wheel_reapply_slip", "", locked_wheel_reapply_slip, 0.0, locked_wheel_slip, false, true);
}

AntiSkidBrakeSystem::AntiSkidBrakeSystem(std::unique_ptr<Controller> controller, AntiSkidSettings settings,
                                         ControllerContext context, SensorSettings sensors)
    : controller_(std::move(controller)), settings_(settings), context_(context), sensors_(sensors) {
  settings_.validate();
  plant_aware_ = dynamic_cast<PlantAwareController*>(controller_.get());
}

ControllerInput AntiSkidBrakeSystem::makeInput(const PlantTruth& truth, double pilot_pressure_Pa) {
  ControllerInput in;
  in.t_s = truth.t_s;
  if (plant_aware_ != nullptr) plant_aware_->observePlant(truth);
  in.pilot_pressure_Pa = pilot_pressure_Pa;
  in.sensors = sensors_.measure(truth, context_.wheel_radius_m);
  return in;
}

void AntiSkidBrakeSystem::reset(const PlantTruth& truth, double pilot_pressure_Pa, bool wheels_rolling) {
  armed_ = wheels_rolling;
  locked_release_ = false;
  protection_activations_ = 0;
  protection_samples_ = 0;
  sensors_.reset();
  controller_->reset(makeInput(truth, pilot_pressure_Pa));
}

double AntiSkidBrakeSystem::sample(const PlantTruth& truth, double pilot_pressure_Pa) {
  return commitCommand(requestCommand(truth, pilot_pressure_Pa));
}

double AntiSkidBrakeSystem::commitCommand(double applied_Pa) {
  controller_->onCommandApplied(applied_Pa);
  return applied_Pa;
}

double AntiSkidBrakeSystem::requestCommand(const PlantTruth& truth, double pilot_pressure_Pa) {
  const ControllerInput in = makeInput(truth, pilot_pressure_Pa);
  const double v = in.sensors.ground_speed_mps;
  if (!armed_ && in.sensors.wheel_omega_radps * context_.wheel_radius_m >= settings_.spin_up_fraction * v) armed_ = true;

  const double requested = controller_->update(in);
  if (!std::isfinite(requested)) {
    // A diverging controller (an unstable observer, say) is numerical trouble, not a command.
    std::ostringstream m;
    m << "controller '" << controller_->type() << "' returned a non-finite command at t = " << in.t_s << " s";
    throw SimulationError(m.str());
  }
  double applied = std::clamp(requested, 0.0, pilot_pressure_Pa);
  // Locked-wheel protection: a full release while the wheel is far slower than the reference, latched
  // until it has spun back up (hysteresis), whatever the controller asks.
  if (settings_.locked_wheel_protection && controller_->isAntiSkid() && v > settings_.off_speed_mps) {
    if (in.sensors.slip >= settings_.locked_wheel_slip) {
      if (!locked_release_) ++protection_activations_;
      locked_release_ = true;
    }
    if (in.sensors.slip < settings_.locked_wheel_reapply_slip) locked_release_ = false;
  } else {
    locked_release_ = false;
  }
  if (locked_release_) {
    applied = 0.0;
    ++protection_samples_;
  }
  if (v <= settings_.off_speed_mps) applied = pilot_pressure_Pa;  // anti-skid off: the pilot's pressure
  if (!armed_) applied = 0.0;                                      // touchdown protection
  return applied;
}

}  // namespace lgsim
