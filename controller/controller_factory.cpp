#include "controller/controller_factory.hpp"

#include "controller/basic_controllers.hpp"

namespace lgsim {

const std::vector<std::string>& controllerTypes() {
  static const std::vector<std::string> types = {"none", "constant_pressure", "bang_bang", "oracle"};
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
  } else {
    throw m.error("type", "unknown controller type '" + spec.type + "'");
  }
  m.finish();
  return c;
}

}  // namespace lgsim
