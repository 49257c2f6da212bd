// What a landing-roll model needs to run, as plain data: the aircraft, the runway, the start, the end
// condition, the pilot's pressure, the output rate and the model's numerical options. The scenarios layer
// builds it from a scenario file; tests build it in code. It knows nothing of controllers: a model is driven
// through a BrakePort (models/brake_port.hpp).
#pragma once

#include <string>
#include <vector>

#include "gear_dynamics/pilot_steering.hpp"
#include "models/aircraft.hpp"
#include "models/progress_budget.hpp"
#include "models/runway.hpp"

namespace lgsim {

struct InitialConditions {
  double speed_mps = 72.0;        ///< v(0): ground speed at the start [m/s], > 0
  bool touchdown = false;         ///< false: on the ground, trimmed; true: airborne with a sink rate (multibody)
  double sink_rate_mps = 3.05;    ///< touchdown: vertical speed down [m/s] (14 CFR 25.473 limit)
  double pitch_deg = 6.0;         ///< touchdown: nose-up pitch [deg]
  double height_m = 0.05;         ///< touchdown: main-tire clearance above the runway at t = 0 [m]
  /// touchdown: lift at the touchdown speed and pitch as a fraction of the weight [-], in [0, 1.5]
  /// (14 CFR 25.473: lift not exceeding weight). The multibody airframe element's nose-up lift slope
  /// is derived from it (touchdownLiftSlope, models/ground_loads.hpp); ground starts have none.
  double lift_fraction = 1.0;
};

struct ChuteSettings {
  bool enabled = true;            ///< false: no chute
  double deploy_time_s = 0.0;     ///< fully out from this time on (no inflation, spec 10) [s]
  [[nodiscard]] bool outAt(double t_s) const { return enabled && t_s >= deploy_time_s; }
};

struct EndConditions {
  double speed_mps = 7.0;         ///< the run ends at v <= this [m/s]
  double time_max_s = 120.0;      ///< or at this time [s]
};

/// The reduced model's integrators (the scenario key `reduced_model.integrator`): embedded Runge-Kutta pairs
/// with step-size control, "dopri5" (Dormand-Prince 5(4)) and "bs3" (Bogacki-Shampine 3(2)).
[[nodiscard]] const std::vector<std::string>& reducedIntegratorNames();

struct ReducedModelOptions {
  bool tire_relaxation = false;   ///< relaxation-length tire instead of instantaneous slip (spec 2)
  std::string integrator = "bs3";     ///< one of reducedIntegratorNames()
  double rel_tolerance = 1e-6;    ///< adaptive integrator tolerance (relative) [-]
  double abs_tolerance = 1e-9;    ///< adaptive integrator tolerance (absolute, in each state's unit) [-]
  /// The run ends with an error beyond these (models/progress_budget.hpp). A normal run takes about one step per
  /// controller period (1000 per simulated second); a wheel at the spin-inertia floor, about 4e5.
  ProgressBudgetLimits budget{2e6, 120.0};
};

/// The Simbody integrators the multibody model offers (the scenario key `multibody.integrator`).
/// The fixed-step ones (explicit_euler, semi_explicit_euler) take `fixed_step_s`.
[[nodiscard]] const std::vector<std::string>& multibodyIntegratorNames();

/// The multibody model's options (scenario section `multibody:`).
struct MultibodyOptions {
  std::string integrator = "rk3"; ///< one of multibodyIntegratorNames()
  double accuracy = 1e-4;         ///< integrator accuracy setting (relative) [-]
  double fixed_step_s = 0.0;      ///< > 0: fixed integrator step (no step-size control) [s]; 0: adaptive
  bool tire_relaxation = true;    ///< relaxation-length tire (spec 2: default in the multibody model)
  bool visualize = false;         ///< show the run in Simbody's visualizer (lgsim run --visualize; needs a display)
  /// "multirate": Simbody steps macro steps of macro_step_ticks controller periods while the wheel sub-model
  /// (spin, slip, valve, brake) advances at the controller rate inside them; "monolithic": everything in
  /// Simbody, the integrator restarted at every controller sample.
  std::string coupling = "multirate";
  int macro_step_ticks = 10;      ///< multirate: controller periods per Simbody macro step [-], >= 1
  int wheel_substeps = 2;         ///< multirate: RK4 steps of the wheel sub-model per controller period [-], >= 1
  /// multirate: a macro step falls back to one controller period while a tire's load would change by more than
  /// this fraction of the weight over macro_step_ticks periods, or a tire is off the ground [-]
  double macro_load_change = 0.01;
  /// multirate: ... or while a wheel's |kinematic slip| exceeds this (spin-up, deep skids) [-]
  double macro_deep_slip = 0.3;
  /// The run ends with an error beyond these (models/progress_budget.hpp). A normal run takes 150-1000 Simbody
  /// steps per simulated second (touchdowns and rolls); a fixed step raises the step limit to 2 / fixed_step_s.
  ProgressBudgetLimits budget{2e5, 120.0};
};

/// The nose wheel's steering in the 3D model (scenario section `nose_steering:`, spec 12). The planar models have no
/// lateral motion: they accept only the caster.
enum class NoseSteeringMode {
  Caster,  ///< the nose wheel swivels to its velocity and carries no side force (spec 12's default)
  Pilot,   ///< steered by the pilot law of gear_dynamics/pilot_steering.hpp
};

struct NoseSteeringSettings {
  NoseSteeringMode mode = NoseSteeringMode::Caster;
  PilotSteeringParams pilot;  ///< mode Pilot: the law's gains and limits (the pilot's, not the anti-skid's)
};

struct LandingSetup {
  AircraftParams aircraft;          ///< the plant (its brake valve may differ from the controllers' model)
  Runway runway;
  InitialConditions initial;
  ChuteSettings chute;
  EndConditions end;
  double pilot_pressure_Pa = 10e6;  ///< the pilot's metered pressure, the ceiling the anti-skid may only reduce [Pa]
  /// The pilot's application (scenario key brakes.rise_time_s): the metered pressure rises linearly from 0 at
  /// brake application to pilot_pressure_Pa over this time; 0 is a step (spec 10 starts) [s], >= 0
  double pilot_rise_time_s = 0.0;
  double output_sample_time_s = 0.01;  ///< time-series rows every this [s]
  ReducedModelOptions reduced;
  MultibodyOptions multibody;
  NoseSteeringSettings nose_steering;  ///< the 3D model's nose wheel: caster or the pilot's steering (spec 12)

  /// The pilot's metered pressure `since_application_s` after brake application (< 0: before it) [Pa]:
  /// P_pilot min(1, t / rise_time), a step when rise_time is 0. Both models get it through RunRecorder.
  [[nodiscard]] double pilotPressureAt(double since_application_s) const {
    if (!(pilot_rise_time_s > 0.0)) return pilot_pressure_Pa;
    const double ramp = since_application_s / pilot_rise_time_s;
    return pilot_pressure_Pa * (ramp <= 0.0 ? 0.0 : (ramp >= 1.0 ? 1.0 : ramp));
  }
};

}  // namespace lgsim
