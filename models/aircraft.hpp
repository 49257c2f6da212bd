// Aircraft parameters: the reference aircraft of spec section 1 and its gear table.
// Every field carries its symbol and unit; validate() checks each range and names the field.
#pragma once

#include <string>

#include "gear_dynamics/brake_actuator.hpp"

namespace lgsim {

/// One gear leg of the multibody model (spec section 1, gear table; section 10, end stops).
/// For the lumped main leg of the planar model the loader keeps per-leg values; the multibody model
/// scales by the number of legs.
struct GearLegParams {
  double gas_preload_Pa = 0.0;             ///< p0: oleo gas pressure at full extension [Pa], > 0
  double piston_area_m2 = 0.0;             ///< A: gas piston area [m^2], > 0
  double gas_volume_m3 = 0.0;              ///< V0: gas volume at full extension [m^3], > A * stroke
  double polytropic_exponent = 1.1;        ///< n_poly [-], in [1, 1.4]
  double orifice_compression_Ns2pm2 = 0.0; ///< c_q compression: quadratic damping [N/(m/s)^2], >= 0
  double orifice_rebound_Ns2pm2 = 0.0;     ///< c_q rebound [N/(m/s)^2], >= 0
  double linear_damping_Nspm = 0.0;        ///< c_lin: seal friction and low-speed orifice flow [N s/m], >= 0
  double stroke_max_m = 0.0;               ///< stroke at full compression [m], > 0
  double strut_mass_kg = 0.0;              ///< sliding strut part [kg], > 0
  double wheel_mass_kg = 0.0;              ///< wheel assembly [kg], > 0
  double tire_free_radius_m = 0.0;         ///< unloaded tire radius [m], > 0
  double tire_stiffness_Npm = 0.0;         ///< tire radial stiffness [N/m], > 0
  double tire_damping_Nspm = 0.0;          ///< tire radial damping [N s/m], >= 0
  double wheel_spin_inertia_kgm2 = 0.0;    ///< wheel spin inertia [kg m^2], > 0
  double wheel_bearing_damping_Nms = 0.0;  ///< bearing viscous coefficient [N m s], >= 0
  double relaxation_length_m = 0.0;        ///< sigma: longitudinal tire relaxation length [m], > 0
  double end_stop_stiffness_Npm = 5e7;     ///< end-stop penalty spring [N/m] (spec 10), > 0
  double end_stop_damping_Nspm = 5e4;      ///< end-stop penalty damping [N s/m] (spec 10), >= 0

  void validate() const;
};

/// The aircraft of the reduced and multibody models (spec section 1 symbols).
struct AircraftParams {
  std::string name;
  double mass_kg = 0.0;                 ///< m: aircraft mass [kg], > 0
  double gravity_mps2 = 9.81;           ///< g [m/s^2], > 0
  double air_density_kgpm3 = 1.225;     ///< rho [kg/m^3], > 0
  int braked_wheels = 2;                ///< n: braked main wheels, one per main leg, >= 1
  double reference_area_m2 = 0.0;       ///< S: drag and lift reference area [m^2], > 0
  double drag_coefficient = 0.0;        ///< Cx: ground-roll drag coefficient [-], >= 0
  double lift_coefficient = 0.0;        ///< Cy: ground-roll lift coefficient [-], >= 0
  double chute_drag_coefficient = 0.0;  ///< Csx [-], >= 0
  double chute_area_m2 = 0.0;           ///< Ssx [m^2], >= 0
  double thrust_at_rest_N = 0.0;        ///< T0_ini: residual thrust at rest [N]
  double thrust_slope_N_per_mps = 0.0;  ///< Kt: T0 = T0_ini + Kt v [N/(m/s)]
  double main_gear_aft_m = 0.0;         ///< a: main-gear contact aft of the CG [m], > 0
  double nose_gear_ahead_m = 0.0;       ///< b: nose-gear contact ahead of the CG [m], > 0
  double cg_height_m = 0.0;             ///< hc: CG height above the runway [m], > 0
  double chute_line_above_cg_m = 0.0;   ///< hs: chute line above the CG [m]
  double thrust_line_above_cg_m = 0.0;  ///< ht: thrust line above the CG [m]
  double wheel_radius_m = 0.0;          ///< r: main-wheel rolling radius [m], > 0
  double wheel_inertia_kgm2 = 0.0;      ///< Jw: main-wheel spin inertia [kg m^2], > 0
  double wheel_bearing_damping_Nms = 0.0;  ///< Bw: main-wheel bearing viscous coefficient [N m s], >= 0
  double relaxation_length_m = 0.25;    ///< sigma: main-tire relaxation length [m], > 0 (spec 2)
  double pitch_inertia_kgm2 = 0.0;      ///< Iyy: fuselage pitch inertia [kg m^2], > 0 (multibody only)
  BrakeActuatorParams brake;            ///< per braked wheel (spec 4)
  GearLegParams main_leg;               ///< one main leg (multibody only)
  GearLegParams nose_leg;               ///< the nose leg (multibody only)

  void validate() const;

  /// Static nose-gear share a / (a + b).
  [[nodiscard]] double staticNoseShare() const { return main_gear_aft_m / (main_gear_aft_m + nose_gear_ahead_m); }
  [[nodiscard]] double weight_N() const { return mass_kg * gravity_mps2; }
};

/// Loads an aircraft file (models/aircraft/*.yaml). Throws InputError naming file, line and key.
[[nodiscard]] AircraftParams loadAircraftFile(const std::string& file);

/// The reference aircraft `fighter_chute` from the repository's models/aircraft/fighter_chute.yaml.
[[nodiscard]] AircraftParams referenceAircraft();

}  // namespace lgsim
