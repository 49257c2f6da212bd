// An internal, open-loop copy of the brake valve model (spec 4: delay, rate-limited lag), driven by the
// commands a controller sends. It tells an observer the brake torque that reaches the wheel without a
// pressure sensor (spec 10, "What the ESO is fed", option (b)).
#pragma once

#include "gear_dynamics/brake_actuator.hpp"

namespace lgsim {

/// The explicit-Euler sub-steps the valve copy takes over a sample of length h (well below the lag: tau / 20 each).
[[nodiscard]] int valveCopySubsteps(const BrakeActuatorParams& valve, double h_s);
/// The copy's pressure factor over one sample in the lag's linear range (no rate limit, no clamp):
/// P(t + h) = f P(t) + (1 - f) Pc with f = (1 - h / (n tau))^n, n = valveCopySubsteps (a command held over the sample).
[[nodiscard]] double valveCopyLagFactor(const BrakeActuatorParams& valve, double h_s);

class ValveModelCopy {
 public:
  explicit ValveModelCopy(BrakeActuatorParams valve);
  /// Back to rest (pressure 0, no pending command) at time t.
  void reset(double t_s);
  /// The command sent at t (held until the next one); integrates the model to t + h and returns the
  /// mean rate of the modelled brake torque over [t, t + h] [N m/s].
  double applyAndAdvance(double t_s, double command_Pa, double h_s);
  [[nodiscard]] double pressure() const { return pressure_Pa_; }
  [[nodiscard]] double torque() const { return brakeTorqueCapacity(valve_, pressure_Pa_); }

 private:
  BrakeActuatorParams valve_;
  CommandDelayLine delay_line_;
  double pressure_Pa_ = 0.0;
};

}  // namespace lgsim

namespace lgsim {

/// What the ESO of a torque-rate controller is told the input was (spec 10, "What the ESO is fed").
enum class EsoFeed {
  SaturatedRate,  ///< (a) (sat(Tc + h u) - Tc) / h: the command's rate after saturation
  ValveModel,     ///< (b) the rate of the torque from an internal open-loop copy of the valve (the default)
  MeasuredPressure,  ///< (c) the rate of the torque computed from the measured brake pressure (spec 11)
};

[[nodiscard]] const char* toString(EsoFeed f);

/// The output stage of a controller whose output is a brake-torque rate (ADRC, linear ADRC): integrates
/// the rate to a torque command Tc saturated at [0, Kb (pilot - P0)] (so it cannot wind up), converts it
/// to pressure (brakePressureForTorque: Pc = Tc/Kb + P0 for Tc > 0, else 0, spec 10), and after the brake system's overrides
/// takes the applied command as its state and tells the observer which torque rate acted.
class TorqueRateOutput {
 public:
  TorqueRateOutput(BrakeActuatorParams brake, EsoFeed feed);
  void reset(double t_s);
  /// The command pressure for torque rate u over the next sample of length h [Pa].
  [[nodiscard]] double command(double t_s, double torque_rate_Nm_s, double pilot_pressure_Pa, double h_s);
  /// The applied command pressure; returns the torque rate the observer is to be fed [N m/s].
  double applied(double applied_Pa, double h_s);
  [[nodiscard]] double torqueCommand() const { return torque_command_Nm_; }
  /// Feed (c): the torque rate over the last sample from two pressure readings, Kb (max(Pm_k - P0, 0) -
  /// max(Pm_k-1 - P0, 0)) / h [N m/s]; the first call after primeMeasuredPressure() pairs with its reading.
  double measuredRate(double measured_pressure_Pa, double h_s);
  void primeMeasuredPressure(double measured_pressure_Pa);
  [[nodiscard]] EsoFeed feed() const { return feed_; }

 private:
  BrakeActuatorParams brake_;
  EsoFeed feed_;
  ValveModelCopy valve_copy_;
  double torque_command_Nm_ = 0.0;
  double torque_ceiling_Nm_ = 0.0;
  double t_s_ = 0.0;
  double measured_torque_Nm_ = 0.0;  // (c): the torque of the last pressure reading
};

}  // namespace lgsim
