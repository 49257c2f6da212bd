// The one controller interface that the reduced and the multibody model both call.
// Reference: spec section 6. A controller is sampled at its own period h (sample and hold): at each
// sample it reads measurements and returns the brake command pressure, held until the next sample.
// Controllers are Simbody-free: the models own the sampling (an event handler in the multibody model).
#pragma once

#include <algorithm>

#include <memory>
#include <string>
#include <vector>

#include "gear_dynamics/brake_actuator.hpp"
#include "models/aircraft.hpp"
#include "models/brake_port.hpp"

namespace lgsim {

/// What the anti-skid's sensors report at a sample (ideal by default: the model's true values).
struct WheelSensors {
  double wheel_omega_radps = 0.0;  ///< omega: braked-wheel spin rate [rad/s]
  double ground_speed_mps = 0.0;   ///< v: the reference (aircraft) speed [m/s]
  double slip = 0.0;               ///< lambda computed from the two above (spec 10 convention) [-]
  double brake_pressure_Pa = 0.0;  ///< the brake pressure transducer's reading (lag, noise, quantum) [Pa]
};

/// Everything a controller sees at one sample: what its sensors measure, nothing of the plant's true state.
struct ControllerInput {
  double t_s = 0.0;               ///< sample time t_k [s]
  WheelSensors sensors;           ///< measurements
  double pilot_pressure_Pa = 0.0; ///< the pilot's metered pressure: the ceiling [Pa]
};

/// What every controller is built with: the plant it controls, as a designer would know it.
struct ControllerContext {
  double sample_time_s = 0.001;     ///< h [s]
  double slip_ref = 0.10;           ///< lambda_ref: desired slip [-]
  double slip_ref_taper_speed_mps = 0.0;  ///< v_t of slipReferenceAt [m/s]; 0: the reference is slip_ref at every speed
  double wheel_radius_m = 0.35;     ///< r: nominal rolling radius [m]
  double wheel_inertia_kgm2 = 3.6;  ///< Jw: braked-wheel spin inertia [kg m^2]
  double wheel_bearing_damping_Nms = 1.0;  ///< Bw [N m s]
  BrakeActuatorParams brake;        ///< the valve and brake (for the torque-pressure law, and valve models)
  /// The braked wheel this controller serves: kLumpedChannel (the planar models' one channel), or kLeftChannel /
  /// kRightChannel of a port that brakes wheels apart (models/brake_port.hpp; set by the assembler).
  int channel = kLumpedChannel;
};

/// The slip reference at measured ground speed v: slip_ref, and below the taper speed v_t slip_ref max(v / v_t, 1/2).
/// Why: the measured slip's noise is sigma_omega r / v (0.014 at 5 m/s with spec 11's 0.2 rad/s), the size of the
/// margin between slip_ref 0.10 and the peak (0.117-0.130); at low speed a reference nearer the peak lets the noise
/// carry the wheel past it, while the distance left to brake there is short.
[[nodiscard]] inline double slipReferenceAt(const ControllerContext& ctx, double ground_speed_mps) {
  if (!(ctx.slip_ref_taper_speed_mps > 0.0) || ground_speed_mps >= ctx.slip_ref_taper_speed_mps) return ctx.slip_ref;
  return ctx.slip_ref * std::max(ground_speed_mps / ctx.slip_ref_taper_speed_mps, 0.5);
}

/// A sampled anti-skid controller. Parameters are fixed at construction (a PSO particle is one
/// parameter set); reset() gives a fresh state, so one object can run many landings.
class Controller {
 public:
  virtual ~Controller() = default;
  /// The scenario's `controller.type` name.
  [[nodiscard]] virtual std::string type() const = 0;
  /// Fresh state before the first sample of a run.
  virtual void reset(const ControllerInput& first) = 0;
  /// The command pressure for this sample [Pa]; the anti-skid system clamps it to [0, pilot].
  [[nodiscard]] virtual double update(const ControllerInput& in) = 0;
  /// The command actually sent to the valve after the anti-skid system's clamps and overrides,
  /// so that a controller with internal state (an observer, an integrator) tracks what was applied.
  virtual void onCommandApplied(double /*applied_Pa*/) {}
  /// False for the open-loop commands (none, constant_pressure): the anti-skid system then does not apply
  /// its locked-wheel protection to them.
  [[nodiscard]] virtual bool isAntiSkid() const { return true; }
  /// The controller's own event counts since reset(), for the run's summary beside the anti-skid system's (the
  /// torque form's `innovation_releases`); none by default.
  [[nodiscard]] virtual std::vector<BrakePortCounter> counters() const { return {}; }
};

/// A controller that reads the plant's true state besides its sensors: only the oracle, which by design
/// knows the runway under the wheel and the wheel's true load (spec 6). The anti-skid system hands it the
/// truth before each reset() and update().
class PlantAwareController : public Controller {
 public:
  virtual void observePlant(const PlantTruth& truth) = 0;
};

}  // namespace lgsim
