// The one assembler of the anti-skid brake system: the controller, its sensors, the anti-skid logic and the
// controller's design model (nominal wheel and valve). Every command that brakes a model (run, compare, tune,
// and what follows) builds its brake system here, so what is tuned is what runs.
#pragma once

#include <memory>

#include "controller/anti_skid.hpp"
#include "controller/controller_config.hpp"
#include "controller/sensors.hpp"

namespace lgsim {

struct BrakeSystemSpec {
  ControllerConfig controller;
  AntiSkidSettings anti_skid;
  SensorSettings sensors;             ///< the anti-skid's measurement model (ideal by default)
  WheelParams nominal_wheel;          ///< the braked wheel as the designer knows it (r, Jw, Bw)
  BrakeActuatorParams nominal_valve;  ///< the valve as the designer knows it (the plant's may differ)

  /// The context the controller is built with: h and lambda_ref of the controller, the nominal wheel and valve.
  [[nodiscard]] ControllerContext context() const;
};

/// Builds the controller (validating its parameters) and the brake system around it.
[[nodiscard]] std::unique_ptr<Controller> makeController(const ControllerConfig& config, const ControllerContext& ctx);
[[nodiscard]] AntiSkidBrakeSystem assembleBrakeSystem(const BrakeSystemSpec& spec);

}  // namespace lgsim
