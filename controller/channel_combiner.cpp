#include "controller/channel_combiner.hpp"

#include <algorithm>
#include <stdexcept>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

const std::vector<std::string>& channelModeNames() {
  static const std::vector<std::string> names = {"independent", "low_select", "yaw_limited"};
  return names;
}

const std::string& channelModeName(ChannelMode mode) { return channelModeNames().at(static_cast<std::size_t>(mode)); }

void ChannelCombinerParams::validate() const {
  requireInRange("yaw_limit_rate", "Pa_per_s", yaw_limit_rate_Pa_per_s, 0.0, 1e12, true);
}

ChannelCombiner::ChannelCombiner(ChannelCombinerParams params, double sample_time_s, int channels)
    : params_(params), sample_time_s_(sample_time_s), excess_Pa_(static_cast<std::size_t>(std::max(channels, 0)), 0.0) {
  params_.validate();
  if (!(sample_time_s_ > 0.0)) throw std::invalid_argument("ChannelCombiner: the sample time must be > 0");
  if (channels < 1) throw std::invalid_argument("ChannelCombiner: at least one channel");
}

void ChannelCombiner::reset() { std::fill(excess_Pa_.begin(), excess_Pa_.end(), 0.0); }

std::vector<double> ChannelCombiner::combine(const std::vector<double>& commands) {
  if (commands.size() != excess_Pa_.size())
    throw std::invalid_argument("ChannelCombiner: one command per channel expected");
  if (params_.mode == ChannelMode::Independent) return commands;
  const double lowest = *std::min_element(commands.begin(), commands.end());
  std::vector<double> applied(commands.size(), lowest);
  if (params_.mode == ChannelMode::LowSelect) return applied;
  const double step_Pa = params_.yaw_limit_rate_Pa_per_s * sample_time_s_;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    excess_Pa_[i] = std::min(commands[i] - lowest, excess_Pa_[i] + step_Pa);
    applied[i] = lowest + excess_Pa_[i];
  }
  return applied;
}

}  // namespace lgsim
