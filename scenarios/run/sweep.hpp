// Monte Carlo sweeps over scenario keys (`lgsim sweep`, issue 9): the distributions, the draws, the evaluation
// of the samples on a thread pool, the statistics and the output texts (samples.csv, statistics.json).
//
// Reproducibility: sample i draws its values from its own stream, seeded by (seed, i) through splitmix64 and
// mapped to doubles by our own code (no std:: distribution, whose output the standard leaves open), so a sample's
// values depend on the seed and its index only: not on the thread count, the rank count, nor the sample count.
// Every sample is a list of `--set` overrides; the caller's loader turns it into a Scenario (scenarios/io/, which
// this file does not include: run/ works on loaded scenarios), so each drawn value is checked like any input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/scenario.hpp"

namespace lgsim {

enum class SweepDistributionKind {
  Uniform,     ///< uniform(a,b): uniform on [a, b]
  Normal,      ///< normal(mean,sd)
  LogUniform,  ///< loguniform(a,b): log uniform on [a, b], 0 < a
  Choice,      ///< [v1,v2,...]: one of the values, each equally likely
};

struct SweepDistribution {
  SweepDistributionKind kind = SweepDistributionKind::Uniform;
  double a = 0.0;  ///< lower bound, or the mean
  double b = 0.0;  ///< upper bound, or the standard deviation
  std::vector<std::string> values;  ///< Choice: the values as YAML texts
  /// Throws std::invalid_argument: a > b, sd < 0, a <= 0 for loguniform, no values, a non-finite number.
  void validate() const;
  /// The distribution as written on the command line (uniform(0.003,0.01), [dry,wet]).
  [[nodiscard]] std::string text() const;
};

/// One `--vary key=dist`.
struct SweepVariable {
  std::string key;  ///< a scenario key path, as for --set
  SweepDistribution distribution;
};

/// The random stream of one sample (splitmix64; see the file comment).
class SweepRandom {
 public:
  SweepRandom(std::uint64_t seed, std::uint64_t sample);
  std::uint64_t bits();
  /// In [0, 1): the top 53 bits of one draw.
  double next01();
  /// In [lo, hi].
  double uniform(double lo, double hi);
  /// Standard normal (Box-Muller on two draws; the second value is not kept, so every call takes two draws).
  double standardNormal();
  /// An index in [0, n), n >= 1.
  std::size_t index(std::size_t n);

 private:
  std::uint64_t state_;
};

/// One draw of a distribution as the YAML text of a --set value: numbers in the shortest form that reads back
/// as the same double, so the loaded scenario holds exactly the drawn value.
[[nodiscard]] std::string drawSweepValue(const SweepDistribution& d, SweepRandom& random);
/// A number in that form.
[[nodiscard]] std::string sweepNumberText(double value);

struct SweepSettings {
  std::vector<SweepVariable> vary;  ///< drawn in this order, after the robustness set
  bool robustness = false;          ///< the standard robustness set (docs/model.md section 12.1)
  std::size_t samples = 100;        ///< >= 1
  std::uint64_t seed = 1;
};

struct SweepSample {
  std::size_t index = 0;
  std::vector<std::string> values;     ///< one per SweepPlan::columns ("" where a column does not apply)
  std::vector<std::string> overrides;  ///< key=value, applied after the command's --set overrides
};

struct SweepPlan {
  std::vector<std::string> columns;  ///< the drawn values' names: the robustness set's, then each --vary key
  std::vector<SweepSample> samples;
};

/// The robustness set's value columns, in order (docs/model.md 12.1; README "Monte Carlo sweeps").
[[nodiscard]] const std::vector<std::string>& robustnessColumns();

/// Draws every sample (see the file comment). Throws std::invalid_argument for a bad distribution.
[[nodiscard]] SweepPlan drawSweepPlan(const SweepSettings& settings);

/// What one sample did: the summary figures, or why it failed (numerical trouble or a drawn value that is bad input).
struct SweepOutcome {
  bool ok = false;
  std::string error;  ///< "" when ok
  bool stopped = false;
  double stop_distance_m = 0.0;
  std::optional<double> braking_efficiency;  ///< none when not stopped
  double slip_in_band_fraction = 0.0;
  double peak_slip = 0.0;
  int deep_skid_count = 0;
  bool wheel_locked = false;
  double nose_load_peak_N = 0.0;
  double main_load_peak_N = 0.0;
  long protection_activations = 0;

  [[nodiscard]] nlohmann::json toJson() const;  ///< exact (doubles round-trip): for passing between processes
  [[nodiscard]] static SweepOutcome fromJson(const nlohmann::json& j);
};

/// The summary's figures of a finished run.
[[nodiscard]] SweepOutcome sweepOutcomeOf(const nlohmann::json& summary);

/// Turns a sample's overrides into its scenario (throws InputError for a bad value).
using SweepLoader = std::function<Scenario(const SweepSample&)>;

/// Loads and runs one sample; never throws for the sample's own trouble (it is recorded in the outcome).
[[nodiscard]] SweepOutcome evaluateSweepSample(const SweepSample& sample, const SweepLoader& loader);

/// Evaluates plan.samples[indices[k]] for each k on `threads` threads (0: all cores); out[k] is the outcome of
/// indices[k]. `progress(done, total)`, if set, is called after each sample, under a lock, from any of the threads.
[[nodiscard]] std::vector<SweepOutcome> evaluateSweep(const SweepPlan& plan, const std::vector<std::size_t>& indices,
                                                      const SweepLoader& loader, int threads,
                                                      const std::function<void(std::size_t, std::size_t)>& progress = {});

/// P5, P50, P95 (linear interpolation between order statistics, Hyndman-Fan type 7) of some values.
struct SweepQuantiles {
  std::size_t count = 0;  ///< values they are taken over; the quantiles are NaN when 0
  double p5 = 0.0, p50 = 0.0, p95 = 0.0;
};
[[nodiscard]] SweepQuantiles sweepQuantiles(std::vector<double> values);

/// A probability estimated from k of n samples, with its 95 % Wilson score interval.
struct SweepProbability {
  std::size_t events = 0;
  std::size_t samples = 0;
  double p = 0.0, lo = 0.0, hi = 0.0;  ///< NaN when samples == 0
};
[[nodiscard]] SweepProbability sweepProbability(std::size_t events, std::size_t samples);

struct SweepStatistics {
  std::size_t samples = 0;   ///< all samples
  std::size_t failed = 0;    ///< samples with an error (excluded from everything below)
  std::size_t stopped = 0;
  SweepQuantiles stop_distance_m;     ///< over the stopped samples
  SweepQuantiles braking_efficiency;  ///< over the stopped samples
  SweepQuantiles peak_slip;           ///< over the samples that ran
  SweepQuantiles nose_load_peak_N;    ///< over the samples that ran
  SweepProbability not_stopped, deep_skid, wheel_locked, protection;  ///< over the samples that ran
};

[[nodiscard]] SweepStatistics computeSweepStatistics(const std::vector<SweepOutcome>& outcomes);

/// samples.csv: index, the drawn values, the summary figures, error; one row per sample in sample order.
[[nodiscard]] std::string sweepSamplesCsv(const SweepPlan& plan, const std::vector<SweepOutcome>& outcomes);
/// statistics.json (with `about`: what was swept, passed in by the caller).
[[nodiscard]] nlohmann::json sweepStatisticsJson(const SweepStatistics& s, const nlohmann::json& about);
/// The table printed at the end of a sweep.
[[nodiscard]] std::string sweepStatisticsTable(const SweepStatistics& s);

}  // namespace lgsim
