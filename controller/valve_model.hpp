// An internal, open-loop copy of the brake valve model (spec 4: delay, rate-limited lag), driven by the
// commands a controller sends. It tells an observer the brake torque that reaches the wheel without a
// pressure sensor (spec 10, "What the ESO is fed", option (b)).
#pragma once

#include "gear_dynamics/brake_actuator.hpp"

namespace lgsim {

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
