#include "scenarios/run/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gear_dynamics/errors.hpp"

#include "models/physical_limit.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

namespace {
bool inBand(double slip) { return slip >= kSlipBandLow && slip <= kSlipBandHigh; }
}  // namespace

RunMetricsAccumulator::RunMetricsAccumulator(const Scenario& sc)
    : sc_(sc),
      h_(sc.brakes.controller.sample_time_s),
      taper_context_(sc.brakes.context()),
      // "Longer than 50 ms" counted in samples, so that rounding of the sample times cannot decide it.
      min_skid_samples_(std::lround(kDeepSkidMinDuration_s / sc.brakes.controller.sample_time_s)),
      steps_(sc) {}

void RunMetricsAccumulator::brakeApplied(double t_s) {
  // Everything measured from the brake application starts here; the switch recoveries follow the braking itself.
  t_brake_s_ = t_s;
  m_ = {};
  braking_ = in_band_ = load_samples_ = 0;
  load_sum_nose_ = load_sum_main_ = friction_ratio_sum_ = 0.0;
  v_brake_mps_.reset();
  stop_crossing_t_s_.reset();
  stop_crossing_x_m_.reset();
  skid_ = SlipExcursionTracker(kDeepSkidSlip, false);
  lock_ = SlipExcursionTracker(kLockedSlip, true);
  steps_.brakeApplied();
}

void RunMetricsAccumulator::followSwitches(const ControlSample& c) {
  if (previous_ && c.braking) {
    const PacejkaCoefficients& before = sc_.setup.runway.segmentAt(previous_->wheel_x_m, previous_->t_s).tire;
    const PacejkaCoefficients& after = sc_.setup.runway.segmentAt(c.wheel_x_m, c.t_s).tire;
    if (after.peakMu() < before.peakMu()) {
      switches_.push_back({c.t_s});
      open_switches_.push_back(switches_.size() - 1);
    }
  }
  // From the switch on, while braking: the start of the first stretch in band, lasting kSettleTime_s, after the
  // slip has left the band. A switch whose braking ends first is settled by the run's end (finish).
  std::erase_if(open_switches_, [&](std::size_t k) {
    SwitchRecovery& s = switches_[k];
    if (!c.braking) return true;
    if (!inBand(c.slip)) {
      s.left = true;
      s.settled_from_s = -1.0;
      return false;
    }
    if (s.settled_from_s < 0.0) s.settled_from_s = c.t_s;
    if (c.t_s - s.settled_from_s >= kSettleTime_s - 1e-9) {
      s.recovery_s = s.left ? s.settled_from_s - s.t_switch_s : 0.0;
      return true;
    }
    return false;
  });
}

void RunMetricsAccumulator::closeSkid(const std::optional<SlipExcursion>& skid) {
  if (!skid || skid->samples <= min_skid_samples_) return;
  ++m_.deep_skid_count;
  m_.deep_skid_longest_s = std::max(m_.deep_skid_longest_s, skid->samples * h_);
  steps_.countDeepSkid(*skid);
}

void RunMetricsAccumulator::closeLock(const std::optional<SlipExcursion>& lock) {
  if (!lock) return;
  m_.wheel_lock_longest_s = std::max(m_.wheel_lock_longest_s, static_cast<double>(lock->samples) * h_);
  steps_.countLock(*lock);
}

void RunMetricsAccumulator::sample(const ControlSample& c) {
  followSwitches(c);
  // Every sample so far counts from the brake application (brakeApplied restarts them); all do when it never came.
  steps_.sample(c, true);
  if (!v_brake_mps_) v_brake_mps_ = c.v_mps;
  // Spec 8: the stop is at v <= v_off. A run that goes on below v_off (end.speed_mps < off_speed_mps) is measured at
  // the v_off crossing, interpolated between the two controller samples around it (finish decides whether it does).
  const double v_stop = sc_.stopSpeed();
  if (previous_ && !stop_crossing_t_s_ && !(c.v_mps > v_stop)) {
    const ControlSample& a = *previous_;
    const double f = a.v_mps > c.v_mps ? (a.v_mps - v_stop) / (a.v_mps - c.v_mps) : 1.0;
    stop_crossing_t_s_ = a.t_s + f * (c.t_s - a.t_s);
    stop_crossing_x_m_ = a.x_m + f * (c.x_m - a.x_m);
  }
  previous_ = c;

  m_.nose_load_peak_N = std::max(m_.nose_load_peak_N, c.Fz_nose_N);
  m_.main_load_peak_N = std::max(m_.main_load_peak_N, c.Fz_main_N);
  load_sum_nose_ += c.Fz_nose_N;
  load_sum_main_ += c.Fz_main_N;
  ++load_samples_;
  closeSkid(skid_.add(c));
  closeLock(lock_.add(c));
  if (!c.braking) return;
  ++braking_;
  // mu used over the peak available under the wheel (D > 0 for every segment: PacejkaCoefficients::validate).
  friction_ratio_sum_ += c.mu / sc_.setup.runway.segmentAt(c.wheel_x_m, c.t_s).tire.peakMu();
  if (inBand(c.slip)) ++in_band_;
  if (c.slip >= kLockedSlip) m_.wheel_locked = true;
  m_.peak_slip = std::max(m_.peak_slip, c.slip);
  m_.slip_min = braking_ == 1 ? c.slip : std::min(m_.slip_min, c.slip);
  // The reference the controller was asked to hold at this speed (the low-speed taper, controller.hpp), from the
  // true ground speed: the metric judges the tracking, not the sensor.
  const double err = std::abs(slipReferenceAt(taper_context_, c.v_mps) - c.slip);
  m_.itae += (c.t_s - t_brake_s_) * err * h_;  // Eq. 28
  m_.iae += err * h_;
}

RunMetrics RunMetricsAccumulator::finish(const RunRecord& rec) {
  // S_ideal from the state at brake application.
  const double v_brake = v_brake_mps_.value_or(sc_.setup.initial.speed_mps);
  return finish(rec, physicalLimit(sc_.setup, sc_.stopSpeed(), v_brake, rec.x_brake_m, rec.t_brake_s));
}

RunMetrics RunMetricsAccumulator::finish(const RunRecord& rec, const PhysicalLimit& limit) {
  closeSkid(skid_.finish());
  closeLock(lock_.finish());
  RunMetrics m = m_;
  m.stopped = rec.end_reason == EndReason::EndSpeed;
  m.stop_time_s = rec.t_end_s - rec.t_brake_s;
  m.stop_distance_m = rec.x_end_m - rec.x_brake_m;
  m.speed_at_end_mps = rec.v_end_mps;
  if (m.stopped && sc_.stopSpeed() > rec.v_end_mps && stop_crossing_t_s_) {
    m.stop_time_s = *stop_crossing_t_s_ - rec.t_brake_s;
    m.stop_distance_m = *stop_crossing_x_m_ - rec.x_brake_m;
  }
  const auto n = static_cast<double>(std::max<long>(load_samples_, 1));
  m.nose_load_mean_N = load_sum_nose_ / n;
  m.main_load_mean_N = load_sum_main_ / n;
  m.braking_time_s = braking_ * h_;
  m.slip_in_band_fraction = braking_ > 0 ? static_cast<double>(in_band_) / braking_ : 0.0;
  if (braking_ > 0) m.friction_efficiency = friction_ratio_sum_ / static_cast<double>(braking_);
  const AircraftParams& ac = sc_.setup.aircraft;
  m.nose_load_transfer = m.nose_load_peak_N / (ac.weight_N() * ac.staticNoseShare());

  m.ideal_stop_distance_m = limit.stop_distance_m;
  m.ideal_stop_time_s = limit.stop_time_s;
  if (m.stopped && m.stop_distance_m > 0.0) m.braking_efficiency = limit.stop_distance_m / m.stop_distance_m;
  // A switch that never settled before the braking ended: the whole remaining time to the end.
  for (const SwitchRecovery& s : switches_)
    m.switch_recoveries_s.push_back(s.recovery_s >= 0.0 ? s.recovery_s : (s.left ? rec.t_end_s - s.t_switch_s : 0.0));
  if (!m.switch_recoveries_s.empty())
    m.switch_recovery_max_s = *std::max_element(m.switch_recoveries_s.begin(), m.switch_recoveries_s.end());
  m.friction_steps = steps_.report();
  return m;
}

ChannelMetricsAccumulator::ChannelMetricsAccumulator(const Scenario& sc, int channels)
    : channel_count_(std::max(channels, 0)) {
  from_channel1_.reserve(static_cast<std::size_t>(std::max(channel_count_ - 1, 0)));
  for (int i = 1; i < channel_count_; ++i) from_channel1_.emplace_back(sc);
}

void ChannelMetricsAccumulator::brakeApplied(double t_s) {
  for (RunMetricsAccumulator& a : from_channel1_) a.brakeApplied(t_s);
}

void ChannelMetricsAccumulator::channelSample(int channel, const ControlSample& c) {
  if (channel < 1 || channel >= channel_count_)
    throw SimulationError("a sample of brake channel " + std::to_string(channel) + " in a run with " +
                          std::to_string(channel_count_) + " channels counted");
  from_channel1_[static_cast<std::size_t>(channel - 1)].sample(c);
}

std::vector<RunMetrics> ChannelMetricsAccumulator::finish(const RunRecord& rec, const RunMetrics& channel0) {
  std::vector<RunMetrics> metrics;
  if (channel_count_ == 0) return metrics;
  metrics.push_back(channel0);
  const PhysicalLimit limit{channel0.ideal_stop_time_s, channel0.ideal_stop_distance_m};
  for (RunMetricsAccumulator& a : from_channel1_) metrics.push_back(a.finish(rec, limit));
  return metrics;
}

RunMetrics computeMetrics(const Scenario& sc, const RunRecord& rec) {
  RunMetricsAccumulator acc(sc);
  bool applied = false;
  for (const ControlSample& c : rec.control) {
    if (!applied && c.t_s >= rec.t_brake_s) {
      acc.brakeApplied(rec.t_brake_s);
      applied = true;
    }
    acc.sample(c);
  }
  return acc.finish(rec);
}

std::vector<double> switchRecoveryTimes(const Scenario& sc, const RunRecord& rec) {
  return computeMetrics(sc, rec).switch_recoveries_s;
}

}  // namespace lgsim
