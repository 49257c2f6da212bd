// Where a model's controller samples go as it runs (issue "Reliability": memory flat in simulated time). The
// metrics of spec 8 are computed from them as they arrive (scenarios/run/metrics.hpp, RunMetricsAccumulator), so a
// run keeps none, of any channel; a consumer that needs the whole history asks for it (ControlSamplesInMemory).
#pragma once

#include <vector>

#include "models/run_record.hpp"

namespace lgsim {

class ControlSink {
 public:
  virtual ~ControlSink() = default;
  /// The brake is applied at the sample that follows, at t_s (RunRecord::t_brake_s): the first sample at which
  /// the brake port is armed. Not called when it never is (then every sample counts from t = 0).
  virtual void brakeApplied(double t_s) = 0;
  /// One controller sample, in time order, final (the model does not change it afterwards): channel 0's (the planar
  /// models' one channel; the 3D model's left wheel).
  virtual void sample(const ControlSample& sample) = 0;
  /// A port with several channels (the 3D model, spec 12): channel `channel` >= 1's sample at the time of the
  /// channel-0 sample just handed to sample(), final too; the brake application before it holds for every channel.
  /// The planar models never call it. Pure, so that no sink that hands samples on forgets a channel.
  virtual void channelSample(int channel, const ControlSample& sample) = 0;
};

/// Keeps every sample of channel 0 (tests and studies that read the whole history; LandingModel::run without a
/// ControlSink puts them in RunRecord::control); the other channels' are not kept.
class ControlSamplesInMemory final : public ControlSink {
 public:
  explicit ControlSamplesInMemory(std::vector<ControlSample>& samples) : samples_(samples) {}
  void brakeApplied(double) override {}
  void sample(const ControlSample& c) override { samples_.push_back(c); }
  void channelSample(int, const ControlSample&) override {}

 private:
  std::vector<ControlSample>& samples_;
};

/// Hands each sample to two sinks, `first` before `second`.
class ControlSinkPair final : public ControlSink {
 public:
  ControlSinkPair(ControlSink& first, ControlSink& second) : first_(first), second_(second) {}
  void brakeApplied(double t_s) override {
    first_.brakeApplied(t_s);
    second_.brakeApplied(t_s);
  }
  void sample(const ControlSample& c) override {
    first_.sample(c);
    second_.sample(c);
  }
  void channelSample(int channel, const ControlSample& c) override {
    first_.channelSample(channel, c);
    second_.channelSample(channel, c);
  }

 private:
  ControlSink& first_;
  ControlSink& second_;
};

}  // namespace lgsim
