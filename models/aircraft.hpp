// Aircraft parameters: the reference aircraft of spec section 1 and its gear table, as plain data.
// The structs mirror the aircraft file's sections (models/aircraft/*.yaml) and every field is named
// stem_unit with the same stem as its key, so a range error names its key (gear_dynamics/param_check.hpp).
// The gear legs are composed of the law structs of gear_dynamics/, each of which validates itself.
// Loading a file is the scenarios layer's job (scenarios/io/aircraft_file.hpp).
#pragma once

#include <cmath>
#include <string>

#include "gear_dynamics/brake_actuator.hpp"
#include "gear_dynamics/oleo_strut.hpp"
#include "gear_dynamics/tire_radial.hpp"
#include "gear_dynamics/wheel_brake.hpp"

namespace lgsim {

/// Ground-roll aerodynamics (file section `aero:`).
struct AeroParams {
  double reference_area_m2 = 33.0;  ///< S: drag and lift reference area [m^2], > 0
  double drag_coefficient = 0.12;   ///< Cx: ground-roll drag coefficient [-], >= 0
  double lift_coefficient = 0.25;   ///< Cy: ground-roll lift coefficient [-], >= 0
  void validate() const;
};

/// The drag chute (file section `chute:`).
struct ChuteParams {
  double drag_coefficient = 0.55;   ///< Csx [-], >= 0
  double area_m2 = 16.0;            ///< Ssx [m^2], >= 0
  void validate() const;
};

/// Residual thrust T0 = T0_ini + Kt v (file section `thrust:`).
struct ThrustParams {
  double at_rest_N = 4000.0;        ///< T0_ini: residual thrust at rest [N]
  double slope_N_per_mps = -25.0;   ///< Kt [N/(m/s)]
  void validate() const;
};

/// Where the loads act, relative to the CG (file section `geometry:`).
struct GeometryParams {
  double main_gear_aft_m = 0.6;         ///< a: main-gear contact aft of the CG [m], > 0
  double nose_gear_ahead_m = 3.9;       ///< b: nose-gear contact ahead of the CG [m], > 0
  double cg_height_m = 1.6;             ///< hc: CG height above the runway [m], > 0
  double chute_line_above_cg_m = 0.4;   ///< hs: chute line above the CG [m]
  double thrust_line_above_cg_m = 0.1;  ///< ht: thrust line above the CG [m]
  double main_gear_track_m = 2.4;       ///< t: lateral distance between the two main legs (3D model only) [m], > 0
  void validate() const;
  /// The conventional tip-back angle atan(a / hc) [rad], to the static contact point. It is conservative: the contact
  /// stays under the axle as the tire rolls, so the CG passes over it near atan(a / (hc - r)) (25.6 deg against 20.6 deg
  /// for fighter_chute). Past it the aircraft is close to sitting back onto its tail; the models have no tail or
  /// fuselage contact with the runway and cannot go on from there.
  [[nodiscard]] double tipBackPitchRad() const { return std::atan(main_gear_aft_m / cg_height_m); }
};

/// One gear leg (file section `gear.main` / `gear.nose`): its strut, tire and wheel laws' parameters and its
/// unsprung masses. The main leg's wheel and tire are the one source of r, Jw, Bw and sigma for both models
/// and for the controllers' design model.
struct GearLegParams {
  OleoStrutParams strut;         ///< oleo strut (spec 1 gear table, spec 10 end stops)
  TireParams tire;               ///< radial spring-damper and relaxation length
  WheelParams wheel;             ///< rolling radius, spin inertia, bearing damping
  double strut_mass_kg = 0.0;    ///< sliding strut part [kg], > 0
  double wheel_mass_kg = 0.0;    ///< wheel assembly [kg], > 0
  void validate() const;
  [[nodiscard]] double unsprungMass_kg() const { return strut_mass_kg + wheel_mass_kg; }
};

struct GearParams {
  GearLegParams main;  ///< one main leg, with one braked wheel (the planar model lumps braked_wheels of them)
  GearLegParams nose;  ///< the nose leg, one free wheel
};

/// The aircraft of the reduced and multibody models (spec section 1 symbols).
struct AircraftParams {
  std::string name;
  double mass_kg = 15000.0;             ///< m: aircraft mass [kg], > the unsprung masses of the gear
  double gravity_mps2 = 9.81;           ///< g [m/s^2], > 0
  double air_density_kgpm3 = 1.225;     ///< rho [kg/m^3], >= 0
  int braked_wheels = 2;                ///< n: braked main wheels, one per main leg, >= 1
  double pitch_inertia_kgm2 = 1.2e5;    ///< Iyy: fuselage pitch inertia [kg m^2], > 0 (multibody only)
  double roll_inertia_kgm2 = 2.0e4;     ///< Ixx: fuselage roll inertia about the CG [kg m^2], > 0 (3D model only, spec 12)
  double yaw_inertia_kgm2 = 1.4e5;      ///< Izz: fuselage yaw inertia about the CG [kg m^2], > 0 (3D model only, spec 12)
  AeroParams aero;
  ChuteParams chute;
  ThrustParams thrust;
  GeometryParams geometry;
  BrakeActuatorParams brake;            ///< per braked wheel (spec 4)
  GearParams gear;

  /// Every section's validate(), then the checks across sections (the gear lighter than the aircraft).
  void validate() const;

  /// Static nose-gear share a / (a + b).
  [[nodiscard]] double staticNoseShare() const {
    return geometry.main_gear_aft_m / (geometry.main_gear_aft_m + geometry.nose_gear_ahead_m);
  }
  [[nodiscard]] double weight_N() const { return mass_kg * gravity_mps2; }
  /// At rest, no lift, no braking (docs/model.md 2.3): one main tire's and the nose tire's share of the weight [N].
  [[nodiscard]] double staticMainTireLoad_N() const;
  [[nodiscard]] double staticNoseTireLoad_N() const;
  /// The braked main wheel (r, Jw, Bw) and tire (sigma): one source for both models and the controllers.
  [[nodiscard]] const WheelParams& mainWheel() const { return gear.main.wheel; }
  [[nodiscard]] const TireParams& mainTire() const { return gear.main.tire; }
};

}  // namespace lgsim
