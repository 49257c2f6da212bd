// Where a model's controller samples go as it runs (issue "Reliability": memory flat in simulated time). The
// metrics of spec 8 are computed from them as they arrive (scenarios/run/metrics.hpp, RunMetricsAccumulator), so a
// run keeps none; a consumer that needs the whole history asks for it (ControlSamplesInMemory).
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
  /// One controller sample, in time order, final (the model does not change it afterwards).
  virtual void sample(const ControlSample& sample) = 0;
};

/// Keeps every sample (tests and studies that read the whole history; LandingModel::run without a ControlSink
/// puts them in RunRecord::control).
class ControlSamplesInMemory final : public ControlSink {
 public:
  explicit ControlSamplesInMemory(std::vector<ControlSample>& samples) : samples_(samples) {}
  void brakeApplied(double) override {}
  void sample(const ControlSample& c) override { samples_.push_back(c); }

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

 private:
  ControlSink& first_;
  ControlSink& second_;
};

}  // namespace lgsim
