// The anti-skid brake system: the logic every controller shares (spec 6, issue 4 item 4).
// It samples the sensors, calls the controller, and applies: the pilot's pressure as ceiling,
// anti-skid off below v_off (pressure returns to the pilot's), touchdown protection (no pressure
// until the wheels have spun up).
#pragma once

#include <memory>

#include "controller/controller.hpp"

namespace lgsim {

struct AntiSkidSettings {
  double off_speed_mps = 7.0;        ///< v_off: anti-skid off below this speed [m/s], >= 0
  double spin_up_fraction = 0.9;     ///< touchdown protection: armed once omega r >= this fraction of v [-], in (0, 1]
  void validate() const;
};

class AntiSkidBrakeSystem {
 public:
  AntiSkidBrakeSystem(std::unique_ptr<Controller> controller, AntiSkidSettings settings, ControllerContext context);

  /// Fresh state for a run. `wheels_rolling`: false for touchdown starts (brakes held until spin-up).
  void reset(const PlantTruth& truth, double pilot_pressure_Pa, bool wheels_rolling);
  /// One sample: the command pressure held until the next sample [Pa].
  [[nodiscard]] double sample(const PlantTruth& truth, double pilot_pressure_Pa);

  [[nodiscard]] double sampleTime() const { return context_.sample_time_s; }
  [[nodiscard]] const ControllerContext& context() const { return context_; }
  [[nodiscard]] const Controller& controller() const { return *controller_; }
  [[nodiscard]] bool armed() const { return armed_; }

 private:
  [[nodiscard]] ControllerInput makeInput(const PlantTruth& truth, double pilot_pressure_Pa) const;

  std::unique_ptr<Controller> controller_;
  AntiSkidSettings settings_;
  ControllerContext context_;
  bool armed_ = true;
};

}  // namespace lgsim
