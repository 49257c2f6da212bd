// The anti-skid brake system: the logic every controller shares (spec 6, issue 4 item 4).
// It samples the sensors, calls the controller, and applies: the pilot's pressure as ceiling,
// anti-skid off below v_off (pressure returns to the pilot's), touchdown protection (no pressure
// until the wheels have spun up), locked-wheel protection (a full release while a wheel turns far slower
// than the reference speed says it should, for every anti-skid controller), and the sensors' measurement model.
#pragma once

#include <memory>

#include "controller/controller.hpp"
#include "controller/sensors.hpp"

namespace lgsim {

struct AntiSkidSettings {
  double off_speed_mps = 7.0;        ///< v_off: anti-skid off below this speed [m/s], >= 0
  double spin_up_fraction = 0.9;     ///< touchdown protection: armed once omega r >= this fraction of v [-], in (0, 1]
  bool locked_wheel_protection = true;   ///< release while the measured slip says the wheel is nearly locked
  double locked_wheel_slip = 0.5;        ///< release at measured slip >= this (omega r <= half of v) [-], in (0, 1]
  double locked_wheel_reapply_slip = 0.2;  ///< hand back to the controller below this slip [-], in [0, locked_wheel_slip)
  void validate() const;
};

class AntiSkidBrakeSystem {
 public:
  AntiSkidBrakeSystem(std::unique_ptr<Controller> controller, AntiSkidSettings settings, ControllerContext context,
                      SensorSettings sensors = {});

  /// Fresh state for a run. `wheels_rolling`: false for touchdown starts (brakes held until spin-up).
  void reset(const PlantTruth& truth, double pilot_pressure_Pa, bool wheels_rolling);
  /// One sample: the command pressure held until the next sample [Pa].
  [[nodiscard]] double sample(const PlantTruth& truth, double pilot_pressure_Pa);

  [[nodiscard]] double sampleTime() const { return context_.sample_time_s; }
  [[nodiscard]] const ControllerContext& context() const { return context_; }
  [[nodiscard]] const Controller& controller() const { return *controller_; }
  [[nodiscard]] bool armed() const { return armed_; }
  [[nodiscard]] bool lockedWheelRelease() const { return locked_release_; }

 private:
  [[nodiscard]] ControllerInput makeInput(const PlantTruth& truth, double pilot_pressure_Pa);

  std::unique_ptr<Controller> controller_;
  AntiSkidSettings settings_;
  ControllerContext context_;
  SensorModel sensors_;
  bool armed_ = true;
  bool locked_release_ = false;
};

}  // namespace lgsim
