// The metrics of a landing run (spec section 8), computed from a run record.
#pragma once

#include <optional>
#include <vector>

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
  /// The causal bound at each high-to-low friction step and the avoidable/unavoidable counts (friction_steps.hpp).
  FrictionStepReport friction_steps;
};

/// How long the slip must stay in the band to count as recovered after a switch [s].
inline constexpr double kSettleTime_s = 0.100;

/// Recovery times after each high-to-low friction switch met while braking (see RunMetrics).
[[nodiscard]] std::vector<double> switchRecoveryTimes(const Scenario& scenario, const RunRecord& record);

/// Computes every metric; the physical limit is integrated from the speed at brake application.
[[nodiscard]] RunMetrics computeMetrics(const Scenario& scenario, const RunRecord& record);

}  // namespace lgsim
