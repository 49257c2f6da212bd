// The 3D aircraft of spec 12 in Simbody: the fuselage on a Free mobilizer (6 degrees of freedom), a left and a right
// main leg and the nose leg, each leg a sliding strut with one wheel (force_elements_3d.hpp), built from the same
// AircraftParams as the planar model. Unlike the planar model nothing is lumped: each main leg is ONE leg of the
// gear table (its masses, gas area, damping, stiffnesses, Jw, Bw and Kb), with its own brake, valve and channel.
//
// Frames and signs (ISO 8855 axes):
//   Ground: X along the runway (forwards, the landing direction), Y to the left, Z up; the runway is Z = 0 and its
//     centreline is Y = 0. Gravity along -Z.
//   Fuselage: a Free mobilizer on Ground. Body origin O: the CG of the whole aircraft at the gravity-only static
//     equilibrium at zero attitude (spec 10): the main contacts a aft of it at Y = +-t/2 (left +, right -), the nose
//     contact b ahead on the centreline, O hc above the runway. Body axes: x forwards, y to the left, z up.
//     Fuselage inertia about its own mass centre: Ixx (roll), Iyy (pitch), Izz (yaw), no products (spec 12).
//   Attitude: R_GB = Rz(heading) Ry(theta) Rx(roll) (body-fixed Z-Y-X). heading > 0: nose to the left;
//     roll > 0: right wing down; theta > 0 is nose DOWN, so the pitch reported (getPitch) is -theta, nose-up positive
//     as in the planar model.
//   Strut: a Slider on the fuselage along the body's +z (no rake, spec 10): q = stroke s (0 at full extension,
//     positive compressing). Wheel: a Pin on the strut about the body's +y (its axle), q increasing when the wheel
//     rolls forwards. Strut and wheel mass centres at the hub.
//   Lateral deviation: the CG's Y (positive left of the centreline).
// Channels: 0 = left main wheel, 1 = right main wheel (models/brake_port.hpp).
#pragma once

#include "models/multibody/simbody_includes.hpp"

#include "models/landing_setup.hpp"
#include "models/multibody/force_elements.hpp"
#include "models/multibody3d/force_elements_3d.hpp"

namespace lgsim::mb3d {

enum class Wheel { Left = 0, Right = 1, Nose = 2 };
inline constexpr Wheel kWheels[3] = {Wheel::Left, Wheel::Right, Wheel::Nose};
inline constexpr Wheel kMainWheels[2] = {Wheel::Left, Wheel::Right};

/// Read-out of one leg at a state (Stage::Velocity).
struct LegReadout3d {
  double stroke_m = 0.0;
  double stroke_rate_mps = 0.0;
  OleoStrutForce strut;
  TireContact3d tire;
  double brake_torque_Nm = 0.0;  ///< on the wheel, positive retarding [N m]
  double pressure_Pa = 0.0;
};

struct LandingSystem3dOptions {
  bool airframe_loads = true;
  bool tire_relaxation = true;          ///< longitudinal and lateral relaxation states (spec 2, 12)
  bool nose_steered = false;            ///< false: castering nose (spec 12 default); true: steered by the model
  double lift_slope_per_rad = 0.0;      ///< dCy/dtheta nose-up (Airframe3dElement); 0: ground-roll lift [1/rad]
  LateralPacejkaParams main_lateral{8.0, 1.3, 0.5};  ///< spec 12
  LateralPacejkaParams nose_lateral{8.0, 1.3, 0.4};
};

class LandingSystem3d {
 public:
  /// Keeps references to `ac` and `runway`: they must outlive the system.
  LandingSystem3d(const AircraftParams& ac, const Runway& runway, const ChuteSettings& chute,
                  LandingSystem3dOptions options = {});
  LandingSystem3d(const LandingSystem3d&) = delete;
  LandingSystem3d& operator=(const LandingSystem3d&) = delete;

  [[nodiscard]] SimTK::MultibodySystem& system() { return system_; }
  [[nodiscard]] const SimTK::MultibodySystem& system() const { return system_; }
  [[nodiscard]] const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  [[nodiscard]] const SimTK::MobilizedBody::Free& fuselage() const { return fuselage_; }

  // --- the fuselage's attitude and the CG's motion (Stage::Position / Velocity) ---
  [[nodiscard]] double getHeading(const SimTK::State& s) const;  ///< [rad], nose left positive
  [[nodiscard]] double getPitch(const SimTK::State& s) const;    ///< [rad], nose up positive
  [[nodiscard]] double getRoll(const SimTK::State& s) const;     ///< [rad], right wing down positive
  [[nodiscard]] double getYawRate(const SimTK::State& s) const { return fuselage_.getBodyAngularVelocity(s)[2]; }
  [[nodiscard]] double getPitchRate(const SimTK::State& s) const;  ///< about the body's y, nose up positive [rad/s]
  [[nodiscard]] SimTK::Vec3 cgLocation(const SimTK::State& s) const {
    return matter_.calcSystemMassCenterLocationInGround(s);
  }
  [[nodiscard]] SimTK::Vec3 cgVelocity(const SimTK::State& s) const {
    return matter_.calcSystemMassCenterVelocityInGround(s);
  }

  [[nodiscard]] LegReadout3d readLeg(const SimTK::State& s, Wheel w) const;
  [[nodiscard]] const SimTK::MobilizedBody::Slider& strut(Wheel w) const { return legs_[int(w)].strut; }
  [[nodiscard]] const SimTK::MobilizedBody::Pin& wheel(Wheel w) const { return legs_[int(w)].wheel; }
  [[nodiscard]] const Tire3dElement& tire(Wheel w) const { return *legs_[int(w)].tire; }
  [[nodiscard]] const mb::OleoStrutElement& oleo(Wheel w) const { return *legs_[int(w)].oleo; }
  [[nodiscard]] const WheelBrake3dElement& brake(Wheel w) const { return *legs_[int(w)].brake; }
  [[nodiscard]] const SimTK::GeneralForceSubsystem& forces() const { return forces_; }
  [[nodiscard]] double unsprungMass(Wheel w) const { return legs_[int(w)].unsprung_kg; }
  [[nodiscard]] double totalMass() const { return ac_.mass_kg; }
  [[nodiscard]] double track() const { return ac_.geometry.main_gear_track_m; }

  /// Spec 10 "Runway position": from now on a segment's from_m is measured from the main contacts' X in `s`.
  void setRunwayOrigin(const SimTK::State& s);

  [[nodiscard]] double calcMechanicalEnergy(const SimTK::State& s) const { return system_.calcEnergy(s); }
  [[nodiscard]] double getDissipatedWork(const SimTK::State& s) const;
  [[nodiscard]] double getExternalWork(const SimTK::State& s) const { return airframe_->getExternalWork(s); }

  /// On-ground start (spec 10): the quasi-static trim at `speed` with lift and chute, unbraked, wheels rolling free,
  /// found by Newton on the heave, pitch and roll accelerations and the three stroke accelerations (roll comes out
  /// zero on a symmetric aircraft). Throws SimulationError if Newton does not converge.
  [[nodiscard]] SimTK::State makeTrimmedState(double speed_mps) const;
  /// Touchdown start (spec 10, the planar model's LandingSystem::makeTouchdownState in 3D): airborne at `speed` along
  /// the centreline, sinking at `sink_rate`, nose up by `pitch`, wings level, no heading, no lateral or angular
  /// velocity, both main tires `clearance` above the runway, struts hanging on their extension stops
  /// (oleoHangingStroke), wheels not turning (the relaxed slips at the kinematic ones).
  [[nodiscard]] SimTK::State makeTouchdownState(double speed_mps, double sink_rate_mps, double pitch_rad,
                                                double clearance_m) const;

 private:
  struct LegModel {
    SimTK::MobilizedBody::Slider strut;
    SimTK::MobilizedBody::Pin wheel;
    OleoStrutParams oleo_params;
    TireParams tire_params;
    WheelParams wheel_params;
    double unsprung_kg = 0.0;
    const mb::OleoStrutElement* oleo = nullptr;  // owned by the force subsystem
    const Tire3dElement* tire = nullptr;
    const WheelBrake3dElement* brake = nullptr;
  };
  void setWheelsRollingFree(SimTK::State& s) const;
  void setAttitude(SimTK::State& s, double height_m, double theta_rad, double roll_rad) const;

  const AircraftParams& ac_;
  double runway_origin_x_m_ = 0.0;  // read by the tires (declared before the system that owns them)
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody::Free fuselage_;
  LegModel legs_[3];
  const Airframe3dElement* airframe_ = nullptr;
};

}  // namespace lgsim::mb3d
