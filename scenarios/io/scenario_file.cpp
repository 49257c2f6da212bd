#include "scenarios/io/scenario_file.hpp"

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "models/ground_loads.hpp"
#include "models/landing_model.hpp"
#include "scenarios/io/aircraft_file.hpp"
#include "scenarios/io/controller_section.hpp"
#include "scenarios/io/input_file_path.hpp"
#include "scenarios/io/model_start_check.hpp"
#include "scenarios/io/strict_yaml.hpp"

namespace lgsim {

namespace {
/// The data can be checked up front: the quasi-static loads of Eqs. 2-3 stay >= 0 on both gears over the run's
/// speed range, unbraked and at the runway's highest peak friction, with and without the chute; and at each speed
/// the drag, the chute (when the scenario has one) and the runway's best braking beat the residual thrust.
void checkQuasiStaticLoads(const Scenario& sc, const YamlMap& top) {
  const LandingSetup& s = sc.setup;
  double mu_max = 0.0;
  for (const RunwaySegment& seg : s.runway.segments()) mu_max = std::max(mu_max, seg.tire.peakMu());
  const double v_lo = std::min(s.end.speed_mps, s.initial.speed_mps), v_hi = s.initial.speed_mps;
  for (int k = 0; k <= 40; ++k) {
    const double v = v_lo + (v_hi - v_lo) * k / 40.0;
    for (bool chute : {false, s.chute.enabled}) {
      for (double mu : {0.0, mu_max}) {
        const GearLoads loads = quasiStaticGearLoads(s.aircraft, airframeForces(s.aircraft, v, chute), mu);
        if (loads.main_per_wheel_N < 0.0 || loads.nose_N < 0.0) {
          std::ostringstream w;
          w << "aircraft '" << s.aircraft.name << "': at " << v << " m/s"
            << (chute ? " with the chute" : "") << " and mu = " << mu << " the quasi-static "
            << (loads.nose_N < 0.0 ? "nose" : "main") << "-gear load (Eqs. 2-3) is "
            << (loads.nose_N < 0.0 ? loads.nose_N : loads.main_per_wheel_N)
            << " N < 0: the aircraft would leave the ground or tip over; check geometry, mass, lift and thrust";
          throw top.error("aircraft", w.str());
        }
      }
    }
    // A run is checked up front only over [v_end, v0]: an aircraft whose residual thrust beats the drag, the chute
    // and the runway's best braking at some speed in it would speed up past v0 (where nothing was checked) or never
    // reach the stop speed.
    const AirframeForces f = airframeForces(s.aircraft, v, s.chute.enabled);
    const GearLoads loads = quasiStaticGearLoads(s.aircraft, f, mu_max);
    const double braking_N = mu_max * loads.main_per_wheel_N * s.aircraft.braked_wheels;
    if (!(braking_N + f.drag_N + f.chute_N > f.thrust_N)) {
      std::ostringstream w;
      w << "aircraft '" << s.aircraft.name << "': at " << v << " m/s the residual thrust (" << f.thrust_N
        << " N) is not below the drag, the chute and the runway's best braking (mu = " << mu_max << ": "
        << braking_N + f.drag_N + f.chute_N << " N): the aircraft cannot slow down; check thrust, mass and the runway";
      throw top.error("aircraft", w.str());
    }
  }
}

}  // namespace

namespace {

RunwaySegment readSegment(YamlMap& m, bool& by_time, bool first) {
  RunwaySegment seg;
  const bool has_m = m.has("from_m");
  const bool has_s = m.has("from_s");
  if (has_m == has_s) throw m.error("", "a segment starts at a distance (from_m) or a time (from_s): give exactly one");
  if (first) {
    by_time = has_s;
  } else if (has_s != by_time) {
    throw m.error(has_s ? "from_s" : "from_m", "all segments of a runway must start by distance, or all by time");
  }
  const std::string from_key = has_s ? "from_s" : "from_m";
  seg.from = m.number(from_key, 0.0, 1e6);
  if (m.has("condition")) {
    seg.condition = m.string("condition");
    if (seg.condition != "custom" && !findNamedCondition(seg.condition, seg.tire))
      throw m.error("condition", "'" + seg.condition + "' is not one of " + namedConditionList() + "|custom");
  } else {
    seg.condition = "custom";
  }
  if (seg.condition == "custom") {
    seg.tire.B = m.number("B", -1e9, 1e9);
    seg.tire.C = m.number("C", -1e9, 1e9);
    seg.tire.D = m.number("D", -1e9, 1e9);
    m.validate(seg.tire);
  }
  // Spec 12: a segment may cover one side of the centreline only (a split-mu runway is two lists).
  if (m.has("side"))
    seg.side = m.choice("side", "left", {"left", "right"}) == "left" ? RunwaySide::Left : RunwaySide::Right;
  m.finish();
  return seg;
}

/// The `sensors:` section (issue 4 item 5). `ideal: true` (the default) admits no other key.
SensorSettings readSensorSettings(YamlMap m) {
  SensorSettings s;
  s.ideal = m.boolean("ideal", true);
  // The brake pressure transducer (read by the ESO feed measured_pressure) is modelled with or without `ideal`.
  s.pressure_lag_s = m.quantity("pressure_lag_s", s.pressure_lag_s, 1.0);
  s.pressure_noise_Pa = m.quantity("pressure_noise_MPa", s.pressure_noise_Pa, 1e6);
  s.pressure_quantum_Pa = m.quantity("pressure_quantum_MPa", s.pressure_quantum_Pa, 1e6);
  if (s.ideal) {
    m.finish();  // any other key is unknown for ideal sensors
    m.validate(s);
    return s;
  }
  s.ground_speed = m.choice("ground_speed", "truth", {"truth", "nose_wheel"}) == "nose_wheel"
                       ? GroundSpeedSource::NoseWheel
                       : GroundSpeedSource::Truth;
  s.wheel_speed_quantum_radps = m.number("wheel_speed_quantum_radps", 0.0, 0.0, 100.0);
  s.wheel_speed_noise_radps = m.number("wheel_speed_noise_radps", 0.0, 0.0, 100.0);
  s.ground_speed_noise_mps = m.number("ground_speed_noise_mps", 0.0, 0.0, 100.0);
  s.latency_s = m.number("latency_s", 0.0, 0.0, 1.0);
  s.seed = static_cast<std::uint64_t>(m.integer("seed", 1, 0, 2147483647));
  m.finish();
  m.validate(s);
  return s;
}

/// The `runway:` section. Each side's segments (those that name it, and those that name no side) start at 0 and
/// increase, in file order. A runway whose sides differ (split-mu) needs a model with a left and a right main wheel.
Runway readRunway(YamlMap m, const std::string& model, double main_gear_track_m) {
  auto list = m.listOfMaps("segments");
  if (list.empty()) throw m.error("segments", "a runway needs at least one segment");
  std::vector<RunwaySegment> segs;
  bool by_time = false;
  for (std::size_t i = 0; i < list.size(); ++i) segs.push_back(readSegment(list[i], by_time, i == 0));
  const std::string key = by_time ? "from_s" : "from_m";
  // Side wording only where a segment names a side: an ordinary runway's messages speak of its one list.
  const bool any_side = std::any_of(segs.begin(), segs.end(), [](const RunwaySegment& s) { return s.side.has_value(); });
  for (RunwaySide side : {RunwaySide::Left, RunwaySide::Right}) {
    const std::string which = std::string("the ") + runwaySideName(side) + " side's ";
    const std::string first_message = (any_side ? which : std::string("the ")) + "first segment must start at 0";
    const std::string order_message = (any_side ? which : std::string()) + "segments must be in increasing order of their start";
    std::size_t previous = segs.size();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      if (!segs[i].covers(side)) continue;
      if (previous == segs.size() && segs[i].from != 0.0)
        throw list[i].error(key, first_message);
      if (previous != segs.size() && !(segs[i].from > segs[previous].from))
        throw list[i].error(key, order_message);
      previous = i;
    }
    if (previous == segs.size())
      throw m.error("segments", std::string("no segment covers the ") + runwaySideName(side) +
                                    " side (a segment without `side` covers both)");
  }
  // The pavement's edge matters only to a model that can leave the centreline (spec 12): the planar models roll on it.
  if (m.has("half_width_m") && model != "multibody3d")
    throw m.error("half_width_m", "only applies to model: multibody3d (the " + model +
                                      " model rolls on the centreline and never reaches the pavement's edge)");
  const double half_width_m = m.number("half_width_m", Runway::kDefaultHalfWidth_m, 0.0, 1000.0);
  // Both main wheels start on the pavement: the half width must exceed half the aircraft's main-gear track (the 3D
  // model's; the planar models roll on the centreline with their legs lumped).
  if (model == "multibody3d" && !(half_width_m > 0.5 * main_gear_track_m)) {
    std::ostringstream why;
    why << "must be > " << 0.5 * main_gear_track_m << " m, half the aircraft's main-gear track (" << main_gear_track_m
        << " m): a narrower runway puts the main wheels off the pavement at the start";
    throw m.error("half_width_m", why.str());
  }
  m.finish();
  Runway runway(std::move(segs), by_time, half_width_m);
  if (runway.isSplit() && model != "multibody3d") {
    // Locate the error at the first segment that names a side and starts where the sides first differ.
    const double from = runway.firstSplitFrom();
    std::size_t at = 0;
    for (std::size_t i = 0; i < runway.segments().size(); ++i)
      if (runway.segments()[i].side && runway.segments()[i].from == from) { at = i; break; }
    std::ostringstream w;
    w << "the left and right sides differ from " << from << (by_time ? " s" : " m") << " on: a split-mu runway needs "
      << "model: multibody3d (the " << model << " model has one lumped main wheel on the centreline)";
    throw list[at].error(list[at].has("side") ? "side" : "", w.str());
  }
  return runway;
}

}  // namespace

Scenario loadScenarioFile(const std::string& file, const std::vector<std::string>& overrides) {
  YAML::Node root = loadYamlFile(file);
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  // `--set aircraft.<path>=value` overrides a key of the aircraft file the scenario names; `--set aircraft=FILE`
  // still names another file.
  const std::string aircraft_prefix = "aircraft.";
  std::vector<std::string> aircraft_overrides;
  for (const auto& o : overrides) {
    if (o.rfind(aircraft_prefix, 0) == 0 && o.find('=') > aircraft_prefix.size())
      aircraft_overrides.push_back(o.substr(aircraft_prefix.size()));
    else
      source->overridden_paths.insert(applyOverride(root, o));
  }

  YamlMap top(root, source, "");
  Scenario sc;
  sc.file = file;
  // Recorded as each file is read (absolute: a checkpoint compares them from another working folder too).
  std::vector<std::string> files_read = {file};
  sc.name = top.string("name");
  // The name is the default output folder results/<name>: a plain file name, nothing that leaves results/.
  const bool plain = !sc.name.empty() && sc.name.size() <= 100 && sc.name != "." && sc.name != ".." &&
                     sc.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") ==
                         std::string::npos;
  if (!plain) throw top.error("name", "must be a plain file name of letters, digits, '_', '.' and '-' (it names results/<name>)");

  const std::string aircraft_rel = top.string("aircraft");
  std::filesystem::path ap(aircraft_rel);
  if (ap.is_relative()) ap = std::filesystem::path(file).parent_path() / ap;
  sc.aircraft_file = ap.lexically_normal().string();
  // The error_code overload: a path the system refuses (too long, say) is a missing file, not an exception.
  std::error_code aircraft_status;
  if (!std::filesystem::is_regular_file(sc.aircraft_file, aircraft_status))
    throw top.error("aircraft", "file '" + sc.aircraft_file + "' does not exist or is not a file");
  LandingSetup& setup = sc.setup;
  BrakeSystemSpec& brake_system = sc.brakes;
  setup.aircraft = loadAircraftFile(sc.aircraft_file, aircraft_overrides, aircraft_prefix);
  files_read.push_back(sc.aircraft_file);
  AircraftParams& aircraft = setup.aircraft;

  // The plant's aircraft where it differs from the file's (a robustness sample: fuel load, CG height). The
  // controllers hold no model of either (their design model is the nominal wheel and valve), so only the
  // plant and its physical limit S_ideal change.
  YamlMap ao = top.map("aircraft_overrides", true);
  aircraft.mass_kg = ao.number("mass_kg", aircraft.mass_kg, 1.0, 1e7);
  const double cg_offset_m = ao.number("cg_height_offset_m", 0.0, -1.0, 1.0);
  aircraft.geometry.cg_height_m += cg_offset_m;
  if (!(aircraft.geometry.cg_height_m > 0.0))
    throw ao.error("cg_height_offset_m", "moves the CG to or below the runway (the file's cg_height_m is " +
                                             std::to_string(aircraft.geometry.cg_height_m - cg_offset_m) + " m)");
  try {
    aircraft.validate();
  } catch (const FieldRangeError& e) {
    if (e.stem() == "mass") throw ao.errorFromField(e);
    // The aircraft file's tires carried the file's mass; a heavier one can press them flat (docs/model.md 2.4).
    if (e.stem() == "stiffness") throw ao.error("mass_kg", std::string("the aircraft file's tires cannot carry it: ") + e.what());
    throw ao.error("cg_height_offset_m", e.what());
  }
  ao.finish();

  sc.model = top.choice("model", "reduced", modelNames());

  YamlMap init = top.map("initial");
  setup.initial.speed_mps = init.number("speed_mps", 1.0, 200.0);
  const std::string start = init.choice("start", "ground", {"ground", "touchdown"});
  setup.initial.touchdown = (start == "touchdown");
  if (setup.initial.touchdown && sc.model != "multibody" && sc.model != "multibody3d")
    throw init.error("start", "the " + sc.model + " model starts on the ground; touchdown starts need model: multibody "
                              "or multibody3d");
  setup.initial.sink_rate_mps = init.number("sink_rate_mps", setup.initial.sink_rate_mps, 0.0, 6.0);
  setup.initial.pitch_deg = init.number("pitch_deg", setup.initial.pitch_deg, -5.0, 20.0);
  setup.initial.height_m = init.number("height_m", setup.initial.height_m, 0.0, 5.0);
  setup.initial.lift_fraction = init.number("lift_fraction", setup.initial.lift_fraction, 0.0, 1.5);
  if (setup.initial.touchdown) {
    // Nose up past the (conventional, conservative) tip-back angle the aircraft is close to sitting back: the tail
    // would strike, which the multibody models do not represent (a run that gets there fails,
    // models/run_scaffold.hpp TipBackAndLiftOffWatch).
    const double tip_back_deg = aircraft.geometry.tipBackPitchRad() * 180.0 / std::numbers::pi;
    if (setup.initial.pitch_deg > tip_back_deg) {
      std::ostringstream w;
      w << setup.initial.pitch_deg << " deg is past the aircraft's tip-back angle atan(a / hc) = " << tip_back_deg
        << " deg (geometry.main_gear_aft_m, cg_height_m, the conventional angle): the tail would strike, which the "
           "model does not represent";
      throw init.error("pitch_deg", w.str());
    }
    try {
      (void)touchdownLiftSlope(aircraft, setup.initial.speed_mps, setup.initial.pitch_deg * std::numbers::pi / 180.0,
                               setup.initial.lift_fraction);
    } catch (const std::invalid_argument& e) {
      throw init.error("lift_fraction", e.what());
    }
  } else {
    for (const char* k : {"sink_rate_mps", "pitch_deg", "height_m", "lift_fraction"})
      if (init.has(k)) throw init.error(k, "only applies to start: touchdown");
  }
  init.finish();

  setup.runway = readRunway(top.map("runway"), sc.model, setup.aircraft.geometry.main_gear_track_m);

  YamlMap brakes = top.map("brakes", true);
  const double pmax_MPa = aircraft.brake.pressure_max_Pa * 1e-6;
  setup.pilot_pressure_Pa = brakes.number("pilot_pressure_MPa", pmax_MPa, 0.0, pmax_MPa) * 1e6;
  // The pilot's application: a linear rise over this time from brake application (0: a step, spec 10).
  setup.pilot_rise_time_s = brakes.number("rise_time_s", 0.0, 0.0, 10.0);
  // A valve that differs from the aircraft file's (the plant only; the controllers keep the nominal one).
  brake_system.nominal_valve = aircraft.brake;
  aircraft.brake.delay_s = brakes.number("valve_delay_s", aircraft.brake.delay_s, 0.0, 0.1);
  aircraft.brake.lag_s = brakes.number("valve_lag_s", aircraft.brake.lag_s, 1e-4, 0.5);
  aircraft.brake.rate_limit_Pa_per_s =
      brakes.number("valve_rate_limit_MPa_per_s", aircraft.brake.rate_limit_Pa_per_s * 1e-6, 1.0, 1e5) * 1e6;
  // The lining's friction (heat, wear): the plant's Kb only; the controllers keep the file's as their model.
  aircraft.brake.torque_gain_Nm_per_Pa *= brakes.number("torque_gain_scale", 1.0, 0.5, 2.0);
  brakes.finish();

  YamlMap as = top.map("anti_skid", true);
  brake_system.anti_skid.off_speed_mps = as.number("off_speed_mps", 7.0, 0.0, 100.0);
  brake_system.anti_skid.spin_up_fraction = as.number("spin_up_fraction", brake_system.anti_skid.spin_up_fraction, 0.01, 1.0);
  brake_system.anti_skid.locked_wheel_protection = as.boolean("locked_wheel_protection", true);
  brake_system.anti_skid.locked_wheel_slip = as.number("locked_wheel_slip", brake_system.anti_skid.locked_wheel_slip, 0.0, 1.0);
  brake_system.anti_skid.locked_wheel_reapply_slip =
      as.number("locked_wheel_reapply_slip", brake_system.anti_skid.locked_wheel_reapply_slip, 0.0, 1.0);
  as.validate(brake_system.anti_skid);
  if (brake_system.anti_skid.off_speed_mps >= setup.initial.speed_mps)
    throw as.error("off_speed_mps", "the anti-skid's off speed must be below the initial speed (initial.speed_mps)");
  // Spec 12: how the left and right wheels' channels combine (controller/channel_combiner.hpp).
  const std::string channels = as.choice("channels", "independent", channelModeNames());
  brake_system.channels.mode = static_cast<ChannelMode>(
      std::find(channelModeNames().begin(), channelModeNames().end(), channels) - channelModeNames().begin());
  if (brake_system.channels.mode != ChannelMode::Independent && sc.model != "multibody3d")
    throw as.error("channels", "channels: " + channels + " needs model: multibody3d (the " + sc.model +
                                   " model brakes both main wheels through one lumped channel: it would do nothing)");
  if (as.has("yaw_limit_rate_MPa_per_s") && brake_system.channels.mode != ChannelMode::YawLimited)
    throw as.error("yaw_limit_rate_MPa_per_s", "only applies to channels: yaw_limited");
  brake_system.channels.yaw_limit_rate_Pa_per_s =
      as.quantity("yaw_limit_rate_MPa_per_s", brake_system.channels.yaw_limit_rate_Pa_per_s, 1e6);
  as.validate(brake_system.channels);
  as.finish();

  brake_system.sensors = readSensorSettings(top.map("sensors", true));

  const YamlMap controller_section = top.map("controller", true);
  brake_system.controller = readControllerSection(controller_section, brake_system.nominal_valve, files_read);
  if (const auto* cp = std::get_if<ConstantPressureParams>(&brake_system.controller.params);
      cp != nullptr && cp->sidesDiffer() && sc.model != "multibody3d") {
    // Name the side key that departs from the common command: left_MPa when it differs from it (or only it is
    // given), else right_MPa.
    const double common_Pa = cp->left_Pa && cp->right_Pa ? *cp->left_Pa : cp->pressure_Pa;
    const std::string key = cp->left_Pa && *cp->left_Pa != common_Pa   ? "left_MPa"
                            : cp->right_Pa && *cp->right_Pa != common_Pa ? "right_MPa"
                                                                         : "left_MPa";
    throw controller_section.error(key, "left and right commands that differ need model: multibody3d (the " + sc.model +
                                            " model brakes both main wheels through one lumped channel)");
  }
  brake_system.nominal_wheel = aircraft.mainWheel();

  YamlMap chute = top.map("chute", true);
  setup.chute.enabled = chute.boolean("enabled", true);
  setup.chute.deploy_time_s = chute.number("deploy_time_s", 0.0, 0.0, 1000.0);
  chute.finish();

  YamlMap end = top.map("end", true);
  setup.end.speed_mps = end.number("speed_mps", brake_system.anti_skid.off_speed_mps, 0.0, 200.0);
  setup.end.time_max_s = end.number("time_max_s", 120.0, 0.01, 3600.0);
  if (setup.end.speed_mps >= setup.initial.speed_mps)
    throw end.error("speed_mps", "the end speed must be below the initial speed (initial.speed_mps)");
  end.finish();

  YamlMap out = top.map("output", true);
  setup.output_sample_time_s = out.number("sample_time_s", 0.01, 1e-4, 10.0);
  out.finish();

  YamlMap red = top.map("reduced_model", true);
  setup.reduced.tire_relaxation = red.boolean("tire_relaxation", false);
  setup.reduced.integrator = red.choice("integrator", setup.reduced.integrator, reducedIntegratorNames());
  setup.reduced.rel_tolerance = red.number("rel_tolerance", setup.reduced.rel_tolerance, 1e-12, 1e-3);
  setup.reduced.abs_tolerance = red.number("abs_tolerance", setup.reduced.abs_tolerance, 1e-14, 1e-3);
  setup.reduced.budget.max_steps_per_sim_s =
      red.number("max_steps_per_sim_s", setup.reduced.budget.max_steps_per_sim_s, 0.0, 1e12);
  setup.reduced.budget.max_wall_s_per_sim_s =
      red.number("max_wall_s_per_sim_s", setup.reduced.budget.max_wall_s_per_sim_s, 0.0, 1e9);
  red.finish();

  YamlMap mb = top.map("multibody", true);
  setup.multibody.integrator = mb.choice("integrator", setup.multibody.integrator, multibodyIntegratorNames());
  setup.multibody.accuracy = mb.number("accuracy", setup.multibody.accuracy, 1e-10, 1e-1);
  setup.multibody.fixed_step_s = mb.number("fixed_step_s", setup.multibody.fixed_step_s, 0.0, 0.1);
  setup.multibody.tire_relaxation = mb.boolean("tire_relaxation", setup.multibody.tire_relaxation);
  setup.multibody.coupling = mb.choice("coupling", setup.multibody.coupling, {"multirate", "monolithic"});
  // The 3D model runs monolithic only (models/multibody3d/multibody3d_model.hpp): a file that asks it for the
  // multirate coupling is told so instead of being ignored.
  if (sc.model == "multibody3d" && mb.has("coupling") && setup.multibody.coupling == "multirate")
    throw mb.error("coupling", "model multibody3d runs monolithic only (Simbody restarted at every controller sample)");
  setup.multibody.macro_step_ticks = mb.integer("macro_step_ticks", setup.multibody.macro_step_ticks, 1, 100);
  setup.multibody.wheel_substeps = mb.integer("wheel_substeps", setup.multibody.wheel_substeps, 1, 100);
  setup.multibody.macro_load_change = mb.number("macro_load_change", setup.multibody.macro_load_change, 1e-6, 1e3);
  setup.multibody.macro_deep_slip = mb.number("macro_deep_slip", setup.multibody.macro_deep_slip, 0.0, 1e3);
  setup.multibody.budget.max_steps_per_sim_s =
      mb.number("max_steps_per_sim_s", setup.multibody.budget.max_steps_per_sim_s, 0.0, 1e12);
  setup.multibody.budget.max_wall_s_per_sim_s =
      mb.number("max_wall_s_per_sim_s", setup.multibody.budget.max_wall_s_per_sim_s, 0.0, 1e9);
  // Without relaxation the wheel's slip equation is stiff at low speed (rate ~ mu' Fz R^2 / (J v)), beyond the
  // sub-model's fixed RK4 step: that variant runs only monolithic.
  if (setup.multibody.coupling == "multirate" && !setup.multibody.tire_relaxation)
    throw mb.error("tire_relaxation", "multibody.tire_relaxation: false needs multibody.coupling: monolithic");
  mb.finish();

  // Spec 12: the nose wheel castering (default), or steered by the pilot law (gear_dynamics/pilot_steering.hpp).
  YamlMap ns = top.map("nose_steering", true);
  const bool pilot = ns.choice("mode", "caster", {"caster", "pilot"}) == "pilot";
  setup.nose_steering.mode = pilot ? NoseSteeringMode::Pilot : NoseSteeringMode::Caster;
  if (pilot && sc.model != "multibody3d")
    throw ns.error("mode", "mode: pilot needs model: multibody3d (the " + sc.model +
                               " model has no lateral motion to steer)");
  PilotSteeringParams& law = setup.nose_steering.pilot;
  constexpr double kDeg = std::numbers::pi / 180.0;
  const char* pilot_keys[] = {"lateral_gain_rad_per_m", "heading_gain", "yaw_rate_gain_s", "max_angle_deg",
                              "max_rate_degps"};
  if (!pilot)
    for (const char* k : pilot_keys)
      if (ns.has(k)) throw ns.error(k, "only applies to mode: pilot");
  law.lateral_gain_rad_per_m = ns.number("lateral_gain_rad_per_m", law.lateral_gain_rad_per_m, -1e9, 1e9);
  law.heading_gain = ns.number("heading_gain", law.heading_gain, -1e9, 1e9);
  law.yaw_rate_gain_s = ns.number("yaw_rate_gain_s", law.yaw_rate_gain_s, -1e9, 1e9);
  law.max_angle_rad = ns.quantity("max_angle_deg", law.max_angle_rad, kDeg);
  law.max_rate_radps = ns.quantity("max_rate_degps", law.max_rate_radps, kDeg);
  ns.validate(law);
  ns.finish();
  // An aircraft-file key written at the scenario's top level (`--set gear.main...`): say where it belongs. Keys the
  // scenario has too (name, chute) were read above and are the scenario's.
  for (const std::string& k : aircraftFileTopLevelKeys())
    if (top.has(k) && top.knownKeys().count(k) == 0)
      throw top.error(k, "unknown key of a scenario: it is a key of the aircraft file (set it there, or with "
                         "--set aircraft." + k + (k.find('_') == std::string::npos ? ".<key>" : "") + "=value)");
  top.finish();
  checkQuasiStaticLoads(sc, top);
  try {
    checkModelStart(sc);
  } catch (const InputError& e) {
    throw top.error("aircraft", e.what());
  }
  for (const std::string& f : files_read) addInputFile(sc.input_files, f);
  return sc;
}

}  // namespace lgsim
