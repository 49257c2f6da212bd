// The articulated aircraft of spec section 5 in Simbody: fuselage, per gear leg a sliding strut and a
// wheel, with the force elements of force_elements.hpp, built from the same AircraftParams as the
// reduced model. The planar model lumps the n main legs into one leg: masses, gas area and volume,
// damping, stiffnesses, Jw, Bw and Kb are n times one leg's, and one controller channel brakes it.
//
// Frames: the runway's vertical plane is Simbody's X-Y plane (X forwards along the runway, Y up).
// Fuselage: a Planar mobilizer on Ground (q = pitch about Z, X, Y of the body origin). Body origin O:
// the CG of the whole aircraft at the gravity-only static equilibrium at zero pitch (spec 10), where
// the main contact is a aft of it, the nose contact b ahead and O is hc above the runway. Strut: a Slider
// on the fuselage whose frame x axis is the body's +Y, so q = stroke s (0 at full extension,
// positive compressing; spec 10: no rake). Wheel: a Pin on the strut, its frames turned half a turn
// about X so that q increases when the wheel rolls forwards. The struts' and wheels' mass centres
// are at the hub.
#pragma once

#include "models/multibody/simbody_includes.hpp"

#include <memory>

#include "models/multibody/force_elements.hpp"
#include "models/landing_setup.hpp"

namespace lgsim::mb {

enum class Leg { Main = 0, Nose = 1 };

/// Read-out of one (lumped) gear leg at a state.
struct LegReadout {
  double stroke_m = 0.0;          ///< s [m]
  double stroke_rate_mps = 0.0;   ///< s_dot [m/s]
  OleoStrutForce strut;           ///< strut force (lumped leg) [N]
  TireContact tire;               ///< tire contact (lumped leg loads) [N]
  double brake_torque_Nm = 0.0;   ///< lumped brake torque acting on the wheel [N m]
  double pressure_Pa = 0.0;       ///< actuator pressure [Pa]
};

/// What to put in the system (tests switch parts off).
struct LandingSystemOptions {
  bool airframe_loads = true;   ///< drag, lift, chute and thrust
  bool tire_relaxation = true;  ///< relaxation-length slip state (spec 2: default in the multibody model)
  double lift_slope_per_rad = 0.0;  ///< dCy/dtheta nose-up (AirframeLoadsElement); 0: ground-roll lift [1/rad]
  /// The wheels' spin, slip, valve and brake in a wheel sub-model outside Simbody (multibody.coupling:
  /// multirate); the tire and brake elements then apply the loads the model holds (force_elements.hpp).
  bool multirate = false;
};

class LandingSystem {
 public:
  /// Keeps references to `ac` and `runway`: they must outlive the system.
  LandingSystem(const AircraftParams& ac, const Runway& runway, const ChuteSettings& chute,
                LandingSystemOptions options = {});
  LandingSystem(const LandingSystem&) = delete;
  LandingSystem& operator=(const LandingSystem&) = delete;

  [[nodiscard]] SimTK::MultibodySystem& system() { return system_; }
  [[nodiscard]] const SimTK::MultibodySystem& system() const { return system_; }
  [[nodiscard]] const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  [[nodiscard]] const SimTK::State& defaultState() const { return system_.getDefaultState(); }

  // --- coordinates of the fuselage body origin O (the CG reference point) ---
  [[nodiscard]] double getX(const SimTK::State& s) const { return fuselage_.getOneQ(s, 1); }
  [[nodiscard]] double getHeight(const SimTK::State& s) const { return fuselage_.getOneQ(s, 2); }
  [[nodiscard]] double getPitch(const SimTK::State& s) const { return fuselage_.getOneQ(s, 0); }
  [[nodiscard]] double getSpeed(const SimTK::State& s) const { return fuselage_.getOneU(s, 1); }
  [[nodiscard]] double getPitchRate(const SimTK::State& s) const { return fuselage_.getOneU(s, 0); }

  /// Needs Stage::Velocity.
  [[nodiscard]] LegReadout readLeg(const SimTK::State& s, Leg leg) const;
  [[nodiscard]] const SimTK::MobilizedBody::Slider& strut(Leg leg) const { return legs_[int(leg)].strut; }
  [[nodiscard]] const SimTK::MobilizedBody::Pin& wheel(Leg leg) const { return legs_[int(leg)].wheel; }
  [[nodiscard]] const TireElement& tire(Leg leg) const { return *legs_[int(leg)].tire; }
  [[nodiscard]] const OleoStrutElement& oleo(Leg leg) const { return *legs_[int(leg)].oleo; }
  [[nodiscard]] const WheelBrakeElement& brake(Leg leg) const { return *legs_[int(leg)].brake; }
  [[nodiscard]] const AirframeLoadsElement& airframe() const { return *airframe_; }
  [[nodiscard]] const SimTK::MobilizedBody::Planar& fuselage() const { return fuselage_; }
  /// The (lumped) wheel's spin parameters and the leg's brake (lumped torque gain).
  [[nodiscard]] const WheelParams& lumpedWheel(Leg leg) const { return legs_[int(leg)].wheel_params; }
  [[nodiscard]] const BrakeActuatorParams& lumpedBrake(Leg leg) const { return legs_[int(leg)].brake_params; }

  /// The force subsystem and each element's Force handle, so that a test can read one element's
  /// contribution alone (Force::calcForceContribution).
  [[nodiscard]] const SimTK::GeneralForceSubsystem& forces() const { return forces_; }
  [[nodiscard]] const SimTK::Force& oleoForce(Leg leg) const { return forces_.getForce(legs_[int(leg)].oleo_ix); }
  [[nodiscard]] const SimTK::Force& tireForce(Leg leg) const { return forces_.getForce(legs_[int(leg)].tire_ix); }
  [[nodiscard]] const SimTK::Force& brakeForce(Leg leg) const { return forces_.getForce(legs_[int(leg)].brake_ix); }
  [[nodiscard]] const SimTK::Force& airframeForce() const { return forces_.getForce(airframe_ix_); }

  /// Spec 10 "Runway position": from now on a segment's from_m is measured from the main contact's position
  /// in `s` (the run's initial state), for both tires and for runwayX.
  void setRunwayOrigin(const SimTK::State& s);
  /// The runway position of a ground X (RunwayFrame): what the runway is looked up at.
  [[nodiscard]] double runwayX(double ground_x_m) const { return runway_frame_.at(ground_x_m); }

  /// Kinetic plus potential energy (gravity, gas springs, end stops, tire springs) [J]; Stage::Position+.
  [[nodiscard]] double calcMechanicalEnergy(const SimTK::State& s) const;
  /// Energy taken out by every dissipative element since t = 0 [J].
  [[nodiscard]] double getDissipatedWork(const SimTK::State& s) const;
  /// Work done by drag, lift, chute and thrust since t = 0 [J].
  [[nodiscard]] double getExternalWork(const SimTK::State& s) const { return airframe_->getExternalWork(s); }

  /// Total mass of the model [kg] (equals the aircraft's m).
  [[nodiscard]] double totalMass() const { return ac_.mass_kg; }
  [[nodiscard]] int legCount() const { return ac_.braked_wheels; }
  [[nodiscard]] const OleoStrutParams& lumpedOleo(Leg leg) const { return legs_[int(leg)].oleo_params; }
  [[nodiscard]] const TireParams& lumpedTire(Leg leg) const { return legs_[int(leg)].tire_params; }
  /// Unsprung mass of a (lumped) leg: strut and wheel [kg].
  [[nodiscard]] double unsprungMass(Leg leg) const { return legs_[int(leg)].unsprung_kg; }

  /// On-ground start (spec 10): the quasi-static trim at `speed` with lift and chute (per the scenario's
  /// chute at t = 0), unbraked, wheels rolling free (omega = v / R, kappa = 0), found by Newton on
  /// the heave, pitch and stroke accelerations. Returns the state at t = 0. Throws SimulationError
  /// if Newton does not converge.
  [[nodiscard]] SimTK::State makeTrimmedState(double speed_mps) const;
  /// Touchdown start (spec 10): airborne at `speed`, sinking at `sink_rate`, nose up by `pitch`,
  /// main tire `clearance` above the runway, struts extended on their extension stops, wheels not turning.
  [[nodiscard]] SimTK::State makeTouchdownState(double speed_mps, double sink_rate_mps, double pitch_rad,
                                                double clearance_m) const;

 private:
  struct LegModel {
    SimTK::MobilizedBody::Slider strut;
    SimTK::MobilizedBody::Pin wheel;
    OleoStrutParams oleo_params;
    TireParams tire_params;
    WheelParams wheel_params;
    BrakeActuatorParams brake_params;
    double unsprung_kg = 0.0;
    const OleoStrutElement* oleo = nullptr;    // owned by the force subsystem
    const TireElement* tire = nullptr;         // owned by the force subsystem
    const WheelBrakeElement* brake = nullptr;  // owned by the force subsystem
    SimTK::ForceIndex oleo_ix, tire_ix, brake_ix;
  };
  void setWheelsRollingFree(SimTK::State& s) const;

  const AircraftParams& ac_;
  RunwayFrame runway_frame_;  // read by the tire elements (declared before the system that owns them)
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody::Planar fuselage_;
  LegModel legs_[2];
  const AirframeLoadsElement* airframe_ = nullptr;  // owned by the force subsystem
  SimTK::ForceIndex airframe_ix_;
};

}  // namespace lgsim::mb
