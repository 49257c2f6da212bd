#include "controller/controller_factory.hpp"

#include "controller/adrc.hpp"
#include "controller/adrc_gains_file.hpp"
#include "controller/basic_controllers.hpp"
#include "controller/linear_adrc.hpp"
#include "controller/pbm.hpp"
#include "controller/pid.hpp"

#include <filesystem>

namespace lgsim {

const std::vector<std::string>& controllerTypes() {
  static const std::vector<std::string> types = {"none", "constant_pressure", "bang_bang", "oracle", "adrc", "ladrc", "pbm", "pid"};
  return types;
}

ControllerSpec readControllerSpec(YamlMap section) {
  ControllerSpec spec;
  spec.type = section.choice("type", "oracle", controllerTypes());
  spec.sample_time_s = section.number("sample_time_s", 0.001, 1e-5, 0.1);
  spec.slip_ref = section.number("slip_ref", 0.10, 0.0, 1.0);
  if (!(spec.slip_ref > 0.0 && spec.slip_ref < 1.0)) throw section.error("slip_ref", "must be in (0, 1)");
  spec.section = section.node();
  spec.source = section.source();
  spec.path = section.path();
  return spec;
}

namespace {
template <class Params>
Params checked(Params p, const YamlMap& m) {
  try {
    p.validate();
  } catch (const FieldRangeError& e) {
    throw m.errorFromField(e);
  }
  return p;
}
/// ADRC parameters: defaults (h0 = h, spec 10), then the gains file if one is named (relative to the
/// scenario file), then the section's own keys (so that `--set controller.k1=...` wins over the file).
AdrcParams readAdrcSection(YamlMap& m, const ControllerContext& ctx) {
  AdrcParams p;
  p.h0_s = ctx.sample_time_s;
  if (m.has("gains_file")) {
    std::filesystem::path gp(m.string("gains_file"));
    if (gp.is_relative()) gp = std::filesystem::path(m.file()).parent_path() / gp;
    const std::string gains = gp.lexically_normal().string();
    if (!std::filesystem::exists(gains)) throw m.error("gains_file", "file '" + gains + "' does not exist");
    p = loadAdrcGainsFile(gains, p);
  }
  return checked(readAdrcParams(m, p), m);
}

}  // namespace

std::unique_ptr<Controller> makeController(const ControllerSpec& spec, const ControllerContext& ctx) {
  YamlMap m(spec.section ? spec.section : YAML::Node(YAML::NodeType::Map), spec.source, spec.path);
  m.accept("type");
  m.accept("sample_time_s");
  m.accept("slip_ref");
  std::unique_ptr<Controller> c;
  if (spec.type == "none") {
    c = std::make_unique<PilotPressureController>();
  } else if (spec.type == "constant_pressure") {
    const double p_MPa = m.number("pressure_MPa", 0.0, ctx.brake.pressure_max_Pa * 1e-6);
    c = std::make_unique<ConstantPressureController>(p_MPa * 1e6);
  } else if (spec.type == "bang_bang") {
    BangBangParams p;
    p.release_slip = m.number("release_slip", spec.slip_ref + 0.03, -1e9, 1e9);
    p.reapply_slip = m.number("reapply_slip", spec.slip_ref - 0.03, -1e9, 1e9);
    c = std::make_unique<BangBangController>(checked(p, m));
  } else if (spec.type == "oracle") {
    OracleParams p;
    p.loop_time_constant_s = m.number("loop_time_constant_s", p.loop_time_constant_s, -1e9, 1e9);
    p.slip_margin = m.number("slip_margin", p.slip_margin, -1e9, 1e9);
    c = std::make_unique<OracleController>(checked(p, m), ctx);
  } else if (spec.type == "adrc") {
    c = std::make_unique<AdrcController>(readAdrcSection(m, ctx), ctx);
  } else if (spec.type == "ladrc") {
    LadrcParams p;
    constexpr double kAny = 1e300;
    p.observer_bandwidth_radps = m.number("observer_bandwidth_radps", p.observer_bandwidth_radps, -kAny, kAny);
    p.controller_bandwidth_radps = m.number("controller_bandwidth_radps", p.controller_bandwidth_radps, -kAny, kAny);
    p.b0_scheduled = m.choice("b0_mode", "scheduled", {"scheduled", "constant"}) == "scheduled";
    p.b0_speed_mps = m.number("b0_speed_mps", p.b0_speed_mps, -kAny, kAny);
    p.eso_feed = m.choice("eso_feed", "valve_model", {"valve_model", "saturated_rate"}) == "valve_model"
                     ? EsoFeed::ValveModel
                     : EsoFeed::SaturatedRate;
    c = std::make_unique<LinearAdrcController>(checked(p, m), ctx);
  } else if (spec.type == "pbm") {
    PbmParams p;
    constexpr double kAny = 1e300;
    p.kp_Pa_per_mps = m.number("kp_Pa_per_mps", p.kp_Pa_per_mps, -kAny, kAny);
    p.kd_Pa_s_per_mps = m.number("kd_Pa_s_per_mps", p.kd_Pa_s_per_mps, -kAny, kAny);
    p.bias_drop_Pa_per_m = m.number("bias_drop_Pa_per_m", p.bias_drop_Pa_per_m, -kAny, kAny);
    p.bias_creep_Pa_s = m.number("bias_creep_Pa_s", p.bias_creep_Pa_s, -kAny, kAny);
    p.initial_bias_fraction = m.number("initial_bias_fraction", p.initial_bias_fraction, -kAny, kAny);
    c = std::make_unique<PbmController>(checked(p, m), ctx);
  } else if (spec.type == "pid") {
    PidParams p;
    constexpr double kAny = 1e300;
    p.kp_Pa = m.number("kp_Pa", p.kp_Pa, -kAny, kAny);
    p.ki_Pa_per_s = m.number("ki_Pa_per_s", p.ki_Pa_per_s, -kAny, kAny);
    p.kd_Pa_s = m.number("kd_Pa_s", p.kd_Pa_s, -kAny, kAny);
    c = std::make_unique<PidController>(checked(p, m), ctx);
  } else {
    throw m.error("type", "unknown controller type '" + spec.type + "'");
  }
  m.finish();
  return c;
}

}  // namespace lgsim
