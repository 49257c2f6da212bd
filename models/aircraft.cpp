#include "models/aircraft.hpp"

#include <limits>

#include "scenarios/strict_yaml.hpp"

namespace lgsim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void GearLegParams::validate() const {
  requireInRange("gas_preload_Pa", gas_preload_Pa, 0.0, 1e9, true);
  requireInRange("piston_area_m2", piston_area_m2, 0.0, 10.0, true);
  requireInRange("polytropic_exponent", polytropic_exponent, 1.0, 1.4);
  requireInRange("orifice_compression_Ns2pm2", orifice_compression_Ns2pm2, 0.0, kInf);
  requireInRange("orifice_rebound_Ns2pm2", orifice_rebound_Ns2pm2, 0.0, kInf);
  requireInRange("linear_damping_Nspm", linear_damping_Nspm, 0.0, kInf);
  requireInRange("stroke_max_m", stroke_max_m, 0.0, 5.0, true);
  // The gas must not be compressed to zero volume within the stroke.
  requireInRange("gas_volume_m3", gas_volume_m3, piston_area_m2 * stroke_max_m, 100.0, true);
  requireInRange("strut_mass_kg", strut_mass_kg, 0.0, kInf, true);
  requireInRange("wheel_mass_kg", wheel_mass_kg, 0.0, kInf, true);
  requireInRange("tire_free_radius_m", tire_free_radius_m, 0.0, 5.0, true);
  requireInRange("tire_stiffness_Npm", tire_stiffness_Npm, 0.0, kInf, true);
  requireInRange("tire_damping_Nspm", tire_damping_Nspm, 0.0, kInf);
  requireInRange("wheel_spin_inertia_kgm2", wheel_spin_inertia_kgm2, 0.0, kInf, true);
  requireInRange("wheel_bearing_damping_Nms", wheel_bearing_damping_Nms, 0.0, kInf);
  requireInRange("relaxation_length_m", relaxation_length_m, 0.0, 10.0, true);
  requireInRange("end_stop_stiffness_Npm", end_stop_stiffness_Npm, 0.0, kInf, true);
  requireInRange("end_stop_damping_Nspm", end_stop_damping_Nspm, 0.0, kInf);
}

void AircraftParams::validate() const {
  requireInRange("mass_kg", mass_kg, 0.0, 1e6, true);
  requireInRange("gravity_mps2", gravity_mps2, 0.0, 100.0, true);
  requireInRange("air_density_kgpm3", air_density_kgpm3, 0.0, 10.0);
  requireInRange("braked_wheels", braked_wheels, 1, 64);
  requireInRange("reference_area_m2", reference_area_m2, 0.0, 1e4, true);
  requireInRange("drag_coefficient", drag_coefficient, 0.0, 10.0);
  requireInRange("lift_coefficient", lift_coefficient, 0.0, 10.0);
  requireInRange("chute_drag_coefficient", chute_drag_coefficient, 0.0, 10.0);
  requireInRange("chute_area_m2", chute_area_m2, 0.0, 1e4);
  requireInRange("thrust_at_rest_N", thrust_at_rest_N, -1e7, 1e7);
  requireInRange("thrust_slope_N_per_mps", thrust_slope_N_per_mps, -1e6, 1e6);
  requireInRange("main_gear_aft_m", main_gear_aft_m, 0.0, 100.0, true);
  requireInRange("nose_gear_ahead_m", nose_gear_ahead_m, 0.0, 100.0, true);
  requireInRange("cg_height_m", cg_height_m, 0.0, 100.0, true);
  requireInRange("chute_line_above_cg_m", chute_line_above_cg_m, -100.0, 100.0);
  requireInRange("thrust_line_above_cg_m", thrust_line_above_cg_m, -100.0, 100.0);
  requireInRange("wheel_radius_m", wheel_radius_m, 0.0, 5.0, true);
  requireInRange("wheel_inertia_kgm2", wheel_inertia_kgm2, 0.0, 1e4, true);
  requireInRange("wheel_bearing_damping_Nms", wheel_bearing_damping_Nms, 0.0, 1e4);
  requireInRange("relaxation_length_m", relaxation_length_m, 0.0, 10.0, true);
  requireInRange("pitch_inertia_kgm2", pitch_inertia_kgm2, 0.0, 1e9, true);
  brake.validate();
  main_leg.validate();
  nose_leg.validate();
}

namespace {
// Reads a number with a wide sanity range; the parameter struct's validate() checks the physical range.
double num(YamlMap& m, const std::string& key) { return m.number(key, -1e12, 1e12); }

template <class Params>
void validateSection(const Params& p, const YamlMap& m) {
  try {
    p.validate();
  } catch (const FieldRangeError& e) {
    throw m.errorFromField(e);
  }
}

GearLegParams readLeg(YamlMap m) {
  GearLegParams g;
  g.gas_preload_Pa = num(m, "gas_preload_MPa") * 1e6;
  g.piston_area_m2 = num(m, "piston_area_m2");
  g.gas_volume_m3 = num(m, "gas_volume_L") * 1e-3;
  g.polytropic_exponent = num(m, "polytropic_exponent");
  g.orifice_compression_Ns2pm2 = num(m, "orifice_compression_N_per_mps2");
  g.orifice_rebound_Ns2pm2 = num(m, "orifice_rebound_N_per_mps2");
  g.linear_damping_Nspm = num(m, "linear_damping_Nspm");
  g.stroke_max_m = num(m, "stroke_max_m");
  g.strut_mass_kg = num(m, "strut_mass_kg");
  g.wheel_mass_kg = num(m, "wheel_mass_kg");
  g.tire_free_radius_m = num(m, "tire_free_radius_m");
  g.tire_stiffness_Npm = num(m, "tire_stiffness_Npm");
  g.tire_damping_Nspm = num(m, "tire_damping_Nspm");
  g.wheel_spin_inertia_kgm2 = num(m, "wheel_spin_inertia_kgm2");
  g.wheel_bearing_damping_Nms = num(m, "wheel_bearing_damping_Nms");
  g.relaxation_length_m = num(m, "relaxation_length_m");
  g.end_stop_stiffness_Npm = m.number("end_stop_stiffness_Npm", g.end_stop_stiffness_Npm, -1e12, 1e12);
  g.end_stop_damping_Nspm = m.number("end_stop_damping_Nspm", g.end_stop_damping_Nspm, -1e12, 1e12);
  m.finish();
  validateSection(g, m);
  return g;
}
}  // namespace

AircraftParams loadAircraftFile(const std::string& file) {
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  YamlMap top(loadYamlFile(file), source, "");
  AircraftParams p;
  p.name = top.string("name");
  p.mass_kg = num(top, "mass_kg");
  p.gravity_mps2 = top.number("gravity_mps2", 9.81, -1e12, 1e12);
  p.air_density_kgpm3 = top.number("air_density_kgpm3", 1.225, -1e12, 1e12);
  p.braked_wheels = top.integer("braked_wheels", 2, 1, 64);
  p.pitch_inertia_kgm2 = num(top, "pitch_inertia_kgm2");

  YamlMap aero = top.map("aero");
  p.reference_area_m2 = num(aero, "reference_area_m2");
  p.drag_coefficient = num(aero, "drag_coefficient");
  p.lift_coefficient = num(aero, "lift_coefficient");
  aero.finish();

  YamlMap chute = top.map("chute");
  p.chute_drag_coefficient = num(chute, "drag_coefficient");
  p.chute_area_m2 = num(chute, "area_m2");
  chute.finish();

  YamlMap thrust = top.map("thrust");
  p.thrust_at_rest_N = num(thrust, "at_rest_N");
  p.thrust_slope_N_per_mps = num(thrust, "slope_N_per_mps");
  thrust.finish();

  YamlMap geo = top.map("geometry");
  p.main_gear_aft_m = num(geo, "main_gear_aft_m");
  p.nose_gear_ahead_m = num(geo, "nose_gear_ahead_m");
  p.cg_height_m = num(geo, "cg_height_m");
  p.chute_line_above_cg_m = num(geo, "chute_line_above_cg_m");
  p.thrust_line_above_cg_m = num(geo, "thrust_line_above_cg_m");
  geo.finish();

  YamlMap wheel = top.map("main_wheel");
  p.wheel_radius_m = num(wheel, "rolling_radius_m");
  p.wheel_inertia_kgm2 = num(wheel, "spin_inertia_kgm2");
  p.wheel_bearing_damping_Nms = num(wheel, "bearing_damping_Nms");
  p.relaxation_length_m = wheel.number("relaxation_length_m", 0.25, -1e12, 1e12);
  wheel.finish();

  YamlMap brake = top.map("brake");
  p.brake.delay_s = num(brake, "delay_s");
  p.brake.lag_s = num(brake, "lag_s");
  p.brake.rate_limit_Pa_s = num(brake, "rate_limit_MPa_per_s") * 1e6;
  p.brake.pressure_max_Pa = num(brake, "pressure_max_MPa") * 1e6;
  p.brake.return_pressure_Pa = num(brake, "return_pressure_MPa") * 1e6;
  p.brake.torque_gain_Nm_per_Pa = num(brake, "torque_gain_Nm_per_MPa") * 1e-6;
  brake.finish();
  validateSection(p.brake, brake);

  YamlMap gear = top.map("gear");
  p.main_leg = readLeg(gear.map("main"));
  p.nose_leg = readLeg(gear.map("nose"));
  gear.finish();
  top.finish();

  // Remaining fields: report at the section whose key carries the field's stem.
  try {
    p.validate();
  } catch (const FieldRangeError& e) {
    for (const YamlMap* m : {&top, &aero, &geo, &wheel}) {
      for (const auto& kv : m->node()) {
        const std::string k = kv.first.Scalar();
        if (k == e.field() || k.rfind(e.field() + "_", 0) == 0) throw m->errorFromField(e);
      }
    }
    throw top.error("", e.what());
  }
  return p;
}

AircraftParams referenceAircraft() {
  return loadAircraftFile(std::string(LGSIM_SOURCE_DIR) + "/models/aircraft/fighter_chute.yaml");
}

}  // namespace lgsim
