// Thin Simbody force elements over the pure gear laws of gear_dynamics/ (spec section 5).
// Each element is a Force::Custom::Implementation: it reads the state, calls a law, applies the result,
// and integrates its own state (tire slip, brake pressure) and its dissipated or external work as
// Simbody z-states allocated in realizeTopology. The Force::Custom handle owns the implementation;
// LandingSystem keeps a non-owning pointer to it for read-outs.
//
// The runway's vertical plane is Simbody's X-Y plane: X along the runway (forwards), Y up, pitch a
// rotation about Z (nose-up positive). A wheel's forward rolling rate is minus its angular velocity
// about Z.
#pragma once

#include "models/multibody/simbody_includes.hpp"

#include <algorithm>

#include "gear_dynamics/brake_actuator.hpp"
#include "gear_dynamics/oleo_strut.hpp"
#include "gear_dynamics/tire_radial.hpp"
#include "models/aircraft.hpp"
#include "models/ground_loads.hpp"
#include "models/landing_setup.hpp"
#include "models/runway.hpp"

namespace lgsim::mb {

/// Oleo strut along a slider mobilizer whose coordinate is the stroke s (positive compressing).
/// The force acts on strut and fuselage alike (applyOneMobilityForce carries the reaction).
class OleoStrutElement final : public SimTK::Force::Custom::Implementation {
 public:
  OleoStrutElement(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody::Slider& strut,
                   OleoStrutParams params)
      : matter_(matter), strut_(strut), params_(params) {
    params_.validate();
  }

  [[nodiscard]] double getStroke(const SimTK::State& s) const { return strut_.getOneQ(s, 0); }
  [[nodiscard]] double getStrokeRate(const SimTK::State& s) const { return strut_.getOneU(s, 0); }
  [[nodiscard]] OleoStrutForce calcStrutForce(const SimTK::State& s) const {
    return calcOleoStrutForce(params_, getStroke(s), getStrokeRate(s));
  }
  [[nodiscard]] double getDissipatedWork(const SimTK::State& s) const { return matter_.getZ(s)[work_ix_]; }
  [[nodiscard]] const OleoStrutParams& params() const { return params_; }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBody::Slider strut_;
  OleoStrutParams params_;
  mutable SimTK::ZIndex work_ix_;  // topology cache: dissipated work [J]
};

/// Where a runway segment's `from_m` is measured from (spec 10, "Runway position"): the distance the main
/// contact has travelled since the start, i.e. a ground X minus the main hub's X at t = 0, which sits a aft of
/// the CG (not at X = 0). LandingSystem owns it; the model sets the origin from its initial state.
struct RunwayFrame {
  double origin_x_m = 0.0;  ///< ground X of the main contact at t = 0 [m]
  [[nodiscard]] double at(double ground_x_m) const { return ground_x_m - origin_x_m; }
};

/// What the tire element computes at a state (for read-outs and the controller's truth).
struct TireContact {
  double hub_x_m = 0.0;          ///< p_GH.x: hub (and contact) position in ground [m]
  double runway_x_m = 0.0;       ///< where the runway is looked up: RunwayFrame::at(hub_x_m) [m]
  double hub_height_m = 0.0;     ///< h: hub height above the runway [m]
  double loaded_radius_m = 0.0;  ///< R = min(h, R0): rolling radius for the slip (spec 10) [m]
  double hub_speed_mps = 0.0;    ///< v_GH.x [m/s]
  double omega_radps = 0.0;      ///< forward rolling rate of the wheel in ground [rad/s]
  double slip = 0.0;             ///< kinematic slip (v - omega R) / max(|v|, 1) [-]
  double force_slip = 0.0;       ///< the slip the friction is taken at (kappa, or the kinematic slip) [-]
  double mu = 0.0;               ///< Pacejka friction coefficient of the runway segment under the contact [-]
  TireRadialForce radial;        ///< vertical load Fz, deflection
  double longitudinal_N = 0.0;   ///< Fx = -mu Fz on the wheel at the contact point, forwards positive [N]
  double drive_torque_Nm = 0.0;  ///< -Fx R: torque of Fx about the axle, spinning the wheel forwards [N m]
  double slip_speed_mps = 0.0;   ///< v_GC.x: velocity of the wheel's material point at the contact [m/s]
  double kappa_rate = 0.0;       ///< kappa_dot of the relaxation tire (0 without relaxation) [1/s]
};

/// Tire: radial spring-damper against the runway plane (only pushes) and the longitudinal Pacejka
/// force at the contact point, from the runway segment under that contact (spec 2, 5, 10). Optional
/// relaxation-length slip state kappa (spec 2, default on in the multibody model).
class TireElement final : public SimTK::Force::Custom::Implementation {
 public:
  /// `multirate`: the wheel's spin, slip and friction live in the wheel sub-model
  /// (gear_dynamics/wheel_spin_submodel.hpp); this element then applies the radial force and
  /// Fx = -mu_held Fz at the hub, mu_held a discrete variable the model sets at each macro step (the
  /// sub-model's load-weighted mean friction over it), and leaves the slip state constant.
  /// `frame` (kept by reference) places the runway's segments in ground (RunwayFrame); `radial` also carries the
  /// relaxation length and its refinements (TireParams::relaxedSlipLaw).
  TireElement(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& wheel, TireParams radial,
              bool relaxation, const Runway& runway, const RunwayFrame& frame, bool multirate = false)
      : matter_(matter), wheel_(wheel), radial_(radial), relaxation_(relaxation),
        runway_(runway), frame_(frame), multirate_(multirate) {
    radial_.validate();
  }

  /// Multirate: the held friction coefficient (Stage::Dynamics).
  [[nodiscard]] double getHeldFriction(const SimTK::State& s) const;
  void setHeldFriction(SimTK::State& s, double mu) const;
  /// Hub height, vertical speed and radial force (lumped) [N]; needs Stage::Velocity.
  [[nodiscard]] TireRadialForce calcRadial(const SimTK::State& s) const {
    return calcTireRadialForce(radial_, wheel_.getBodyOriginLocation(s)[1], wheel_.getBodyOriginVelocity(s)[1]);
  }

  [[nodiscard]] TireContact calcContact(const SimTK::State& s) const;  // needs Stage::Velocity
  [[nodiscard]] double getRelaxedSlip(const SimTK::State& s) const { return matter_.getZ(s)[kappa_ix_]; }
  /// kappa_dot [1/s]; needs Stage::Acceleration.
  [[nodiscard]] double getRelaxedSlipRate(const SimTK::State& s) const { return matter_.getZDot(s)[kappa_ix_]; }
  void setRelaxedSlip(SimTK::State& s, double kappa) const { matter_.updZ(s)[kappa_ix_] = kappa; }
  [[nodiscard]] double getDissipatedWork(const SimTK::State& s) const { return matter_.getZ(s)[work_ix_]; }
  [[nodiscard]] const TireParams& radialParams() const { return radial_; }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBody wheel_;
  TireParams radial_;
  bool relaxation_;
  const Runway& runway_;
  const RunwayFrame& frame_;
  bool multirate_;
  mutable SimTK::ZIndex kappa_ix_;  // relaxed slip [-]
  mutable SimTK::DiscreteVariableIndex mu_ix_;  // multirate: held friction coefficient [-]
  mutable SimTK::ZIndex work_ix_;   // dissipated work: radial damping and longitudinal slip [J]
};

/// Brake and bearing: equal and opposite torques on wheel and strut through the wheel's pin
/// (spec 4). The actuator pressure P is a z-state, driven by the valve's delayed command held in a
/// discrete variable that the controller's event handlers write (sample and hold, spec 5).
class WheelBrakeElement final : public SimTK::Force::Custom::Implementation {
 public:
  /// `brake` carries the lumped torque gain (Kb times the legs); an unbraked wheel has braked = false.
  /// `multirate`: brake, bearing and pressure live in the wheel sub-model; this element then applies only the
  /// reaction on the strut, the sub-model's mean brake-plus-bearing torque over the macro step, held in a
  /// discrete variable (the wheel body gets no torque about its axle).
  WheelBrakeElement(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody::Pin& wheel,
                    const TireElement& tire, BrakeActuatorParams brake, bool braked, double bearing_damping_Nms,
                    bool multirate = false)
      : matter_(matter), wheel_(wheel), tire_(tire), brake_(brake), braked_(braked), bearing_(bearing_damping_Nms),
        multirate_(multirate) {
    brake_.validate();
  }

  /// Multirate: the held reaction torque (brake plus bearing, positive retarding the wheel) [N m].
  [[nodiscard]] double getHeldStrutTorque(const SimTK::State& s) const;
  void setHeldStrutTorque(SimTK::State& s, double torque_Nm) const;

  /// Brake torque acting on the wheel, stiction-limited (positive retarding) [N m]; needs Stage::Velocity.
  [[nodiscard]] double calcBrakeTorque(const SimTK::State& s) const;
  [[nodiscard]] double getPressure(const SimTK::State& s) const { return braked_ ? matter_.getZ(s)[pressure_ix_] : 0.0; }
  void setPressure(SimTK::State& s, double p) const {
    if (braked_) matter_.updZ(s)[pressure_ix_] = p;
  }
  [[nodiscard]] double getValveCommand(const SimTK::State& s) const;
  void setValveCommand(SimTK::State& s, double command_Pa) const;
  [[nodiscard]] double getDissipatedWork(const SimTK::State& s) const { return matter_.getZ(s)[work_ix_]; }
  /// Spin rate of the wheel relative to its strut (what a wheel-speed sensor on the axle sees) [rad/s].
  [[nodiscard]] double getRelativeOmega(const SimTK::State& s) const { return wheel_.getOneU(s, 0); }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBody::Pin wheel_;
  const TireElement& tire_;
  BrakeActuatorParams brake_;
  bool braked_;
  double bearing_;
  bool multirate_;
  mutable SimTK::ZIndex pressure_ix_;              // P [Pa] (braked wheels only)
  mutable SimTK::DiscreteVariableIndex torque_ix_; // multirate: held reaction torque [N m]
  mutable SimTK::ZIndex work_ix_;                  // brake and bearing dissipation [J]
  mutable SimTK::DiscreteVariableIndex valve_ix_;  // delayed command at the valve [Pa]
};

/// Airframe loads on the fuselage at the points the reduced model assumes (spec 10): drag along the
/// runway and lift normal to it through the CG, chute along the runway hs above the CG, thrust along the
/// body x axis ht above the CG. Integrates the work these loads do (for the energy balance).
///
/// Lift coefficient: Cy(theta) = Cy + dCy/dtheta max(theta, 0), theta the fuselage pitch (nose up
/// positive; on the runway the angle of attack is about the pitch). dCy/dtheta is 0 for ground starts
/// (the ground-roll lift of spec 3, as in the reduced model) and, for touchdown starts, set so that the
/// lift at the touchdown attitude is the scenario's fraction of the weight (touchdownLiftSlope,
/// models/ground_loads.hpp; 14 CFR 25.473). Only nose-up pitch adds lift: the slope that puts the weight
/// on the wing at 6 deg (about 11 /rad) is the rotation from the ground-roll configuration, not a wing's
/// lift curve, and applied to the degree or so of nose-down squat under braking it would take away the
/// whole ground-roll lift of spec 1, which Eqs. 2-3 assume.
class AirframeLoadsElement final : public SimTK::Force::Custom::Implementation {
 public:
  AirframeLoadsElement(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& fuselage,
                       const AircraftParams& ac, ChuteSettings chute, bool enabled, double lift_slope_per_rad = 0.0)
      : matter_(matter), fuselage_(fuselage), ac_(ac), chute_(chute), enabled_(enabled),
        lift_slope_per_rad_(lift_slope_per_rad) {}

  [[nodiscard]] double getExternalWork(const SimTK::State& s) const { return matter_.getZ(s)[work_ix_]; }
  /// Cy(theta) as above [-].
  [[nodiscard]] double calcLiftCoefficient(double pitch_rad) const {
    return liftCoefficientAtPitch(ac_, lift_slope_per_rad_, pitch_rad);
  }
  [[nodiscard]] double getLiftSlope() const { return lift_slope_per_rad_; }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  struct Loads {
    SimTK::Vec3 drag_lift, chute, thrust;  // forces in ground [N]
    double power_W = 0.0;                  // their power on the fuselage [W]
  };
  [[nodiscard]] Loads calcLoads(const SimTK::State& s) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBody fuselage_;
  const AircraftParams& ac_;
  ChuteSettings chute_;
  bool enabled_;
  double lift_slope_per_rad_;      // dCy/dtheta for nose-up pitch [1/rad], >= 0
  mutable SimTK::ZIndex work_ix_;  // work done by the airframe loads [J]
};

}  // namespace lgsim::mb
