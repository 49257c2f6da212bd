// The anti-skid brake system: the logic every controller shares (spec 6, issue 4 item 4).
// It samples the sensors, calls the controller, and applies: the pilot's pressure as ceiling,
// anti-skid off below v_off (pressure returns to the pilot's), touchdown protection (no pressure
// until the wheels have spun up), locked-wheel protection (a full release while a wheel turns far slower
// than the reference speed says it should, for every anti-skid controller), and the sensors' measurement model.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "controller/controller.hpp"
#include "controller/sensors.hpp"
#include "models/brake_port.hpp"

namespace lgsim {

struct AntiSkidSettings {
  double off_speed_mps = 7.0;        ///< v_off: anti-skid off below this speed [m/s], >= 0
  double spin_up_fraction = 0.9;     ///< touchdown protection: armed once omega r >= this fraction of v [-], in (0, 1]
  bool locked_wheel_protection = true;   ///< release while the measured slip says the wheel is nearly locked
  double locked_wheel_slip = 0.5;        ///< release at measured slip >= this (omega r <= half of v) [-], in (0, 1]
  double locked_wheel_reapply_slip = 0.2;  ///< hand back to the controller below this slip [-], in [0, locked_wheel_slip)
  void validate() const;
};

/// The models' brake port (models/brake_port.hpp), implemented by the anti-skid logic around a controller.
/// Built by assembleBrakeSystem (controller/brake_system.hpp), the one place its parts are put together.
class AntiSkidBrakeSystem final : public BrakePort {
 public:
  AntiSkidBrakeSystem(std::unique_ptr<Controller> controller, AntiSkidSettings settings, ControllerContext context,
                      SensorSettings sensors = {});

  [[nodiscard]] double samplePeriod() const override { return context_.sample_time_s; }
  /// Fresh state for a run. `wheels_rolling`: false for touchdown starts (brakes held until spin-up).
  void reset(const PlantTruth& truth, double pilot_pressure_Pa, bool wheels_rolling) override;
  /// One sample: the command pressure held until the next sample [Pa]. It is commitCommand(requestCommand(...)).
  [[nodiscard]] double sample(const PlantTruth& truth, double pilot_pressure_Pa) override;
  /// One sample's command after the anti-skid logic, before another layer changes it (a channel combiner,
  /// controller/channel_combiner.hpp) [Pa]; the controller is told what was applied by commitCommand.
  [[nodiscard]] double requestCommand(const PlantTruth& truth, double pilot_pressure_Pa);
  /// The command actually sent to the valve at this sample [Pa], for the controller's internal state
  /// (Controller::onCommandApplied); returns it.
  double commitCommand(double applied_Pa);
  /// Armed and above the anti-skid's off speed v_off.
  [[nodiscard]] bool isBraking(double ground_speed_mps) const override {
    return armed_ && ground_speed_mps > settings_.off_speed_mps;
  }
  [[nodiscard]] bool isArmed() const override { return armed_; }
  /// `protection_activations`: how many times the locked-wheel protection latched a release since reset(); then the
  /// controller's own counts.
  [[nodiscard]] std::vector<BrakePortCounter> counters() const override {
    std::vector<BrakePortCounter> all = {{"protection_activations", protection_activations_}};
    for (BrakePortCounter& c : controller_->counters()) all.push_back(std::move(c));
    return all;
  }
  /// `protection_released_s`: total time the locked-wheel protection held a release (samples held times h).
  [[nodiscard]] std::vector<BrakePortDuration> durations() const override {
    return {{"protection_released_s", static_cast<double>(protection_samples_) * context_.sample_time_s}};
  }

  [[nodiscard]] const ControllerContext& context() const { return context_; }
  [[nodiscard]] const Controller& controller() const { return *controller_; }
  [[nodiscard]] const AntiSkidSettings& settings() const { return settings_; }
  [[nodiscard]] const SensorSettings& sensorSettings() const { return sensors_.settings(); }
  [[nodiscard]] bool lockedWheelRelease() const { return locked_release_; }

 private:
  [[nodiscard]] ControllerInput makeInput(const PlantTruth& truth, double pilot_pressure_Pa);

  std::unique_ptr<Controller> controller_;
  PlantAwareController* plant_aware_ = nullptr;  // controller_ when it reads the plant (the oracle), else null
  AntiSkidSettings settings_;
  ControllerContext context_;
  SensorModel sensors_;
  bool armed_ = true;
  bool locked_release_ = false;
  long protection_activations_ = 0;  // releases latched (rising edges of locked_release_)
  long protection_samples_ = 0;      // samples at which the protection's release was the command
};

}  // namespace lgsim
