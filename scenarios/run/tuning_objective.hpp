// The fitness the PSO minimises when it tunes a controller (spec 7): one closed-loop landing roll per
// scenario with the candidate's parameters (the ADRC's k1, k2, beta01, beta02, beta03, or a baseline's vector of
// scenarios/run/tunable_controller.hpp), scored by ITAE (Eq. 28, the paper's default), IAE or braking
// inefficiency, with optional penalties, summed or worst case over the nominal scenarios, plus (issue 10) a
// robustness term: the mean or the worst over fixed perturbed plants of spec 11.
#pragma once

#include <string>
#include <vector>

#include "controller/adrc.hpp"
#include "controller/tuning/pso.hpp"
#include "controller/tuning/pso_bounds.hpp"
#include "controller/tuning/thread_pool.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

enum class TuningFitness { Itae, Iae, Inefficiency };
enum class TuningCombine { Sum, Worst };
enum class TuningRobustCombine { Mean, Worst };

struct TuningObjectiveSettings {
  TuningFitness fitness = TuningFitness::Itae;
  TuningCombine combine = TuningCombine::Sum;
  double deep_skid_penalty = 0.0;    ///< added per deep skid [fitness units], >= 0
  double lock_penalty = 0.0;         ///< added when a wheel locks [fitness units], >= 0
  double time_limit_penalty = 1e6;   ///< added when the run ends at the time limit (spec 10), >= 0
  double recovery_penalty_per_s = 0.0;  ///< added per second of switch recovery beyond the target, >= 0
  double recovery_target_s = 0.3;       ///< switch recovery the controller should meet (issue 4) [s]
  bool log_scale = false;            ///< positions are log10 of the gains (the "wide" bounds)
  /// The last `robust_cases` scenarios are perturbed plants (spec 11): their fitnesses are combined by
  /// robust_combine and added to the combination of the others (the nominal scenarios).
  std::size_t robust_cases = 0;
  TuningRobustCombine robust_combine = TuningRobustCombine::Mean;
  /// Stability term (issue 10 item 5, adrc and adrc_torque): each candidate's loop is linearised over the
  /// `lgsim stability` grid of the first scenario (scenarios/run/stability_grid.hpp: 72-4 m/s on dry, wet and ice,
  /// at the peak slip, both tire laws). When its |z|max exceeds 1 - stability_margin the candidate pays
  /// stability_penalty * (1 + 100 * excess); 0: no stability term.
  double stability_penalty = 0.0;  ///< [fitness units], >= 0
  double stability_margin = 0.0;   ///< required 1 - |z|max [-], in [0, 1)
  /// The |z|max of the term is the worst over the first scenario's plant and spec 11's valve box
  /// (robustnessValveCorners: robust stability), not the first scenario's plant alone.
  bool stability_valve_corners = false;
};

/// The fitness of one landing's metrics (without the time-limit penalty's dependence on anything else).
[[nodiscard]] double tuningFitness(const RunMetrics& m, const TuningObjectiveSettings& settings);

/// What one candidate did on one scenario.
struct TuningCaseResult {
  double fitness = 0.0;
  double itae = 0.0;
  double braking_efficiency = 0.0;  ///< 0 when not stopped
  int deep_skids = 0;
  bool locked = false;
  bool stopped = false;
};

/// Each candidate runs on every scenario exactly as `lgsim run` would run that scenario with those gains: the
/// scenario's own brake system (sensors, sample time, anti-skid settings, the controller's other parameters)
/// built by the one assembler (controller/brake_system.hpp), with only the tuned parameters replaced.
class TuningObjective {
 public:
  /// Every scenario's controller must be of one tunable type (throws std::invalid_argument otherwise), and
  /// settings.robust_cases at most the scenario count, leaving at least one nominal scenario.
  TuningObjective(std::vector<Scenario> scenarios, TuningObjectiveSettings settings);

  /// The fitness of a position: the gains (k1, k2, beta01, beta02, beta03), or their log10 with log_scale. Thread-safe: every call builds its
  /// own controller and model state. Throws on invalid gains or numerical trouble (the PSO penalises it).
  [[nodiscard]] double operator()(const std::vector<double>& gains) const;
  /// Per-scenario details of one candidate.
  [[nodiscard]] std::vector<TuningCaseResult> evaluate(const std::vector<double>& gains) const;
  /// What evaluate() gives for scenarios()[scenario] alone. Thread-safe; throws as operator() does.
  [[nodiscard]] TuningCaseResult evaluateCase(const std::vector<double>& gains, std::size_t scenario) const;
  /// The fitness of a candidate's cases, in scenario order, without the stability term.
  [[nodiscard]] double combine(const std::vector<TuningCaseResult>& cases) const;
  /// What operator() returns for a position whose cases are `cases`: combine(cases) plus the stability term.
  [[nodiscard]] double fitness(const std::vector<double>& position, const std::vector<TuningCaseResult>& cases) const;
  /// |z|max of the candidate's linearised loop over the stability grid, and over the valve corners when the
  /// settings ask (adrc and adrc_torque; 0 for other controllers).
  [[nodiscard]] double stabilityRadius(const std::vector<double>& position) const;
  /// The stability term alone (0 when the term is off or the candidate meets the margin).
  [[nodiscard]] double stabilityPenalty(const std::vector<double>& position) const;

  /// The controller.type being tuned.
  [[nodiscard]] const std::string& type() const { return scenarios_.front().brakes.controller.type(); }
  /// The first scenario's controller with the tuned parameters of a position.
  [[nodiscard]] ControllerParams controllerAt(const std::vector<double>& position) const;
  /// The first scenario's ADRC: what a gains file of the result carries besides the five gains (adrc only).
  [[nodiscard]] const AdrcParams& base() const;
  /// base() with the five gains of a position.
  [[nodiscard]] AdrcParams paramsFor(const std::vector<double>& position) const;
  [[nodiscard]] const std::vector<Scenario>& scenarios() const { return scenarios_; }
  /// The tuned parameters a position stands for (the five gains for the ADRC), in their own units.
  [[nodiscard]] std::vector<double> gainsAt(const std::vector<double>& position) const;

 private:
  std::vector<Scenario> scenarios_;
  TuningObjectiveSettings settings_;
};

/// Evaluates a swarm's candidates case by case: every (candidate, scenario) pair is one task on the pool, those that
/// took longest in the previous batch first, so that the threads finish an iteration together (a candidate's six
/// landings no longer run on one thread while the other waits at the iteration's end). Gives exactly what
/// PsoSettings::threads-parallel evaluation of TuningObjective::operator() gives: each fitness combines the cases
/// in scenario order, and a candidate with a failing case fails with the message of its first failing case.
class TuningBatchEvaluator {
 public:
  /// threads: 0 = all cores.
  TuningBatchEvaluator(const TuningObjective& objective, std::size_t threads);
  /// out[i] for each i in `candidates` (out has positions.size() entries); the other entries are left alone.
  void evaluate(const std::vector<std::vector<double>>& positions, const std::vector<std::size_t>& candidates,
                std::vector<PsoEvaluation>& out);
  /// All candidates (a PsoBatchEvaluator).
  [[nodiscard]] std::vector<PsoEvaluation> operator()(const std::vector<std::vector<double>>& positions);
  [[nodiscard]] std::size_t threadCount() const { return pool_.threadCount(); }

 private:
  const TuningObjective& objective_;
  ThreadPool pool_;
  std::vector<double> last_cost_s_;  ///< by candidate * scenarios + scenario: seconds in the previous batch
};

/// Bounds for the five gains: "table3" (the paper's Table 3, meant for its printed compensation
/// u = u0 - z3/b0, linear in the gains) or "wide" (log10 of the gains, several decades around the
/// canonical-form controllers that work on this plant: k1 10-1e5, k2 1-1e3, beta01 50-5000,
/// beta02 1e3-1e7, beta03 1e3-1e8; use with TuningObjectiveSettings::log_scale).
[[nodiscard]] PsoBounds adrcTuningBounds(const std::string& name);

}  // namespace lgsim
