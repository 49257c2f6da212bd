// A controller as plain data: its type, sample time, desired slip and its own parameters. The scenarios layer
// reads it from a scenario's `controller:` section (scenarios/io/controller_section.hpp); code builds it directly.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "controller/adrc.hpp"
#include "controller/adrc_torque.hpp"
#include "controller/basic_controllers.hpp"
#include "controller/linear_adrc.hpp"
#include "controller/pbm.hpp"
#include "controller/pid.hpp"

namespace lgsim {

/// One alternative per controller type, in the order of controllerTypes().
using ControllerParams = std::variant<PilotPressureParams, ConstantPressureParams, BangBangParams, OracleParams,
                                      AdrcParams, LadrcParams, PbmParams, PidParams, AdrcTorqueParams>;

/// The `controller.type` names, in the order of ControllerParams' alternatives:
/// none, constant_pressure, bang_bang, oracle, adrc, ladrc, pbm, pid, adrc_torque.
[[nodiscard]] const std::vector<std::string>& controllerTypes();

struct ControllerConfig {
  double sample_time_s = 0.001;  ///< h [s], > 0
  double slip_ref = 0.10;        ///< lambda_ref [-], in (0, 1)
  /// Below this measured speed the reference tapers (slipReferenceAt, controller.hpp); 0: off [m/s], in [0, 100].
  double slip_ref_taper_speed_mps = 0.0;
  /// The rolling radius the anti-skid converts the wheel speed with and designs for (its calibration of r) [m];
  /// 0: the aircraft's main-wheel rolling_radius_m.
  double wheel_radius_m = 0.0;
  ControllerParams params = OracleParams{};

  /// The `controller.type` name of params.
  [[nodiscard]] const std::string& type() const { return controllerTypes()[params.index()]; }
  /// Throws FieldRangeError naming the field (the shared keys and the type's own parameters).
  void validate() const;
};

}  // namespace lgsim
