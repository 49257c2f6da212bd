// The paper's reduced model: a point-mass aircraft on quasi-static gear loads and one braked wheel
// (standing for the n identical braked wheels), with the hydraulic brake actuator.
// Reference: spec section 3 (Eqs. 1-4, 7-9, corrected), section 4 (actuator), section 2 (runway, tire).
#pragma once

#include <array>

#include "models/landing_model.hpp"

namespace lgsim {


/// State of the reduced model.
struct ReducedState {
  double x_m = 0.0;             ///< distance rolled [m]
  double v_mps = 0.0;           ///< ground speed [m/s]
  double omega_radps = 0.0;     ///< braked-wheel spin rate [rad/s]
  double pressure_Pa = 0.0;     ///< brake actuator pressure [Pa]
  double relaxed_slip = 0.0;    ///< kappa: the relaxation-length tire's slip state [-] (unused without relaxation)
};

/// Everything the equations of motion compute at one state (for outputs, tests and the controller).
struct ReducedEvaluation {
  double slip = 0.0;          ///< kinematic slip (v - omega r) / max(v, 1)
  double mu = 0.0;            ///< friction coefficient at the slip the tire force uses
  double Fz_main_N = 0.0;     ///< per braked wheel
  double Fz_nose_N = 0.0;
  double brake_torque_Nm = 0.0;  ///< torque that acts on the wheel (stiction-limited at rest)
  double tire_force_N = 0.0;  ///< mu Fz, per braked wheel, backwards on the aircraft
  double drag_N = 0.0, lift_N = 0.0, chute_N = 0.0, thrust_N = 0.0;
  ReducedState rate;          ///< time derivative of the state
};

/// The right-hand side of the reduced model at a state, with the valve's delayed command held.
[[nodiscard]] ReducedEvaluation evaluateReducedModel(const AircraftParams& ac, const Runway& runway, bool tire_relaxation,
                                                     bool chute_out, double t_s, const ReducedState& s,
                                                     double delayed_command_Pa);

class ReducedModel final : public LandingModel {
 public:
  [[nodiscard]] std::string name() const override { return "reduced"; }
  using LandingModel::run;
  [[nodiscard]] RunRecord run(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows,
                              ControlSink& samples) const override;
};

}  // namespace lgsim
