#include "scenarios/io/aircraft_file.hpp"

#include <algorithm>
#include <stdexcept>

#include "scenarios/io/strict_yaml.hpp"

namespace lgsim {

namespace {

// Keys in SI are read as they are; a key in another unit says it in its name and is converted here.
constexpr double kMPa = 1e6;
constexpr double kLitre = 1e-3;

OleoStrutParams readStrut(YamlMap m) {
  OleoStrutParams p;
  p.gas_preload_Pa = m.quantity("gas_preload_MPa", kMPa);
  p.piston_area_m2 = m.quantity("piston_area_m2", 1.0);
  p.gas_volume_m3 = m.quantity("gas_volume_L", kLitre);
  p.polytropic_exponent = m.quantity("polytropic_exponent", 1.0);
  p.orifice_compression_N_per_mps2 = m.quantity("orifice_compression_N_per_mps2", 1.0);
  p.orifice_rebound_N_per_mps2 = m.quantity("orifice_rebound_N_per_mps2", 1.0);
  p.linear_damping_Nspm = m.quantity("linear_damping_Nspm", 1.0);
  p.stroke_max_m = m.quantity("stroke_max_m", 1.0);
  p.end_stop_stiffness_Npm = m.quantity("end_stop_stiffness_Npm", p.end_stop_stiffness_Npm, 1.0);
  p.end_stop_damping_Nspm = m.quantity("end_stop_damping_Nspm", p.end_stop_damping_Nspm, 1.0);
  m.finish();
  m.validate(p);
  return p;
}

TireParams readTire(YamlMap m, double static_load_N) {
  TireParams p;
  p.free_radius_m = m.quantity("free_radius_m", 1.0);
  p.stiffness_Npm = m.quantity("stiffness_Npm", 1.0);
  p.damping_Nspm = m.quantity("damping_Nspm", 1.0);
  p.relaxation_length_m = m.quantity("relaxation_length_m", 1.0);
  p.relaxation_blend_speed_mps = m.quantity("relaxation_blend_speed_mps", p.relaxation_blend_speed_mps, 1.0);
  p.sliding_relaxation_share_min = m.quantity("sliding_relaxation_share_min", p.sliding_relaxation_share_min, 1.0);
  p.carcass_damping_time_s = m.quantity("carcass_damping_time_s", p.carcass_damping_time_s, 1.0);
  m.finish();
  m.validate(p);
  try {
    p.requireCarries(static_load_N);
  } catch (const FieldRangeError& e) {
    throw m.errorFromField(e);
  }
  return p;
}

WheelParams readWheel(YamlMap m) {
  WheelParams p;
  p.rolling_radius_m = m.quantity("rolling_radius_m", 1.0);
  p.spin_inertia_kgm2 = m.quantity("spin_inertia_kgm2", 1.0);
  p.bearing_damping_Nms = m.quantity("bearing_damping_Nms", 1.0);
  m.finish();
  m.validate(p);
  return p;
}

/// `static_load_N`: the leg's tire's share of the weight at rest (the file's mass and geometry, read before).
GearLegParams readLeg(YamlMap m, double static_load_N) {
  GearLegParams g;
  g.strut = readStrut(m.map("strut"));
  g.tire = readTire(m.map("tire"), static_load_N);
  g.wheel = readWheel(m.map("wheel"));
  g.strut_mass_kg = m.quantity("strut_mass_kg", 1.0);
  g.wheel_mass_kg = m.quantity("wheel_mass_kg", 1.0);
  m.finish();
  m.validate(g);
  return g;
}

}  // namespace

AircraftParams loadAircraftFile(const std::string& file) { return loadAircraftFile(file, {}, ""); }

AircraftParams loadAircraftFile(const std::string& file, const std::vector<std::string>& overrides,
                                const std::string& shown_prefix) {
  YAML::Node root = loadYamlFile(file);
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  source->set_prefix = shown_prefix;
  for (const auto& o : overrides) source->overridden_paths.insert(applyOverride(root, o, shown_prefix));
  YamlMap top(root, source, "");
  AircraftParams p;
  p.name = top.string("name");
  p.mass_kg = top.quantity("mass_kg", 1.0);
  p.gravity_mps2 = top.quantity("gravity_mps2", p.gravity_mps2, 1.0);
  p.air_density_kgpm3 = top.quantity("air_density_kgpm3", p.air_density_kgpm3, 1.0);
  p.braked_wheels = top.integer("braked_wheels", 2, 1, 64);
  p.pitch_inertia_kgm2 = top.quantity("pitch_inertia_kgm2", 1.0);
  // The 3D model's (spec 12); optional, so that a planar aircraft file needs none of them.
  p.roll_inertia_kgm2 = top.quantity("roll_inertia_kgm2", p.roll_inertia_kgm2, 1.0);
  p.yaw_inertia_kgm2 = top.quantity("yaw_inertia_kgm2", p.yaw_inertia_kgm2, 1.0);

  YamlMap aero = top.map("aero");
  p.aero.reference_area_m2 = aero.quantity("reference_area_m2", 1.0);
  p.aero.drag_coefficient = aero.quantity("drag_coefficient", 1.0);
  p.aero.lift_coefficient = aero.quantity("lift_coefficient", 1.0);
  aero.finish();
  aero.validate(p.aero);

  YamlMap chute = top.map("chute");
  p.chute.drag_coefficient = chute.quantity("drag_coefficient", 1.0);
  p.chute.area_m2 = chute.quantity("area_m2", 1.0);
  chute.finish();
  chute.validate(p.chute);

  YamlMap thrust = top.map("thrust");
  p.thrust.at_rest_N = thrust.quantity("at_rest_N", 1.0);
  p.thrust.slope_N_per_mps = thrust.quantity("slope_N_per_mps", 1.0);
  thrust.finish();
  thrust.validate(p.thrust);

  YamlMap geo = top.map("geometry");
  p.geometry.main_gear_aft_m = geo.quantity("main_gear_aft_m", 1.0);
  p.geometry.nose_gear_ahead_m = geo.quantity("nose_gear_ahead_m", 1.0);
  p.geometry.cg_height_m = geo.quantity("cg_height_m", 1.0);
  p.geometry.chute_line_above_cg_m = geo.quantity("chute_line_above_cg_m", 1.0);
  p.geometry.thrust_line_above_cg_m = geo.quantity("thrust_line_above_cg_m", 1.0);
  p.geometry.main_gear_track_m = geo.quantity("main_gear_track_m", p.geometry.main_gear_track_m, 1.0);
  geo.finish();
  geo.validate(p.geometry);

  YamlMap brake = top.map("brake");
  p.brake.delay_s = brake.quantity("delay_s", 1.0);
  p.brake.lag_s = brake.quantity("lag_s", 1.0);
  p.brake.rate_limit_Pa_per_s = brake.quantity("rate_limit_MPa_per_s", kMPa);
  p.brake.pressure_max_Pa = brake.quantity("pressure_max_MPa", kMPa);
  p.brake.return_pressure_Pa = brake.quantity("return_pressure_MPa", kMPa);
  p.brake.torque_gain_Nm_per_Pa = brake.quantity("torque_gain_Nm_per_MPa", 1.0 / kMPa);
  brake.finish();
  brake.validate(p.brake);

  YamlMap gear = top.map("gear");
  // The tires' static loads come from the mass, gravity and geometry read (and the geometry checked) above.
  p.gear.main = readLeg(gear.map("main"), p.staticMainTireLoad_N());
  p.gear.nose = readLeg(gear.map("nose"), p.staticNoseTireLoad_N());
  gear.finish();
  top.finish();
  // The scenario reader's hint names these keys from aircraftFileTopLevelKeys(): a key read here but missing there
  // fails every aircraft load (and so the tests) instead of leaving the hint silent about it.
  const std::vector<std::string>& listed = aircraftFileTopLevelKeys();
  for (const std::string& k : top.knownKeys())
    if (std::find(listed.begin(), listed.end(), k) == listed.end())
      throw std::logic_error("aircraft file key '" + k + "' is missing from aircraftFileTopLevelKeys()");
  // What is left: the top-level fields and the checks across sections (mass against the unsprung masses).
  top.validate(p);
  return p;
}

const std::vector<std::string>& aircraftFileTopLevelKeys() {
  static const std::vector<std::string> keys = {
      "name", "mass_kg", "gravity_mps2", "air_density_kgpm3", "braked_wheels", "pitch_inertia_kgm2",
      "roll_inertia_kgm2", "yaw_inertia_kgm2", "aero", "chute", "thrust", "geometry", "brake", "gear"};
  return keys;
}

AircraftParams referenceAircraft() {
  return loadAircraftFile(std::string(LGSIM_SOURCE_DIR) + "/models/aircraft/fighter_chute.yaml");
}

}  // namespace lgsim
