#include "controller/channelled_brake_system.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace lgsim {

namespace {
double checkedPeriod(const std::vector<AntiSkidBrakeSystem>& channels) {
  if (channels.empty()) throw std::invalid_argument("ChannelledBrakeSystem: at least one channel");
  for (const AntiSkidBrakeSystem& c : channels)
    if (c.samplePeriod() != channels.front().samplePeriod())
      throw std::invalid_argument("ChannelledBrakeSystem: the channels must share one sample period");
  return channels.front().samplePeriod();
}

/// name_s -> name_<suffix>_s (a duration's unit stays last); a counter has no unit: name_<suffix>.
std::string durationName(const std::string& name, const std::string& suffix) {
  const std::string unit = "_s";
  if (name.size() > unit.size() && name.compare(name.size() - unit.size(), unit.size(), unit) == 0)
    return name.substr(0, name.size() - unit.size()) + "_" + suffix + unit;
  return name + "_" + suffix;
}
}  // namespace

ChannelledBrakeSystem::ChannelledBrakeSystem(std::vector<AntiSkidBrakeSystem> channels, ChannelCombinerParams combiner)
    : channels_(std::move(channels)),
      combiner_(combiner, checkedPeriod(channels_), static_cast<int>(channels_.size())) {}

void ChannelledBrakeSystem::reset(const PlantTruth&, double, bool) {
  throw std::logic_error("ChannelledBrakeSystem::reset: a port of several channels is reset with resetChannels");
}

double ChannelledBrakeSystem::sample(const PlantTruth&, double) {
  throw std::logic_error("ChannelledBrakeSystem::sample: a port of several channels is sampled with sampleChannels");
}

bool ChannelledBrakeSystem::isBraking(double ground_speed_mps) const {
  return std::any_of(channels_.begin(), channels_.end(),
                     [&](const AntiSkidBrakeSystem& c) { return c.isBraking(ground_speed_mps); });
}

bool ChannelledBrakeSystem::isArmed() const {
  return std::any_of(channels_.begin(), channels_.end(), [](const AntiSkidBrakeSystem& c) { return c.isArmed(); });
}

void ChannelledBrakeSystem::resetChannels(const std::vector<PlantTruth>& truths, double pilot_pressure_Pa,
                                          bool wheels_rolling) {
  if (truths.size() != channels_.size())
    throw std::invalid_argument("ChannelledBrakeSystem::resetChannels: one truth per channel expected");
  for (std::size_t i = 0; i < channels_.size(); ++i) channels_[i].reset(truths[i], pilot_pressure_Pa, wheels_rolling);
  combiner_.reset();
}

std::vector<double> ChannelledBrakeSystem::sampleChannels(const std::vector<PlantTruth>& truths,
                                                          double pilot_pressure_Pa) {
  if (truths.size() != channels_.size())
    throw std::invalid_argument("ChannelledBrakeSystem::sampleChannels: one truth per channel expected");
  std::vector<double> requested(channels_.size());
  for (std::size_t i = 0; i < channels_.size(); ++i) requested[i] = channels_[i].requestCommand(truths[i], pilot_pressure_Pa);
  std::vector<double> applied = combiner_.combine(requested);
  for (std::size_t i = 0; i < channels_.size(); ++i) (void)channels_[i].commitCommand(applied[i]);
  return applied;
}

std::vector<BrakePortCounter> ChannelledBrakeSystem::counters() const {
  std::vector<BrakePortCounter> total = channels_.front().counters();
  for (BrakePortCounter& c : total) c.count = 0;
  std::vector<BrakePortCounter> own;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const std::vector<BrakePortCounter> ci = channels_[i].counters();
    for (std::size_t k = 0; k < ci.size() && k < total.size(); ++k) {
      total[k].count += ci[k].count;
      own.push_back({ci[k].name + "_" + channelName(static_cast<int>(i)), ci[k].count});
    }
  }
  total.insert(total.end(), own.begin(), own.end());
  return total;
}

std::vector<BrakePortDuration> ChannelledBrakeSystem::durations() const {
  std::vector<BrakePortDuration> total = channels_.front().durations();
  for (BrakePortDuration& d : total) d.seconds = 0.0;
  std::vector<BrakePortDuration> own;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const std::vector<BrakePortDuration> di = channels_[i].durations();
    for (std::size_t k = 0; k < di.size() && k < total.size(); ++k) {
      total[k].seconds += di[k].seconds;
      own.push_back({durationName(di[k].name, channelName(static_cast<int>(i))), di[k].seconds});
    }
  }
  total.insert(total.end(), own.begin(), own.end());
  return total;
}

}  // namespace lgsim
