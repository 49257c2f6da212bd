#include "scenarios/run/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "models/physical_limit.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

std::vector<double> switchRecoveryTimes(const Scenario& sc, const RunRecord& rec) {
  std::vector<double> out;
  const auto& c = rec.control;
  auto inBand = [](double slip) { return slip >= kSlipBandLow && slip <= kSlipBandHigh; };
  for (std::size_t i = 1; i < c.size(); ++i) {
    if (!c[i].braking) continue;
    const PacejkaCoefficients& before = sc.setup.runway.segmentAt(c[i - 1].wheel_x_m, c[i - 1].t_s).tire;
    const PacejkaCoefficients& after = sc.setup.runway.segmentAt(c[i].wheel_x_m, c[i].t_s).tire;
    if (!(after.peakMu() < before.peakMu())) continue;
    const double t_switch = c[i].t_s;
    // The start of the first stretch in band, lasting kSettleTime_s, after the slip has left the band.
    bool left = false;
    double settled_from = -1.0;
    double recovery = -1.0;
    for (std::size_t j = i; j < c.size() && c[j].braking; ++j) {
      if (!inBand(c[j].slip)) {
        left = true;
        settled_from = -1.0;
        continue;
      }
      if (settled_from < 0.0) settled_from = c[j].t_s;
      if (c[j].t_s - settled_from >= kSettleTime_s - 1e-9) {
        recovery = left ? settled_from - t_switch : 0.0;
        break;
      }
    }
    // Never settled before braking ended: the whole remaining braking time.
    if (recovery < 0.0) recovery = (left ? rec.t_end_s - t_switch : 0.0);
    out.push_back(recovery);
  }
  return out;
}


RunMetrics computeMetrics(const Scenario& sc, const RunRecord& rec) {
  RunMetrics m;
  m.stopped = rec.end_reason == EndReason::EndSpeed;
  m.stop_time_s = rec.t_end_s - rec.t_brake_s;
  m.stop_distance_m = rec.x_end_m - rec.x_brake_m;
  m.speed_at_end_mps = rec.v_end_mps;
  // Spec 8: the stop is at v <= v_off. A run that goes on below v_off (end.speed_mps < off_speed_mps) is
  // measured at the v_off crossing, interpolated between the two controller samples around it.
  const double v_stop = sc.stopSpeed();
  if (m.stopped && v_stop > rec.v_end_mps) {
    for (std::size_t i = 1; i < rec.control.size(); ++i) {
      const ControlSample& a = rec.control[i - 1];
      const ControlSample& b = rec.control[i];
      if (b.t_s < rec.t_brake_s || b.v_mps > v_stop) continue;
      const double f = a.v_mps > b.v_mps ? (a.v_mps - v_stop) / (a.v_mps - b.v_mps) : 1.0;
      m.stop_time_s = a.t_s + f * (b.t_s - a.t_s) - rec.t_brake_s;
      m.stop_distance_m = a.x_m + f * (b.x_m - a.x_m) - rec.x_brake_m;
      break;
    }
  }

  const double h = sc.brakes.controller.sample_time_s;
  const double slip_ref = sc.brakes.controller.slip_ref;
  long braking = 0;
  long in_band = 0;
  long skid_samples = 0;  // length of the current run of samples with slip > 0.3
  // "Longer than 50 ms" counted in samples, so that rounding of the sample times cannot decide it.
  const long min_skid_samples = std::lround(kDeepSkidMinDuration_s / h);
  double load_sum_nose = 0.0;
  double load_sum_main = 0.0;
  long load_samples = 0;
  double friction_ratio_sum = 0.0;  // sum of mu / D over braking samples
  auto closeSkid = [&]() {
    if (skid_samples > min_skid_samples) {
      ++m.deep_skid_count;
      m.deep_skid_longest_s = std::max(m.deep_skid_longest_s, skid_samples * h);
    }
    skid_samples = 0;
  };
  for (const ControlSample& c : rec.control) {
    if (c.t_s < rec.t_brake_s) continue;
    m.nose_load_peak_N = std::max(m.nose_load_peak_N, c.Fz_nose_N);
    m.main_load_peak_N = std::max(m.main_load_peak_N, c.Fz_main_N);
    load_sum_nose += c.Fz_nose_N;
    load_sum_main += c.Fz_main_N;
    ++load_samples;
    if (!c.braking) {
      closeSkid();
      continue;
    }
    ++braking;
    // mu used over the peak available under the wheel (D > 0 for every segment: PacejkaCoefficients::validate).
    friction_ratio_sum += c.mu / sc.setup.runway.segmentAt(c.wheel_x_m, c.t_s).tire.peakMu();
    if (c.slip >= kSlipBandLow && c.slip <= kSlipBandHigh) ++in_band;
    if (c.slip >= kLockedSlip) m.wheel_locked = true;
    m.peak_slip = std::max(m.peak_slip, c.slip);
    m.slip_min = braking == 1 ? c.slip : std::min(m.slip_min, c.slip);
    const double err = std::abs(slip_ref - c.slip);
    m.itae += (c.t_s - rec.t_brake_s) * err * h;  // Eq. 28
    m.iae += err * h;
    if (c.slip > kDeepSkidSlip) {
      ++skid_samples;
    } else {
      closeSkid();
    }
  }
  closeSkid();
  const auto n = static_cast<double>(std::max<long>(load_samples, 1));
  m.nose_load_mean_N = load_sum_nose / n;
  m.main_load_mean_N = load_sum_main / n;
  m.braking_time_s = braking * h;
  m.slip_in_band_fraction = braking > 0 ? static_cast<double>(in_band) / braking : 0.0;
  if (braking > 0) m.friction_efficiency = friction_ratio_sum / static_cast<double>(braking);
  for (const SlipExcursion& e : slipExcursions(rec, kLockedSlip, true))
    m.wheel_lock_longest_s = std::max(m.wheel_lock_longest_s, static_cast<double>(e.samples) * h);
  const AircraftParams& ac = sc.setup.aircraft;
  m.nose_load_transfer = m.nose_load_peak_N / (ac.weight_N() * ac.staticNoseShare());

  // S_ideal from the state at brake application.
  double v_brake = sc.setup.initial.speed_mps;
  for (const ControlSample& c : rec.control) {
    if (c.t_s >= rec.t_brake_s) {
      v_brake = c.v_mps;
      break;
    }
  }
  const PhysicalLimit limit = physicalLimit(sc.setup, sc.stopSpeed(), v_brake, rec.x_brake_m, rec.t_brake_s);
  m.ideal_stop_distance_m = limit.stop_distance_m;
  m.ideal_stop_time_s = limit.stop_time_s;
  if (m.stopped && m.stop_distance_m > 0.0) m.braking_efficiency = limit.stop_distance_m / m.stop_distance_m;
  const std::vector<double> recoveries = switchRecoveryTimes(sc, rec);
  if (!recoveries.empty()) m.switch_recovery_max_s = *std::max_element(recoveries.begin(), recoveries.end());
  m.friction_steps = frictionSteps(sc, rec);
  return m;
}

}  // namespace lgsim
