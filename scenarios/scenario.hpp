// A landing scenario: what a scenario file (scenarios/*.yaml) describes, loaded and checked.
// The schema is documented in the README ("Writing a scenario").
#pragma once

#include <string>
#include <vector>

#include "controller/anti_skid.hpp"
#include "controller/controller_factory.hpp"
#include "models/aircraft.hpp"
#include "models/runway.hpp"

namespace lgsim {

struct InitialConditions {
  double speed_mps = 72.0;        ///< v(0): ground speed at the start [m/s], > 0
  bool touchdown = false;         ///< false: on the ground, trimmed; true: airborne with a sink rate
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
  double speed_mps = 7.0;         ///< the run ends at v <= this [m/s] (default: anti_skid.off_speed_mps)
  double time_max_s = 120.0;      ///< or at this time [s]
};

struct ReducedModelOptions {
  bool tire_relaxation = false;   ///< relaxation-length tire instead of instantaneous slip (spec 2)
  double rel_tolerance = 1e-8;    ///< adaptive integrator tolerance (relative) [-]
};

/// The multibody model's options (scenario section `multibody:`).
struct MultibodyOptions {
  /// Simbody integrator: rk_merson | rk2 | rk3 | rk_feldberg | semi_explicit_euler2 | verlet | cpodes
  /// | explicit_euler | semi_explicit_euler (fixed step).
  std::string integrator = "rk3";
  double accuracy = 1e-4;        ///< integrator accuracy setting (relative) [-]
  double fixed_step_s = 0.0;     ///< > 0: fixed integrator step (no step-size control) [s]; 0: adaptive
  bool tire_relaxation = true;   ///< relaxation-length tire (spec 2: default in the multibody model)
};

struct Scenario {
  std::string name;
  std::string file;                 ///< the scenario file, for messages
  std::string aircraft_file;        ///< resolved path
  AircraftParams aircraft;
  std::string model = "reduced";    ///< "reduced" | "multibody"
  InitialConditions initial;
  Runway runway;
  double pilot_pressure_Pa = 10e6;  ///< the pilot's metered pressure, the ceiling [Pa]
  /// The valve as the controller's designer knows it: the aircraft file's. `aircraft.brake` is the plant's
  /// valve, which `brakes.valve_*` keys may make differ from it (a valve variation, spec 10).
  BrakeActuatorParams nominal_valve;
  AntiSkidSettings anti_skid;
  SensorSettings sensors;           ///< the anti-skid's measurement model (ideal by default)
  ControllerSpec controller;
  ChuteSettings chute;
  EndConditions end;
  double output_sample_time_s = 0.01;
  ReducedModelOptions reduced;
  MultibodyOptions multibody;

  /// The controller context this scenario's controller is built with (nominal plant values).
  [[nodiscard]] ControllerContext controllerContext() const;
  /// A fresh anti-skid brake system with this scenario's controller.
  [[nodiscard]] AntiSkidBrakeSystem makeBrakeSystem() const;
};

/// Loads a scenario file and applies `--set` overrides (key.path=value) before checking it.
/// Throws InputError naming the file, line and key.
[[nodiscard]] Scenario loadScenarioFile(const std::string& file, const std::vector<std::string>& overrides = {});

/// The model names a scenario may ask for.
[[nodiscard]] const std::vector<std::string>& modelNames();

}  // namespace lgsim
