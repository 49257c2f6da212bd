#include "controller/brake_system.hpp"

#include <stdexcept>
#include <type_traits>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

const std::vector<std::string>& controllerTypes() {
  static const std::vector<std::string> types = {"none", "constant_pressure", "bang_bang", "oracle",
                                                 "adrc", "ladrc",             "pbm",       "pid",
                                                 "adrc_torque"};
  return types;
}

void ControllerConfig::validate() const {
  requireInRange("sample_time", "s", sample_time_s, 1e-5, 0.1);
  requireInRange("slip_ref", "", slip_ref, 0.0, 1.0, true, true);
  requireInRange("slip_ref_taper_speed", "mps", slip_ref_taper_speed_mps, 0.0, 100.0);
  if (wheel_radius_m != 0.0) requireInRange("wheel_radius", "m", wheel_radius_m, 0.05, 10.0);  // 0: the aircraft's
  std::visit([](const auto& p) { p.validate(); }, params);
}

ControllerContext BrakeSystemSpec::context() const {
  ControllerContext ctx;
  ctx.sample_time_s = controller.sample_time_s;
  ctx.slip_ref = controller.slip_ref;
  ctx.slip_ref_taper_speed_mps = controller.slip_ref_taper_speed_mps;
  ctx.wheel_radius_m = controller.wheel_radius_m > 0.0 ? controller.wheel_radius_m : nominal_wheel.rolling_radius_m;
  ctx.wheel_inertia_kgm2 = nominal_wheel.spin_inertia_kgm2;
  ctx.wheel_bearing_damping_Nms = nominal_wheel.bearing_damping_Nms;
  ctx.brake = nominal_valve;  // controllers are designed for the nominal valve, not the plant's variation
  return ctx;
}

std::unique_ptr<Controller> makeController(const ControllerConfig& config, const ControllerContext& ctx) {
  config.validate();
  return std::visit(
      [&](const auto& p) -> std::unique_ptr<Controller> {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, PilotPressureParams>) return std::make_unique<PilotPressureController>();
        if constexpr (std::is_same_v<P, ConstantPressureParams>) return std::make_unique<ConstantPressureController>(p, ctx.channel);
        if constexpr (std::is_same_v<P, BangBangParams>) return std::make_unique<BangBangController>(p);
        if constexpr (std::is_same_v<P, OracleParams>) return std::make_unique<OracleController>(p, ctx);
        if constexpr (std::is_same_v<P, AdrcParams>) return std::make_unique<AdrcController>(p, ctx);
        if constexpr (std::is_same_v<P, LadrcParams>) return std::make_unique<LinearAdrcController>(p, ctx);
        if constexpr (std::is_same_v<P, PbmParams>) return std::make_unique<PbmController>(p, ctx);
        if constexpr (std::is_same_v<P, PidParams>) return std::make_unique<PidController>(p, ctx);
        if constexpr (std::is_same_v<P, AdrcTorqueParams>) return std::make_unique<AdrcTorqueController>(p, ctx);
      },
      config.params);
}

AntiSkidBrakeSystem assembleBrakeSystem(const BrakeSystemSpec& spec, int channel) {
  ControllerContext ctx = spec.context();
  ctx.channel = channel;
  return AntiSkidBrakeSystem(makeController(spec.controller, ctx), spec.anti_skid, ctx, spec.sensors);
}

ChannelledBrakeSystem assembleChannelledBrakeSystem(const BrakeSystemSpec& spec, int channels) {
  if (channels < 1) throw std::invalid_argument("assembleChannelledBrakeSystem: at least one channel");
  std::vector<AntiSkidBrakeSystem> systems;
  systems.reserve(static_cast<std::size_t>(channels));
  for (int i = 0; i < channels; ++i) {
    BrakeSystemSpec own = spec;
    own.sensors.seed = spec.sensors.seed + static_cast<std::uint64_t>(i);
    systems.push_back(assembleBrakeSystem(own, i));
  }
  return ChannelledBrakeSystem(std::move(systems), spec.channels);
}

}  // namespace lgsim
