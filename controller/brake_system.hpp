// The one assembler of the anti-skid brake system: the controller, its sensors, the anti-skid logic and the
// controller's design model (nominal wheel and valve). Every command that brakes a model (run, compare, tune,
// and what follows) builds its brake system here, so what is tuned is what runs.
#pragma once

#include <memory>

#include "controller/anti_skid.hpp"
#include "controller/channel_combiner.hpp"
#include "controller/channelled_brake_system.hpp"
#include "controller/controller_config.hpp"
#include "controller/sensors.hpp"

namespace lgsim {

struct BrakeSystemSpec {
  ControllerConfig controller;
  AntiSkidSettings anti_skid;
  SensorSettings sensors;             ///< the anti-skid's measurement model (ideal by default)
  WheelParams nominal_wheel;          ///< the braked wheel as the designer knows it (r, Jw, Bw)
  BrakeActuatorParams nominal_valve;  ///< the valve as the designer knows it (the plant's may differ)
  /// How the channels of a port that brakes wheels apart combine (scenario keys `anti_skid.channels`,
  /// `anti_skid.yaw_limit_rate_MPa_per_s`); the one-channel system of the planar models has nothing to combine.
  ChannelCombinerParams channels;

  /// The context the controller is built with: h and lambda_ref of the controller, the nominal wheel and valve.
  [[nodiscard]] ControllerContext context() const;
};

/// Builds the controller (validating its parameters) and the brake system around it.
[[nodiscard]] std::unique_ptr<Controller> makeController(const ControllerConfig& config, const ControllerContext& ctx);
/// `channel`: the braked wheel it serves (ControllerContext::channel); kLumpedChannel for the planar models.
[[nodiscard]] AntiSkidBrakeSystem assembleBrakeSystem(const BrakeSystemSpec& spec, int channel = kLumpedChannel);
/// The brake system of a model that brakes `channels` wheels apart (spec 12: 2, kLeftChannel and kRightChannel): one
/// assembleBrakeSystem per channel, channel i with its own controller, anti-skid logic and sensor model (its noise
/// seeded with sensors.seed + i, so that the wheels' noises are independent and channel 0 is the one-channel
/// system's), and spec.channels' combiner.
[[nodiscard]] ChannelledBrakeSystem assembleChannelledBrakeSystem(const BrakeSystemSpec& spec, int channels);

}  // namespace lgsim
