// The 3D model's Simbody force elements (spec 12) over the pure laws of gear_dynamics/: the tire with its
// longitudinal and lateral force (combined slip), the brake on a wheel of it, and the airframe loads in 3D.
// The oleo strut is the planar model's OleoStrutElement (it acts along a slider, whatever the slider's axis).
//
// Frames (landing_system_3d.hpp): Ground X along the runway (forwards), Y to the left, Z up; the runway is the
// plane Z = 0 (ISO 8855 axes). A wheel's axle is its body's Y axis.
//
// Per wheel, at the hub H (its body origin):
//   heading h: the unit vector on the runway plane the wheel rolls along; lateral l = Z x h (to the wheel's left).
//     main wheels: the rolling direction of the wheel, axle x Z, normalised (the axle's projection turned a
//       quarter turn);
//     nose, castering (default): the direction of the hub's velocity on the runway plane (the wheel swivels to its
//       velocity, spec 12); it then carries no side force;
//     nose, steered: the fuselage's heading (its X axis projected on the runway plane) turned by the steering angle
//       delta about Z (delta > 0 turns the wheel to the left).
//   spin rate omega: a main wheel's w_W . l (w_W its angular velocity in ground; l is its axle at zero roll), so
//     that v_h - omega R is exactly the velocity of the wheel's material point at C along h; a swivelled nose
//     wheel's w_W . a (a its axle: the body's fixed axle stands for the swivelled one; the model has no swivel
//     joint; trail and shimmy are neglected, spec 12).
//   slip lambda = (v_h - omega R) / max(|v_h|, 1) with v_h = v_H . h the hub's speed along h (spec 10),
//     R = min(hub height, R0);
//   slip angle alpha = atan2(v_l, max(|v_h|, 1)) (gear_dynamics/tire_lateral.hpp) with v_l the lateral velocity at
//     the contact: a main wheel's material point at C, v_H . l + R (w_W . h) (the roll rate moves it), the nose
//     wheel's hub, v_H . l; alpha > 0 when the contact slides to the wheel's left.
//   forces (gear_dynamics/tire_lateral.hpp, combinedSlipForce): Fx along h (braking: Fx < 0), Fy along l (alpha > 0:
//     Fy < 0), Fz along Z; applied at the wheel's material point at the contact point C on the runway plane below
//     the hub, so the whole aircraft gets the moment of each about its CG, and the friction's power is exactly
//     -(Fx (v_h - omega R) + Fy v_l) for a main wheel (the energy balance of tests/test_multibody3d.cpp). The
//     swivelled nose wheel's spin gets the torque -Fx R about its axle exactly (a pin mobility force corrects the
//     axle component of (p_HC x F); the strut carries its reaction, so the moment on the whole aircraft is
//     unchanged).
//   relaxation: kappa (spec 2, the planar model's law, tire_slip.hpp) on the longitudinal slip, alpha_r on the slip
//     angle (spec 12: 0.5 m main, 0.4 m nose); the forces are taken at (kappa, tan alpha_r).
#pragma once

#include "models/multibody/simbody_includes.hpp"

#include "gear_dynamics/brake_actuator.hpp"
#include "gear_dynamics/tire_lateral.hpp"
#include "gear_dynamics/tire_radial.hpp"
#include "models/aircraft.hpp"
#include "models/landing_setup.hpp"
#include "models/multibody/force_elements.hpp"
#include "models/runway.hpp"

namespace lgsim::mb3d {

/// How a wheel's heading is found (the header comment).
enum class WheelHeading { Rolling, Caster, Steered };

/// What the 3D tire element computes at a state (read-outs, the controller's truth, the output rows).
struct TireContact3d {
  SimTK::Vec3 hub{0.0};            ///< p_GH: hub position in ground [m]
  double runway_x_m = 0.0;         ///< where the runway is looked up: the contact's X minus the runway origin [m]
  double hub_height_m = 0.0;       ///< hub height above the runway [m]
  double loaded_radius_m = 0.0;    ///< R = min(height, R0) [m]
  SimTK::Vec3 heading{1, 0, 0};    ///< h (unit, on the runway plane)
  SimTK::Vec3 lateral{0, 1, 0};    ///< l = Z x h
  double heading_speed_mps = 0.0;  ///< v_h = v_H . h [m/s]
  double lateral_speed_mps = 0.0;  ///< v_l = v_H . l [m/s]
  double omega_radps = 0.0;        ///< spin rate about the axle in ground, positive rolling forwards [rad/s]
  double slip = 0.0;               ///< kinematic slip lambda [-]
  double force_slip = 0.0;         ///< the slip the force is taken at (kappa blended, tire_slip.hpp) [-]
  double slip_angle_rad = 0.0;     ///< kinematic slip angle alpha [rad]
  double force_slip_angle_rad = 0.0;  ///< the angle the force is taken at (alpha_r, or alpha without relaxation) [rad]
  double mu = 0.0;                 ///< |(Fx, Fy)| / Fz: the friction the tire uses [-]
  TireRadialForce radial;          ///< Fz and the deflection
  double Fx_N = 0.0;               ///< along h [N]
  double Fy_N = 0.0;               ///< along l [N]
  double drive_torque_Nm = 0.0;    ///< -Fx R: the spin-up torque about the axle [N m]
  double kappa_rate = 0.0;         ///< kappa_dot [1/s]
  double alpha_rate = 0.0;         ///< alpha_r_dot [rad/s]
  double slide_power_W = 0.0;      ///< -(Fx (v_h - omega R) + Fy v_l) >= 0: the friction's dissipation [W]
  const RunwaySegment* segment = nullptr;  ///< the segment under the contact
};

/// Where a tire looks the runway up: which side's list (spec 12) and the runway-position origin (spec 10).
struct RunwayLookup3d {
  const Runway* runway = nullptr;
  RunwaySide side = RunwaySide::Left;
  const double* origin_x_m = nullptr;  ///< ground X of the main contacts at t = 0 (LandingSystem3d owns it)
  /// On the centreline (the nose wheel): the side with the lower peak friction D there (on a split-mu runway the
  /// nose wheel's steering force is then the smaller one it could have).
  bool centreline = false;
};

/// The tire of one wheel: radial spring-damper (only pushes), longitudinal and lateral force by combined slip,
/// relaxation states kappa and alpha_r (z-states), the steering angle (steered nose, a discrete variable the
/// model's event handler sets) and the dissipated work.
class Tire3dElement final : public SimTK::Force::Custom::Implementation {
 public:
  Tire3dElement(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody::Pin& wheel,
                const SimTK::MobilizedBody& fuselage, TireParams radial, LateralPacejkaParams lateral,
                WheelHeading heading, bool relaxation, RunwayLookup3d lookup)
      : matter_(matter), wheel_(wheel), fuselage_(fuselage), radial_(radial), lateral_(lateral), heading_(heading),
        relaxation_(relaxation), lookup_(lookup) {
    radial_.validate();
    lateral_.validate();
  }

  [[nodiscard]] TireContact3d calcContact(const SimTK::State& s) const;  // Stage::Velocity
  [[nodiscard]] double getRelaxedSlip(const SimTK::State& s) const { return matter_.getZ(s)[kappa_ix_]; }
  void setRelaxedSlip(SimTK::State& s, double kappa) const { matter_.updZ(s)[kappa_ix_] = kappa; }
  [[nodiscard]] double getRelaxedSlipAngle(const SimTK::State& s) const { return matter_.getZ(s)[alpha_ix_]; }
  void setRelaxedSlipAngle(SimTK::State& s, double alpha) const { matter_.updZ(s)[alpha_ix_] = alpha; }
  /// Steered nose: delta [rad] (positive to the left); 0 otherwise.
  [[nodiscard]] double getSteerAngle(const SimTK::State& s) const;
  void setSteerAngle(SimTK::State& s, double delta_rad) const;
  [[nodiscard]] double getDissipatedWork(const SimTK::State& s) const { return matter_.getZ(s)[work_ix_]; }
  [[nodiscard]] const TireParams& radialParams() const { return radial_; }
  [[nodiscard]] WheelHeading headingMode() const { return heading_; }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBody::Pin wheel_;
  SimTK::MobilizedBody fuselage_;
  TireParams radial_;
  LateralPacejkaParams lateral_;
  WheelHeading heading_;
  bool relaxation_;
  RunwayLookup3d lookup_;
  mutable SimTK::ZIndex kappa_ix_, alpha_ix_, work_ix_;
  mutable SimTK::DiscreteVariableIndex steer_ix_;
};

/// Brake and bearing of one wheel of the 3D model: the planar WheelBrakeElement's law (spec 4, stiction, spec 10)
/// with the 3D tire's spin-up torque. Pressure a z-state, the valve's delayed command a discrete variable.
class WheelBrake3dElement final : public SimTK::Force::Custom::Implementation {
 public:
  WheelBrake3dElement(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody::Pin& wheel,
                      const Tire3dElement& tire, BrakeActuatorParams brake, bool braked, double bearing_damping_Nms)
      : matter_(matter), wheel_(wheel), tire_(tire), brake_(brake), braked_(braked), bearing_(bearing_damping_Nms) {
    brake_.validate();
  }

  /// Stiction-limited brake torque on the wheel, positive retarding [N m]; Stage::Velocity.
  [[nodiscard]] double calcBrakeTorque(const SimTK::State& s) const;
  [[nodiscard]] double getPressure(const SimTK::State& s) const { return braked_ ? matter_.getZ(s)[pressure_ix_] : 0.0; }
  [[nodiscard]] double getValveCommand(const SimTK::State& s) const;
  void setValveCommand(SimTK::State& s, double command_Pa) const;
  [[nodiscard]] double getDissipatedWork(const SimTK::State& s) const { return matter_.getZ(s)[work_ix_]; }
  /// Spin rate relative to the strut [rad/s].
  [[nodiscard]] double getRelativeOmega(const SimTK::State& s) const { return wheel_.getOneU(s, 0); }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBody::Pin wheel_;
  const Tire3dElement& tire_;
  BrakeActuatorParams brake_;
  bool braked_;
  double bearing_;
  mutable SimTK::ZIndex pressure_ix_, work_ix_;
  mutable SimTK::DiscreteVariableIndex valve_ix_;
};

/// Airframe loads in 3D, the planar AirframeLoadsElement's (spec 10) with the directions a yawed aircraft needs:
/// drag opposite the CG reference point's velocity on the runway plane and lift along Z, through the CG; the chute
/// opposite that velocity at the body point hs above the CG (it trails in the relative wind; no wind); thrust
/// along the body X axis ht above the CG. The speed is the magnitude of that velocity. On a straight roll these
/// are the planar element's loads exactly. Lift: Cy(theta) = Cy + dCy/dtheta max(theta, 0) (liftCoefficientAtPitch,
/// models/ground_loads.hpp), theta the fuselage X axis's elevation above the runway plane (nose up positive; the
/// planar element's pitch on a level, straight roll); dCy/dtheta is 0 for ground starts and the touchdown lift slope
/// for touchdown starts (touchdownLiftSlope), as in the planar model.
class Airframe3dElement final : public SimTK::Force::Custom::Implementation {
 public:
  Airframe3dElement(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& fuselage,
                    const AircraftParams& ac, ChuteSettings chute, bool enabled, double lift_slope_per_rad = 0.0)
      : matter_(matter), fuselage_(fuselage), ac_(ac), chute_(chute), enabled_(enabled),
        lift_slope_per_rad_(lift_slope_per_rad) {}

  [[nodiscard]] double getExternalWork(const SimTK::State& s) const { return matter_.getZ(s)[work_ix_]; }
  [[nodiscard]] double getLiftSlope() const { return lift_slope_per_rad_; }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  struct Loads {
    SimTK::Vec3 drag_lift{0.0}, chute{0.0}, thrust{0.0};  // in ground [N]
    double power_W = 0.0;
  };
  [[nodiscard]] Loads calcLoads(const SimTK::State& s) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBody fuselage_;
  const AircraftParams& ac_;
  ChuteSettings chute_;
  bool enabled_;
  double lift_slope_per_rad_;  // dCy/dtheta for nose-up pitch [1/rad], >= 0
  mutable SimTK::ZIndex work_ix_;
};

}  // namespace lgsim::mb3d
