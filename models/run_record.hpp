// What a model run leaves behind: how the run ended, and, when asked, the sampled time series and the controller
// samples the metrics are computed from (a run streams both through sinks: models/output_sink.hpp,
// models/control_sink.hpp). Both models fill the same record.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lgsim {

/// One row of timeseries.csv (the columns every model writes), at the output sample time.
struct OutputRow {
  double t_s = 0.0;
  double x_m = 0.0;                 ///< distance rolled since t = 0 (CG in the multibody model)
  double v_mps = 0.0;               ///< ground speed
  double wheel_omega_radps = 0.0;   ///< braked main wheel
  double slip = 0.0;                ///< braked main wheel's kinematic slip
  double mu = 0.0;                  ///< friction coefficient at the braked wheel
  double Fz_main_N = 0.0;           ///< vertical load, one braked main wheel
  double Fz_nose_N = 0.0;           ///< vertical load, the nose gear
  double brake_pressure_Pa = 0.0;   ///< actuator pressure
  double brake_torque_Nm = 0.0;     ///< torque acting on the wheel (stiction-limited when stopped)
  double command_pressure_Pa = 0.0; ///< the controller's held command
  std::string runway;               ///< condition under the braked wheel
  std::vector<double> extra;        ///< model-specific columns, named in RunRecord::extra_columns
};

/// One controller sample (the metrics of spec 8 are defined on these).
struct ControlSample {
  double t_s = 0.0;
  double x_m = 0.0;
  double v_mps = 0.0;
  double slip = 0.0;       ///< the tire element's kinematic slip (metrics report it, spec 10)
  double Fz_main_N = 0.0;  ///< per braked wheel
  double Fz_nose_N = 0.0;
  bool braking = false;    ///< armed (after touchdown protection) and v > v_off
  double wheel_x_m = 0.0;  ///< runway distance of the braked wheel's contact (where the runway is looked up)
  // The braked wheel's state at the sample (the friction-step bound starts from it, scenarios/run/friction_steps).
  double hub_speed_mps = 0.0;      ///< the braked wheel's hub speed along the runway [m/s]
  double wheel_omega_radps = 0.0;  ///< spin rate in ground [rad/s]
  double rolling_radius_m = 0.0;   ///< R [m]
  double force_slip = 0.0;         ///< kappa (relaxation tire) or the kinematic slip [-]
  double mu = 0.0;                 ///< friction coefficient the tire uses [-]
  double brake_pressure_Pa = 0.0;  ///< actuator pressure [Pa]
  double command_Pa = 0.0;         ///< the command the port returned, held until the next sample [Pa]
};

/// How a run ended: at the end speed, at the time limit, or (the 3D model) when the aircraft rolled over its outer main
/// wheel (the model has no wing or fuselage contact with the runway, so it cannot go on past the tipping point).
enum class EndReason { EndSpeed, TimeLimit, RolledOver };

struct RunRecord {
  std::vector<std::string> extra_columns;
  std::vector<OutputRow> rows;          ///< only when kept (LandingModel::run without an OutputSink)
  std::vector<ControlSample> control;  ///< only when kept (LandingModel::run without a ControlSink); channel 0's
                                       ///< samples (the planar models' one channel; the 3D model's left wheel; the
                                       ///< other channels' only stream: ControlSink::channelSample)
  EndReason end_reason = EndReason::TimeLimit;
  double t_end_s = 0.0;
  double x_end_m = 0.0;
  double v_end_mps = 0.0;
  double t_brake_s = 0.0;          ///< brake application (0 for on-ground starts)
  double x_brake_m = 0.0;
  std::string integrator;          ///< which integrator ran, for the summary
  long steps = 0;                  ///< integrator steps taken
  nlohmann::json extra_summary = nlohmann::json::object();  ///< model-specific summary keys
};

}  // namespace lgsim
