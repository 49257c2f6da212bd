// `lgsim robustness` (issue 10, spec 11): controllers judged on the same Monte Carlo of perturbed plants. Each
// case (a controller, with the locked-wheel protection on or off) runs every sample of the robustness set
// (scenarios/run/robustness_set.hpp); the figures per case are spec 11's: P5 and P50 of braking efficiency,
// the probability of a deep skid (and of an avoidable one, when the summary says which are avoidable), of a lock,
// of the protection firing, and P95 of peak slip.
//
// A run that ends at the time limit has no braking efficiency; it enters the efficiency quantiles as 0 (it did
// not stop: the worst case), so a controller cannot improve its P5 by failing to stop.
// The avoidable/unavoidable split (spec 11, "What no causal controller can avoid") is read from the summary keys
// `deep_skids_avoidable` and `wheel_locks_avoidable` when the run writes them; without them the avoidable
// probabilities are reported as not available (n/a), never guessed.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/run/sweep.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

/// What one run of one sample did (from its summary.json), or why it failed.
struct RobustnessOutcome {
  bool ok = false;
  std::string error;                          ///< "" when ok
  bool stopped = false;
  std::optional<double> braking_efficiency;   ///< `braking_efficiency`; none when not stopped
  std::optional<double> friction_efficiency;  ///< `friction_efficiency`, when the summary has it
  /// `stop_distance_m` and `ideal_stop_distance_m`, when the summary has them: on a layout of segments the ratio of
  /// the two (the braking efficiency) turns on where each stops, so a table's tail is read with both.
  std::optional<double> stop_distance_m;
  std::optional<double> ideal_stop_distance_m;
  double peak_slip = 0.0;
  int deep_skids = 0;                         ///< `deep_skid_count`
  std::optional<int> deep_skids_avoidable;    ///< `deep_skids_avoidable`, when the summary has it
  bool wheel_locked = false;                  ///< `wheel_locked`
  std::optional<int> wheel_locks_avoidable;   ///< `wheel_locks_avoidable`, when the summary has it
  long protection_activations = 0;            ///< `protection_activations`
  std::optional<double> protection_released_s;  ///< `protection_released_s`, when the summary has it
  std::optional<int> innovation_releases;      ///< `innovation_releases` (adrc_torque's release), when the summary has it
};

/// The figures of a finished run's summary (keys named above; the optional ones may be absent).
[[nodiscard]] RobustnessOutcome robustnessOutcomeOf(const nlohmann::json& summary);

/// One controller under test, with the protection on or off.
struct RobustnessCase {
  std::string controller;  ///< a label: the controller file's name, or the scenario's controller type
  bool protection = true;  ///< anti_skid.locked_wheel_protection
};

/// Loads the scenario of case `c` (an index into the cases) and a sample (throws InputError for a bad value).
using RobustnessLoader = std::function<Scenario(std::size_t c, const SweepSample&)>;

/// Runs every sample for every case on `threads` threads (0: all cores). out[c * samples.size() + i] is case c on
/// samples[i]. Never throws for a sample's own trouble (bad input or numerical failure: the outcome's error).
/// `progress(done, total)` is called after each run, under a lock.
[[nodiscard]] std::vector<RobustnessOutcome> evaluateRobustness(
    const std::vector<RobustnessCase>& cases, const std::vector<SweepSample>& samples, const RobustnessLoader& loader,
    int threads, const std::function<void(std::size_t, std::size_t)>& progress = {});

struct RobustnessStatistics {
  std::size_t samples = 0;
  std::size_t failed = 0;       ///< with an error: excluded from everything below
  std::size_t not_stopped = 0;  ///< ran to the time limit
  SweepQuantiles braking_efficiency;   ///< over the runs, not stopped as 0
  SweepQuantiles friction_efficiency;  ///< over the runs that report it
  SweepQuantiles peak_slip;
  SweepProbability deep_skid;            ///< any deep skid
  SweepProbability deep_skid_avoidable;  ///< over the runs that report the split (0 of 0 otherwise)
  SweepProbability wheel_lock;
  SweepProbability wheel_lock_avoidable;
  SweepProbability protection_fired;     ///< protection_activations > 0
  SweepProbability not_stopped_probability;
};

/// The statistics of one case's outcomes.
[[nodiscard]] RobustnessStatistics computeRobustnessStatistics(const std::vector<RobustnessOutcome>& outcomes);

/// robustness.csv: one row per (case, sample), case by case in sample order: controller, protection, index, the
/// drawn values (robustnessColumns()), the outcome's figures, error, and the `lgsim run` command of the row.
/// commands[c * samples.size() + i] as for the outcomes.
[[nodiscard]] std::string robustnessCsv(const std::vector<RobustnessCase>& cases, const std::vector<SweepSample>& samples,
                                        const std::vector<RobustnessOutcome>& outcomes,
                                        const std::vector<std::string>& commands);
/// robustness.json: `about` plus, per case, every statistic with its counts and 95 % intervals.
[[nodiscard]] nlohmann::json robustnessJson(const std::vector<RobustnessCase>& cases,
                                            const std::vector<RobustnessStatistics>& stats, const nlohmann::json& about);
/// robustness.md: one table row per case (the README's robustness table), with `title` above it.
[[nodiscard]] std::string robustnessMarkdown(const std::vector<RobustnessCase>& cases,
                                             const std::vector<RobustnessStatistics>& stats, const std::string& title);

}  // namespace lgsim
