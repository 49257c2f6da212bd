// The brake port of a model that brakes its main wheels apart (the 3D model, spec 12): one anti-skid channel per
// braked wheel (its own controller, sensor model and anti-skid logic, fed its own wheel's truth) and the combiner
// that turns the channels' commands into the pressures sent to the valves (controller/channel_combiner.hpp).
// Built by assembleChannelledBrakeSystem (controller/brake_system.hpp), like the one-channel system.
#pragma once

#include <vector>

#include "controller/anti_skid.hpp"
#include "controller/channel_combiner.hpp"

namespace lgsim {

class ChannelledBrakeSystem final : public BrakePort {
 public:
  /// `channels[i]` serves channel i (kLeftChannel, kRightChannel, ...); all share one sample period.
  ChannelledBrakeSystem(std::vector<AntiSkidBrakeSystem> channels, ChannelCombinerParams combiner);

  [[nodiscard]] double samplePeriod() const override { return channels_.front().samplePeriod(); }
  /// A one-channel call on a port of several channels is a programming error: throws std::logic_error.
  void reset(const PlantTruth& truth, double pilot_pressure_Pa, bool wheels_rolling) override;
  /// Throws std::logic_error, like reset().
  [[nodiscard]] double sample(const PlantTruth& truth, double pilot_pressure_Pa) override;
  /// Any channel braking: the samples at which some wheel is under anti-skid control.
  [[nodiscard]] bool isBraking(double ground_speed_mps) const override;
  /// Any channel armed (brake application; with touchdown protection each wheel is armed at its own spin-up).
  [[nodiscard]] bool isArmed() const override;
  [[nodiscard]] int channelCount() const override { return static_cast<int>(channels_.size()); }
  /// truths[i] is channel i's wheel; one truth per channel, else std::invalid_argument.
  void resetChannels(const std::vector<PlantTruth>& truths, double pilot_pressure_Pa, bool wheels_rolling) override;
  /// Each channel's anti-skid command, then the combiner; each controller is told what its wheel got.
  [[nodiscard]] std::vector<double> sampleChannels(const std::vector<PlantTruth>& truths,
                                                   double pilot_pressure_Pa) override;
  /// Each counter of the channels summed under its own name, then each channel's own under name_<channel>
  /// (`protection_activations`, `protection_activations_left`, `protection_activations_right`).
  [[nodiscard]] std::vector<BrakePortCounter> counters() const override;
  /// The durations likewise, the channel's name before the unit (`protection_released_s`,
  /// `protection_released_left_s`, `protection_released_right_s`).
  [[nodiscard]] std::vector<BrakePortDuration> durations() const override;

  [[nodiscard]] const AntiSkidBrakeSystem& channel(int i) const { return channels_.at(static_cast<std::size_t>(i)); }
  [[nodiscard]] const ChannelCombinerParams& combinerParams() const { return combiner_.params(); }

 private:
  std::vector<AntiSkidBrakeSystem> channels_;
  ChannelCombiner combiner_;
};

}  // namespace lgsim
