#include "scenarios/io/controller_section.hpp"

#include <filesystem>
#include <limits>

#include "scenarios/io/adrc_gains_file.hpp"

namespace lgsim {

namespace {

constexpr double kAny = std::numeric_limits<double>::max();

/// ADRC parameters: defaults (h0 = h, spec 10), then the gains file if one is named (relative to the
/// scenario file), then the section's own keys (so that `--set controller.k1=...` wins over the file).
AdrcParams readAdrcSection(YamlMap& m, double sample_time_s, std::vector<std::string>& files_read) {
  AdrcParams p;
  p.h0_s = sample_time_s;
  if (m.has("gains_file")) {
    std::filesystem::path gp(m.string("gains_file"));
    if (gp.is_relative()) gp = std::filesystem::path(m.file()).parent_path() / gp;
    const std::string gains = gp.lexically_normal().string();
    std::error_code gains_status;  // a path the system refuses is a missing file, not an exception
    if (!std::filesystem::exists(gains, gains_status)) throw m.error("gains_file", "file '" + gains + "' does not exist");
    p = loadAdrcGainsFile(gains, p);
    files_read.push_back(gains);
  }
  return readAdrcParams(m, p);
}

EsoFeed readEsoFeed(YamlMap& m) {
  const std::string f = m.choice("eso_feed", "valve_model", {"valve_model", "saturated_rate", "measured_pressure"});
  return f == "valve_model" ? EsoFeed::ValveModel : f == "measured_pressure" ? EsoFeed::MeasuredPressure : EsoFeed::SaturatedRate;
}

ControllerParams readTypeKeys(YamlMap& m, const std::string& type, const ControllerConfig& shared,
                              const BrakeActuatorParams& valve, std::vector<std::string>& files_read) {
  if (type == "none") return PilotPressureParams{};
  if (type == "constant_pressure") {
    // One command, or one per main wheel (spec 12; only a model with a left and a right wheel applies them apart).
    const double pmax_MPa = valve.pressure_max_Pa * 1e-6;
    ConstantPressureParams p;
    // pressure_MPa is the default of a side not given: required unless both sides are, and refused then (it would
    // command nothing).
    if (const auto left = m.optionalNumber("left_MPa", 0.0, pmax_MPa)) p.left_Pa = *left * 1e6;
    if (const auto right = m.optionalNumber("right_MPa", 0.0, pmax_MPa)) p.right_Pa = *right * 1e6;
    if (p.left_Pa && p.right_Pa) {
      if (m.has("pressure_MPa"))
        throw m.error("pressure_MPa", "does nothing when both left_MPa and right_MPa are given: drop it");
      p.pressure_Pa = *p.left_Pa;  // the lumped channel's command when the sides agree (pressureFor)
    } else {
      p.pressure_Pa = m.number("pressure_MPa", 0.0, pmax_MPa) * 1e6;
    }
    return p;
  }
  if (type == "bang_bang") {
    BangBangParams p;
    p.release_slip = m.number("release_slip", shared.slip_ref + 0.03, -kAny, kAny);
    p.reapply_slip = m.number("reapply_slip", shared.slip_ref - 0.03, -kAny, kAny);
    return p;
  }
  if (type == "oracle") {
    OracleParams p;
    p.loop_time_constant_s = m.number("loop_time_constant_s", p.loop_time_constant_s, -kAny, kAny);
    p.slip_margin = m.number("slip_margin", p.slip_margin, -kAny, kAny);
    p.slip_target = m.number("slip_target", p.slip_target, -kAny, kAny);
    if (p.slip_target != 0.0 && p.slip_margin != 0.0)
      throw m.error("slip_margin", "cannot be used with slip_target (which replaces lambda* - slip_margin): set one");
    return p;
  }
  if (type == "adrc") return readAdrcSection(m, shared.sample_time_s, files_read);
  if (type == "ladrc") {
    LadrcParams p;
    p.observer_bandwidth_radps = m.number("observer_bandwidth_radps", p.observer_bandwidth_radps, -kAny, kAny);
    p.controller_bandwidth_radps = m.number("controller_bandwidth_radps", p.controller_bandwidth_radps, -kAny, kAny);
    p.b0_scheduled = m.choice("b0_mode", "scheduled", {"scheduled", "constant"}) == "scheduled";
    p.b0_speed_mps = m.number("b0_speed_mps", p.b0_speed_mps, -kAny, kAny);
    p.eso_feed = readEsoFeed(m);
    return p;
  }
  if (type == "pbm") {
    PbmParams p;
    p.kp_Pa_per_mps = m.number("kp_Pa_per_mps", p.kp_Pa_per_mps, -kAny, kAny);
    p.kd_Pa_s_per_mps = m.number("kd_Pa_s_per_mps", p.kd_Pa_s_per_mps, -kAny, kAny);
    p.bias_drop_Pa_per_m = m.number("bias_drop_Pa_per_m", p.bias_drop_Pa_per_m, -kAny, kAny);
    p.bias_creep_Pa_s = m.number("bias_creep_Pa_s", p.bias_creep_Pa_s, -kAny, kAny);
    p.initial_bias_fraction = m.number("initial_bias_fraction", p.initial_bias_fraction, -kAny, kAny);
    return p;
  }
  if (type == "adrc_torque") {
    AdrcTorqueParams p;
    p.h0_s = shared.sample_time_s;  // spec 10: h0 = h
    readAdrcShapeKeys(m, p.r0, p.h0_s, p.delta, p.alpha1, p.alpha2);
    p.beta01 = m.number("beta01", p.beta01, -kAny, kAny);
    p.beta02 = m.number("beta02", p.beta02, -kAny, kAny);
    p.k1 = m.number("k1", p.k1, -kAny, kAny);
    p.k2 = m.number("k2", p.k2, -kAny, kAny);
    p.eso_feed = readEsoFeed(m);
    p.release_innovation_radps = m.number("release_innovation_radps", p.release_innovation_radps, -kAny, kAny);
    p.release_innovation_slip = m.number("release_innovation_slip", p.release_innovation_slip, -kAny, kAny);
    return p;
  }
  if (type == "pid") {
    PidParams p;
    p.kp_Pa = m.number("kp_Pa", p.kp_Pa, -kAny, kAny);
    p.ki_Pa_per_s = m.number("ki_Pa_per_s", p.ki_Pa_per_s, -kAny, kAny);
    p.kd_Pa_s = m.number("kd_Pa_s", p.kd_Pa_s, -kAny, kAny);
    return p;
  }
  throw m.error("type", "unknown controller type '" + type + "'");
}

}  // namespace

ControllerConfig readControllerSection(YamlMap m, const BrakeActuatorParams& valve, std::vector<std::string>& files_read) {
  ControllerConfig c;
  const std::string type = m.choice("type", "oracle", controllerTypes());
  c.sample_time_s = m.number("sample_time_s", 0.001, 1e-5, 0.1);
  c.slip_ref = m.number("slip_ref", 0.10, 0.0, 1.0);
  if (!(c.slip_ref > 0.0 && c.slip_ref < 1.0)) throw m.error("slip_ref", "must be in (0, 1)");
  c.slip_ref_taper_speed_mps = m.number("slip_ref_taper_speed_mps", 0.0, 0.0, 100.0);
  c.wheel_radius_m = m.number("wheel_radius_m", 0.0, 0.0, 10.0);
  if (c.wheel_radius_m != 0.0 && !(c.wheel_radius_m >= 0.05)) throw m.error("wheel_radius_m", "must be 0 (the aircraft's) or at least 0.05 m");
  c.params = readTypeKeys(m, type, c, valve, files_read);
  m.finish();
  // The type's own ranges (each Params::validate names its field; the key has the same stem).
  std::visit([&](const auto& p) { m.validate(p); }, c.params);
  return c;
}

}  // namespace lgsim
