// The metrics of a landing run (spec section 8), computed from the controller samples as they arrive
// (RunMetricsAccumulator, a ControlSink: a run keeps no samples, issue "Reliability") or from a record that kept them.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "controller/controller.hpp"
#include "models/control_sink.hpp"
#include "models/physical_limit.hpp"
#include "models/run_record.hpp"
#include "scenarios/run/friction_steps.hpp"

namespace lgsim {

struct Scenario;

/// Slip band of the paper's criterion, inclusive (spec 8).
inline constexpr double kSlipBandLow = 0.08;
inline constexpr double kSlipBandHigh = 0.12;
/// A deep skid: slip above this for longer than kDeepSkidMinDuration_s (spec 8).
inline constexpr double kDeepSkidSlip = 0.3;
inline constexpr double kDeepSkidMinDuration_s = 0.050;
/// A locked wheel: slip at or above this at v > v_off (spec 8).
inline constexpr double kLockedSlip = 0.95;

struct RunMetrics {
  bool stopped = false;                 ///< reached the end speed before the time limit
  double stop_time_s = 0.0;             ///< from brake application to the end (or the limit)
  double stop_distance_m = 0.0;
  double speed_at_end_mps = 0.0;
  double slip_in_band_fraction = 0.0;   ///< share of braking samples with slip in [0.08, 0.12]
  int deep_skid_count = 0;
  double deep_skid_longest_s = 0.0;
  bool wheel_locked = false;
  double wheel_lock_longest_s = 0.0;    ///< longest stretch of braking samples at slip >= 0.95 [s]
  double peak_slip = 0.0;               ///< over braking samples
  double slip_min = 0.0;                ///< the lowest slip over braking samples (< 0: the wheel over-spins)
  std::optional<double> braking_efficiency;  ///< S_ideal / S; empty when not stopped
  /// Braking-friction efficiency (14 CFR 25.109(c)(2)): mean over braking samples of mu used / peak D under
  /// the braked wheel; empty without braking samples.
  std::optional<double> friction_efficiency;
  double ideal_stop_distance_m = 0.0;   ///< S_ideal
  double ideal_stop_time_s = 0.0;
  double itae = 0.0;                    ///< integral of t |lambda_ref - lambda| dt over braking samples [s^2]
  double iae = 0.0;                     ///< integral of |lambda_ref - lambda| dt [s]
  double nose_load_peak_N = 0.0;
  double nose_load_mean_N = 0.0;
  double main_load_peak_N = 0.0;        ///< per braked wheel
  double main_load_mean_N = 0.0;
  double nose_load_transfer = 0.0;      ///< peak Fzf / static Fzf
  double braking_time_s = 0.0;
  /// Recovery after a high-to-low friction switch: from the switch until the slip has stayed in
  /// [0.08, 0.12] for kSettleTime_s (0 if it never left); the largest over the run's switches. Empty when
  /// the run has no such switch while braking.
  std::optional<double> switch_recovery_max_s;
  std::vector<double> switch_recoveries_s;  ///< each switch's recovery, in the order met
  /// The causal bound at each high-to-low friction step and the avoidable/unavoidable counts (friction_steps.hpp).
  FrictionStepReport friction_steps;
};

/// How long the slip must stay in the band to count as recovered after a switch [s].
inline constexpr double kSettleTime_s = 0.100;

/// Computes the metrics from the samples as the model hands them on; finish() gives them once the run has ended.
/// What it holds does not grow with simulated time: sums and peaks, the sample before, the open stretches, the
/// friction switches and steps met (FrictionStepAccumulator), nothing per sample.
class RunMetricsAccumulator final : public ControlSink {
 public:
  /// `scenario` must outlive the accumulator.
  explicit RunMetricsAccumulator(const Scenario& scenario);
  void brakeApplied(double t_s) override;
  void sample(const ControlSample& c) override;
  /// Channel 0's metrics: the other channels' samples are not counted (ChannelMetricsAccumulator counts them).
  void channelSample(int, const ControlSample&) override {}
  /// Every metric, from the record's end (time, distance, speed, brake application); the physical limit is
  /// integrated from the speed at brake application. Call once, after the last sample.
  [[nodiscard]] RunMetrics finish(const RunRecord& record);
  /// finish with the physical limit already integrated for this run (`limit`: another accumulator's of the same run;
  /// it depends only on the aircraft's speed at brake application, which every brake channel shares).
  [[nodiscard]] RunMetrics finish(const RunRecord& record, const PhysicalLimit& limit);

 private:
  /// Recovery after one high-to-low switch (RunMetrics::switch_recovery_max_s).
  struct SwitchRecovery {
    double t_switch_s = 0.0;
    bool left = false;           ///< the slip has left the band since the switch
    double settled_from_s = -1;  ///< start of the present stretch in band (< 0: none)
    double recovery_s = -1;      ///< < 0 until known (the run's end decides one that never settled)
  };
  void followSwitches(const ControlSample& c);
  void closeSkid(const std::optional<SlipExcursion>& skid);
  void closeLock(const std::optional<SlipExcursion>& lock);

  const Scenario& sc_;
  double h_;
  ControllerContext taper_context_;  // slip_ref and its taper speed, for slipReferenceAt
  long min_skid_samples_;
  std::optional<ControlSample> previous_;
  std::vector<SwitchRecovery> switches_;
  std::vector<std::size_t> open_switches_;
  // From the brake application on (brakeApplied starts them afresh).
  double t_brake_s_ = 0.0;
  RunMetrics m_;
  long braking_ = 0, in_band_ = 0, load_samples_ = 0;
  double load_sum_nose_ = 0.0, load_sum_main_ = 0.0;
  double friction_ratio_sum_ = 0.0;  // sum of mu / D over braking samples
  std::optional<double> v_brake_mps_;
  std::optional<double> stop_crossing_t_s_, stop_crossing_x_m_;  // where the speed first fell to the stop speed
  SlipExcursionTracker skid_{kDeepSkidSlip, false}, lock_{kLockedSlip, true};
  FrictionStepAccumulator steps_;
};

/// A port with several channels (the 3D model's left and right main wheels, spec 12): each channel's own metrics,
/// counted as its samples arrive (a RunMetricsAccumulator for each channel from 1 on; the brake application holds
/// for all), so no channel's samples are kept. Channel 0's are the run's RunMetricsAccumulator's, which sits beside
/// this one on the same samples: counting them here too would do the same work twice.
class ChannelMetricsAccumulator final : public ControlSink {
 public:
  /// `scenario` must outlive the accumulator; `channels` 0 counts nothing (a one-channel run's metrics are the
  /// RunMetricsAccumulator's).
  ChannelMetricsAccumulator(const Scenario& scenario, int channels);
  void brakeApplied(double t_s) override;
  /// Channel 0's sample: counted by the run's RunMetricsAccumulator, not here.
  void sample(const ControlSample&) override {}
  /// Throws SimulationError for a channel it was not built for.
  void channelSample(int channel, const ControlSample& c) override;
  /// Each channel's metrics, in channel order: channel 0's are `channel0`, the run's RunMetricsAccumulator::finish
  /// (whose physical limit the other channels reuse); empty for `channels` 0. Call once, after the last sample.
  [[nodiscard]] std::vector<RunMetrics> finish(const RunRecord& record, const RunMetrics& channel0);

 private:
  int channel_count_;
  std::vector<RunMetricsAccumulator> from_channel1_;  ///< channels 1, 2, ...
};

/// Recovery times after each high-to-low friction switch met while braking, for a record that kept its samples.
[[nodiscard]] std::vector<double> switchRecoveryTimes(const Scenario& scenario, const RunRecord& record);

/// Every metric, for a record that kept its samples (RunRecord::control): the accumulator fed from it.
[[nodiscard]] RunMetrics computeMetrics(const Scenario& scenario, const RunRecord& record);

}  // namespace lgsim
