// The foundation's controllers: no anti-skid, constant pressure, bang-bang on slip, and the oracle.
// Reference: spec section 6 (baselines, oracle).
#pragma once

#include <optional>

#include "controller/controller.hpp"

namespace lgsim {

/// `none` has no parameters.
struct PilotPressureParams {
  void validate() const {}
};

/// `constant_pressure`: the fixed command, the same on both main wheels unless a side says otherwise.
struct ConstantPressureParams {
  double pressure_Pa = 0.0;  ///< the command [Pa], >= 0 (the brake system caps it at the pilot's pressure)
  std::optional<double> left_Pa;   ///< the left main wheel's command (kLeftChannel) [Pa], >= 0; none: pressure_Pa
  std::optional<double> right_Pa;  ///< the right main wheel's command (kRightChannel) [Pa], >= 0; none: pressure_Pa
  void validate() const;
  /// The command of a channel (models/brake_port.hpp). The lumped channel of the planar models stands for both
  /// wheels: it takes their common command, and throws std::invalid_argument when the sides differ.
  [[nodiscard]] double pressureFor(int channel) const;
  /// True when the left and right commands differ (only a model with a left and a right wheel can apply them).
  [[nodiscard]] bool sidesDiffer() const { return left_Pa.value_or(pressure_Pa) != right_Pa.value_or(pressure_Pa); }
};

/// `none`: the pilot's metered pressure, no anti-skid action.
class PilotPressureController final : public Controller {
 public:
  [[nodiscard]] std::string type() const override { return "none"; }
  void reset(const ControllerInput&) override {}
  [[nodiscard]] double update(const ControllerInput& in) override { return in.pilot_pressure_Pa; }
  [[nodiscard]] bool isAntiSkid() const override { return false; }
};

/// `constant_pressure`: a fixed command (open loop), capped by the pilot's pressure.
class ConstantPressureController final : public Controller {
 public:
  /// `channel`: the braked wheel it commands (ControllerContext::channel).
  explicit ConstantPressureController(ConstantPressureParams p, int channel = kLumpedChannel)
      : pressure_Pa_((p.validate(), p.pressureFor(channel))) {}
  [[nodiscard]] std::string type() const override { return "constant_pressure"; }
  void reset(const ControllerInput&) override {}
  [[nodiscard]] double update(const ControllerInput&) override { return pressure_Pa_; }
  [[nodiscard]] bool isAntiSkid() const override { return false; }

 private:
  double pressure_Pa_;
};

/// `bang_bang`: the textbook ABS. Releases (command 0) when the slip rises above `release_slip`,
/// reapplies the pilot's pressure when it falls below `reapply_slip`; holds its choice in between.
struct BangBangParams {
  double release_slip = 0.13;  ///< slip above which the brake is released [-], in (0, 1)
  double reapply_slip = 0.07;  ///< slip below which the brake is reapplied [-], in [0, release_slip)
  void validate() const;
};

class BangBangController final : public Controller {
 public:
  explicit BangBangController(BangBangParams p);
  [[nodiscard]] std::string type() const override { return "bang_bang"; }
  void reset(const ControllerInput&) override { releasing_ = false; }
  [[nodiscard]] double update(const ControllerInput& in) override;

 private:
  BangBangParams p_;
  bool releasing_ = false;
};

/// `oracle`: knows the runway under the wheel, the wheel's true load and slip, and commands the brake
/// torque that drives the wheel speed to the one of the runway's peak slip lambda*, by feedback
/// linearisation of the wheel equation (Eq. 4):
///   Tb = mu(lambda) Fz r - Bw omega - Jw omega*_dot - Jw (omega* - omega) / T,   omega* = v (1 - lambda*) / r,
/// so that omega - omega* decays with time constant T once the torque is applied. At lambda = lambda* it is the
/// torque that balances the tire at mu = D; a locked wheel gets Tb < 0, a full release. The runway is taken
/// where the wheel will be when the command acts (look-ahead v (delay + lag)), slipperier segments first.
/// It is a controller, not the physical limit S_ideal (spec 8), which has no wheel or actuator dynamics.
struct OracleParams {
  double loop_time_constant_s = 0.03;  ///< T: wheel-speed loop time constant [s], > 0 (above the valve's 20 ms)
  double slip_margin = 0.0;            ///< target lambda* - margin [-], in [0, 0.1]
  /// lambda_hold: a fixed slip target [-] instead of lambda* (capped at lambda*, where the friction falls beyond),
  /// 0 = off, else in [0.02, 0.3]; not with slip_margin. It holds the slip a controller's slip_ref names on every
  /// segment, with the oracle's own look-ahead and loop: a reference point for that slip, not an upper bound.
  double slip_target = 0.0;
  void validate() const;
};

class OracleController final : public PlantAwareController {
 public:
  OracleController(OracleParams p, ControllerContext ctx);
  [[nodiscard]] std::string type() const override { return "oracle"; }
  void observePlant(const PlantTruth& truth) override { truth_ = truth; }
  void reset(const ControllerInput& first) override;
  [[nodiscard]] double update(const ControllerInput& in) override;

 private:
  OracleParams p_;
  ControllerContext ctx_;
  PlantTruth truth_;                 // the plant at this sample (observePlant)
  double previous_speed_mps_ = 0.0;  // for the aircraft's deceleration, by difference over one sample
  double previous_t_s_ = 0.0;
};

}  // namespace lgsim
