// Hydraulic brake actuator and brake torque law.
// Reference: spec section 4: command -> transport delay -> rate-limited first-order lag -> clamp,
// torque Tb = Kb max(P - P0, 0).
#pragma once

#include <algorithm>
#include <deque>
#include <utility>

namespace lgsim {

/// Brake valve and brake parameters (per braked wheel). Defaults: spec section 4.
struct BrakeActuatorParams {
  double delay_s = 0.005;          ///< transport delay of the command [s], >= 0
  double lag_s = 0.015;            ///< tau: first-order lag time constant [s], > 0
  double rate_limit_Pa_per_s = 400e6;  ///< |P_dot| max [Pa/s], > 0
  double pressure_max_Pa = 10e6;   ///< Pmax: supply pressure, the clamp [Pa], > 0
  double return_pressure_Pa = 0.3e6;  ///< P0: return-spring pressure [Pa], in [0, Pmax)
  double torque_gain_Nm_per_Pa = 2000.0 / 1e6;  ///< Kb: torque per pressure above P0 [N m/Pa], > 0

  /// Throws FieldRangeError naming the field when out of range.
  void validate() const;

  /// Tb_max = Kb (Pmax - P0) [N m].
  [[nodiscard]] double maxTorque() const { return torque_gain_Nm_per_Pa * (pressure_max_Pa - return_pressure_Pa); }
};

/// P_dot = clamp((Pc_delayed - P)/tau, -rate, +rate) [Pa/s] (spec 4). The command is clamped to
/// [0, Pmax] first, so P, starting inside [0, Pmax], never leaves it.
/// (Inline: the reduced model evaluates it several times per step.)
[[nodiscard]] inline double brakePressureRate(const BrakeActuatorParams& p, double delayed_command_Pa,
                                              double pressure_Pa) {
  const double target = std::clamp(delayed_command_Pa, 0.0, p.pressure_max_Pa);
  return std::clamp((target - pressure_Pa) / p.lag_s, -p.rate_limit_Pa_per_s, p.rate_limit_Pa_per_s);
}

/// Torque capacity of the brake at pressure P: Kb max(P - P0, 0) [N m] (spec 4). How much of it acts
/// on a wheel depends on the wheel's motion: see brakeTorqueOnWheel.
[[nodiscard]] inline double brakeTorqueCapacity(const BrakeActuatorParams& p, double pressure_Pa) {
  return p.torque_gain_Nm_per_Pa * std::max(pressure_Pa - p.return_pressure_Pa, 0.0);
}

/// The pressure to command for a brake torque Tc: Tc / Kb + P0 for Tc > 0, else 0, a full release (spec 10).
[[nodiscard]] double brakePressureForTorque(const BrakeActuatorParams& p, double torque_Nm);

/// The transport delay: commands issued at sample instants reach the valve `delay` later.
/// Zero-order hold between instants. Keeps only the history it still needs.
class CommandDelayLine {
 public:
  CommandDelayLine(double delay_s, double initial_command_Pa);
  /// Issue command `Pc` at time t (non-decreasing t). It reaches the valve at t + delay.
  void issue(double t_s, double command_Pa);
  /// The command seen by the valve at time t; drops history older than t.
  [[nodiscard]] double delayedAt(double t_s);
  /// Earliest time > t at which the delayed command changes, or +inf.
  [[nodiscard]] double nextChangeAfter(double t_s) const;
  [[nodiscard]] double delay() const { return delay_s_; }

 private:
  double delay_s_;
  double current_;                                   // value before the first pending change
  std::deque<std::pair<double, double>> pending_;   // (time it reaches the valve, value)
};

}  // namespace lgsim
