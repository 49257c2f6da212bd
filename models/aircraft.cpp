#include "models/aircraft.hpp"

#include <limits>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void AeroParams::validate() const {
  requireInRange("reference_area", "m2", reference_area_m2, 0.0, 1e4, true);
  requireInRange("drag_coefficient", "", drag_coefficient, 0.0, 10.0);
  requireInRange("lift_coefficient", "", lift_coefficient, 0.0, 10.0);
}

void ChuteParams::validate() const {
  requireInRange("drag_coefficient", "", drag_coefficient, 0.0, 10.0);
  requireInRange("area", "m2", area_m2, 0.0, 1e4);
}

void ThrustParams::validate() const {
  requireInRange("at_rest", "N", at_rest_N, -1e7, 1e7);
  requireInRange("slope", "N_per_mps", slope_N_per_mps, -1e6, 1e6);
}

void GeometryParams::validate() const {
  requireInRange("main_gear_aft", "m", main_gear_aft_m, 0.0, 100.0, true);
  requireInRange("nose_gear_ahead", "m", nose_gear_ahead_m, 0.0, 100.0, true);
  requireInRange("cg_height", "m", cg_height_m, 0.0, 100.0, true);
  requireInRange("chute_line_above_cg", "m", chute_line_above_cg_m, -100.0, 100.0);
  requireInRange("thrust_line_above_cg", "m", thrust_line_above_cg_m, -100.0, 100.0);
  requireInRange("main_gear_track", "m", main_gear_track_m, 0.0, 100.0, true);
}

void GearLegParams::validate() const {
  strut.validate();
  tire.validate();
  wheel.validate();
  requireInRange("strut_mass", "kg", strut_mass_kg, 0.0, kInf, true);
  requireInRange("wheel_mass", "kg", wheel_mass_kg, 0.0, kInf, true);
}

void AircraftParams::validate() const {
  requireInRange("gravity", "mps2", gravity_mps2, 0.0, 100.0, true);
  requireInRange("air_density", "kgpm3", air_density_kgpm3, 0.0, 10.0);
  requireInRange("braked_wheels", "", braked_wheels, 1, 64);
  requireInRange("pitch_inertia", "kgm2", pitch_inertia_kgm2, 0.0, 1e9, true);
  requireInRange("roll_inertia", "kgm2", roll_inertia_kgm2, 0.0, 1e9, true);
  requireInRange("yaw_inertia", "kgm2", yaw_inertia_kgm2, 0.0, 1e9, true);
  aero.validate();
  chute.validate();
  thrust.validate();
  geometry.validate();
  brake.validate();
  gear.main.validate();
  gear.nose.validate();
  // The fuselage carries what the gear does not: the aircraft must outweigh its unsprung masses.
  const double unsprung = braked_wheels * gear.main.unsprungMass_kg() + gear.nose.unsprungMass_kg();
  requireInRange("mass", "kg", mass_kg, unsprung, 1e6, true);
  gear.main.tire.requireCarries(staticMainTireLoad_N());
  gear.nose.tire.requireCarries(staticNoseTireLoad_N());
}

double AircraftParams::staticMainTireLoad_N() const {
  const GeometryParams& g = geometry;
  return weight_N() * g.nose_gear_ahead_m / (g.main_gear_aft_m + g.nose_gear_ahead_m) / braked_wheels;
}

double AircraftParams::staticNoseTireLoad_N() const {
  const GeometryParams& g = geometry;
  return weight_N() * g.main_gear_aft_m / (g.main_gear_aft_m + g.nose_gear_ahead_m);
}

}  // namespace lgsim
