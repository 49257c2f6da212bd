// The causal bound at a high-to-low friction step (spec 11, "What no causal controller can avoid"): the braked
// wheel alone, from its state at the step, with the command set to zero from the step on (the best a controller
// that cannot know the step earlier can do), through the plant's own valve (delay, rate-limited lag). What the
// commands issued before the step still do (they are in the valve's delay line) is part of the bound.
// Equations: the wheel sub-model's (wheel_spin_submodel.hpp: spin, relaxed or instantaneous slip, valve,
// brake with stiction), with the tire load held and the hub speed v(t) = v0 + a t (the deceleration at the step
// held: the airframe's motion over the 0.1-0.3 s of the bound barely changes).
// With a reaction time d > 0 it is the best a controller can do that needs d to notice the step: the last command
// before the step held for d, then zero (how much of the bound's margin a real detection delay uses up).
#pragma once

#include <utility>
#include <vector>

#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/wheel_spin_submodel.hpp"

namespace lgsim {

/// The state at the step and the plant it acts in.
struct ReleaseBoundInput {
  WheelSubmodelParams wheel;      ///< one braked wheel, the plant's valve and torque gain, the run's tire law
  PacejkaCoefficients tire;       ///< the runway after the step
  double speed_mps = 0.0;         ///< v0: hub speed at the step [m/s], > 0
  double accel_mps2 = 0.0;        ///< a: hub acceleration held over the bound (< 0 braking) [m/s^2]
  double omega_radps = 0.0;       ///< wheel spin rate at the step [rad/s]
  double kappa = 0.0;             ///< relaxed slip at the step (unused without relaxation) [-]
  double pressure_Pa = 0.0;       ///< actuator pressure at the step [Pa]
  double radius_m = 0.35;         ///< R [m], > 0
  double load_N = 0.0;            ///< Fz, held [N]
  double command_at_valve_Pa = 0.0;  ///< the delayed command reaching the valve at the step [Pa]
  /// Commands issued before the step and still in the delay line: (time after the step they reach the valve [s],
  /// value [Pa]), in increasing time, all before the valve's delay has run out.
  std::vector<std::pair<double, double>> pending;
  /// How long after the step the controller takes to notice it [s], >= 0: until then it keeps issuing its last
  /// command before the step (held_command_Pa), then the zero command. 0: the causal bound itself.
  double reaction_s = 0.0;
  double held_command_Pa = 0.0;   ///< the last command issued before the step [Pa] (used when reaction_s > 0)
  double horizon_s = 0.5;         ///< how long to follow the wheel [s]
  double step_s = 5e-5;           ///< RK4 step [s]
};

/// What the bound reached, on the kinematic slip (the slip the metrics count, spec 8, 10).
struct ReleaseBoundResult {
  double peak_slip = 0.0;
  double time_above_deep_s = 0.0;  ///< total time with slip > deep-skid threshold [s]
  double lock_s = 0.0;             ///< total time with slip >= lock threshold [s]
};

/// Integrates the bound. `deep_slip` and `lock_slip` are the metrics' thresholds (0.3 and 0.95, spec 8).
[[nodiscard]] ReleaseBoundResult releaseBound(const ReleaseBoundInput& in, double deep_slip, double lock_slip);

}  // namespace lgsim
