#include "scenarios/run/tuning_objective.hpp"

#include "models/output_sink.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "controller/tuning/pso_bounds.hpp"
#include "models/landing_model.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/stability_grid.hpp"
#include "scenarios/run/tunable_controller.hpp"

namespace lgsim {

TuningObjective::TuningObjective(std::vector<Scenario> scenarios, TuningObjectiveSettings settings)
    : scenarios_(std::move(scenarios)), settings_(settings) {
  if (scenarios_.empty()) throw std::invalid_argument("tuning needs at least one scenario");
  if (settings_.robust_cases >= scenarios_.size())
    throw std::invalid_argument("tuning needs at least one nominal scenario besides the perturbed plants");
  const std::string& first = scenarios_.front().brakes.controller.type();
  if (!isTunableControllerType(first))
    throw std::invalid_argument("scenario '" + scenarios_.front().name + "': controller '" + first +
                                "' cannot be tuned (adrc, ladrc, pbm, pid)");
  for (const Scenario& sc : scenarios_) {
    if (sc.brakes.controller.type() != first)
      throw std::invalid_argument("scenario '" + sc.name + "': tuning needs a " + first + " controller, not '" +
                                  sc.brakes.controller.type() + "'");
  }
}

ControllerParams TuningObjective::controllerAt(const std::vector<double>& position) const {
  return withTunableValues(scenarios_.front().brakes.controller.params, gainsAt(position));
}

const AdrcParams& TuningObjective::base() const { return std::get<AdrcParams>(scenarios_.front().brakes.controller.params); }

double tuningFitness(const RunMetrics& m, const TuningObjectiveSettings& settings) {
  double f = 0.0;
  switch (settings.fitness) {
    case TuningFitness::Itae: f = m.itae; break;
    case TuningFitness::Iae: f = m.iae; break;
    case TuningFitness::Inefficiency: f = 1.0 - m.braking_efficiency.value_or(0.0); break;
  }
  f += settings.deep_skid_penalty * m.deep_skid_count + (m.wheel_locked ? settings.lock_penalty : 0.0);
  if (m.switch_recovery_max_s)
    f += settings.recovery_penalty_per_s * std::max(0.0, *m.switch_recovery_max_s - settings.recovery_target_s);
  if (!m.stopped) f += settings.time_limit_penalty;  // ITAE up to the limit plus a fixed penalty
  return f;
}

std::vector<double> TuningObjective::gainsAt(const std::vector<double>& position) const {
  const std::size_t n = tunableParameters(type()).size();
  if (position.size() != n) {
    if (type() == "adrc")
      throw std::invalid_argument("the ADRC gains vector has 5 entries (k1, k2, beta01, beta02, beta03)");
    throw std::invalid_argument("the " + type() + " vector has " + std::to_string(n) + " entries");
  }
  std::vector<double> g = position;
  if (settings_.log_scale)
    for (double& x : g) x = std::pow(10.0, x);
  return g;
}

AdrcParams TuningObjective::paramsFor(const std::vector<double>& position) const {
  const std::vector<double> g = gainsAt(position);
  return base().withGains({g[0], g[1], g[2], g[3], g[4]});
}

TuningCaseResult TuningObjective::evaluateCase(const std::vector<double>& gains, std::size_t scenario) const {
  const std::vector<double> g = gainsAt(gains);
  const Scenario& sc = scenarios_.at(scenario);
  // The scenario's own brake system, with the candidate's parameters in its controller.
  BrakeSystemSpec spec = sc.brakes;
  spec.controller.params = withTunableValues(sc.brakes.controller.params, g);
  AntiSkidBrakeSystem brakes = assembleBrakeSystem(spec);
  const auto model = makeLandingModel(sc.model);
  DiscardRows rows;  // the fitness needs the metrics only: counted as the samples arrive, none kept
  RunMetricsAccumulator metrics(sc);
  const RunRecord rec = model->run(sc.setup, brakes, rows, metrics);
  const RunMetrics m = metrics.finish(rec);
  TuningCaseResult r;
  r.itae = m.itae;
  r.stopped = m.stopped;
  r.braking_efficiency = m.braking_efficiency.value_or(0.0);
  r.deep_skids = m.deep_skid_count;
  r.locked = m.wheel_locked;
  r.fitness = tuningFitness(m, settings_);
  return r;
}

std::vector<TuningCaseResult> TuningObjective::evaluate(const std::vector<double>& gains) const {
  std::vector<TuningCaseResult> out;
  for (std::size_t k = 0; k < scenarios_.size(); ++k) out.push_back(evaluateCase(gains, k));
  return out;
}

double TuningObjective::combine(const std::vector<TuningCaseResult>& cases) const {
  const std::size_t nominal = cases.size() - std::min(cases.size(), settings_.robust_cases);
  double total = 0.0;
  for (std::size_t k = 0; k < nominal; ++k)
    total = settings_.combine == TuningCombine::Sum ? total + cases[k].fitness : std::max(total, cases[k].fitness);
  if (nominal == cases.size()) return total;
  // The robustness term (issue 10): the same perturbed plants for every candidate, mean or worst over them.
  double robust = 0.0;
  for (std::size_t k = nominal; k < cases.size(); ++k)
    robust = settings_.robust_combine == TuningRobustCombine::Mean ? robust + cases[k].fitness
                                                                   : std::max(robust, cases[k].fitness);
  if (settings_.robust_combine == TuningRobustCombine::Mean) robust /= static_cast<double>(cases.size() - nominal);
  return total + robust;
}

double TuningObjective::stabilityRadius(const std::vector<double>& position) const {
  const LoopLinearisation loop = loopLinearisationFor(controllerAt(position));
  if (!loop) return 0.0;
  return settings_.stability_valve_corners
             ? stabilityOverValveCorners(scenarios_.front(), loop, stabilitySpeedGrid(), OperatingSlip::Peak).worst_radius
             : stabilityGrid(scenarios_.front(), loop, stabilitySpeedGrid()).worst_radius;
}

double TuningObjective::stabilityPenalty(const std::vector<double>& position) const {
  if (settings_.stability_penalty <= 0.0 || (type() != "adrc" && type() != "adrc_torque")) return 0.0;
  const double excess = stabilityRadius(position) - (1.0 - settings_.stability_margin);
  // A step, so that a stable candidate always beats an unstable one of similar landings, and a slope, so that the
  // swarm is led toward the stable region from wherever it starts.
  return excess > 0.0 ? settings_.stability_penalty * (1.0 + 100.0 * excess) : 0.0;
}

double TuningObjective::fitness(const std::vector<double>& position, const std::vector<TuningCaseResult>& cases) const {
  return combine(cases) + stabilityPenalty(position);
}

double TuningObjective::operator()(const std::vector<double>& gains) const { return fitness(gains, evaluate(gains)); }

TuningBatchEvaluator::TuningBatchEvaluator(const TuningObjective& objective, std::size_t threads)
    : objective_(objective), pool_(threads) {}

std::vector<PsoEvaluation> TuningBatchEvaluator::operator()(const std::vector<std::vector<double>>& positions) {
  std::vector<std::size_t> all(positions.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<PsoEvaluation> out(positions.size());
  evaluate(positions, all, out);
  return out;
}

void TuningBatchEvaluator::evaluate(const std::vector<std::vector<double>>& positions,
                                    const std::vector<std::size_t>& candidates, std::vector<PsoEvaluation>& out) {
  const std::size_t n_cases = objective_.scenarios().size();
  if (out.size() != positions.size()) throw std::invalid_argument("TuningBatchEvaluator: out and positions differ in size");
  if (last_cost_s_.size() != positions.size() * n_cases) last_cost_s_.assign(positions.size() * n_cases, 0.0);

  struct Task {
    std::size_t candidate, scenario;
  };
  std::vector<Task> tasks;
  for (std::size_t i : candidates)
    for (std::size_t k = 0; k < n_cases; ++k) tasks.push_back({i, k});
  // Longest first (a stable sort: ties, and the first batch, keep candidate order).
  std::stable_sort(tasks.begin(), tasks.end(), [&](const Task& a, const Task& b) {
    return last_cost_s_[a.candidate * n_cases + a.scenario] > last_cost_s_[b.candidate * n_cases + b.scenario];
  });

  struct CaseOutcome {
    TuningCaseResult result;
    PsoEvaluation failure;  ///< failed when the case threw
  };
  std::vector<CaseOutcome> cases(positions.size() * n_cases);
  pool_.parallelFor(tasks.size(), [&](std::size_t t) {
    const Task& task = tasks[t];
    const std::size_t slot = task.candidate * n_cases + task.scenario;
    CaseOutcome& c = cases[slot];
    const auto start = std::chrono::steady_clock::now();
    try {
      c.result = objective_.evaluateCase(positions[task.candidate], task.scenario);
    } catch (const std::exception& ex) {
      c.failure = PsoEvaluation::thrown(ex.what());
    } catch (...) {
      c.failure = PsoEvaluation::thrownOfUnknownType();
    }
    last_cost_s_[slot] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });

  // The stability term, on the pool as well (over the valve corners it is 13 grids of linearisations a candidate).
  std::vector<double> stability(positions.size(), 0.0);
  std::vector<PsoEvaluation> stability_failure(positions.size());
  pool_.parallelFor(candidates.size(), [&](std::size_t t) {
    const std::size_t i = candidates[t];
    try {
      stability[i] = objective_.stabilityPenalty(positions[i]);
    } catch (const std::exception& ex) {
      stability_failure[i] = PsoEvaluation::thrown(ex.what());
    } catch (...) {
      stability_failure[i] = PsoEvaluation::thrownOfUnknownType();
    }
  });

  for (std::size_t i : candidates) {
    PsoEvaluation& e = out[i];
    e = PsoEvaluation{};
    std::vector<TuningCaseResult> results;
    for (std::size_t k = 0; k < n_cases && !e.failed; ++k) {
      const CaseOutcome& c = cases[i * n_cases + k];
      if (c.failure.failed) e = c.failure;  // the sequential evaluation stops at its first failing case
      results.push_back(c.result);
    }
    if (e.failed) continue;
    if (stability_failure[i].failed) {
      e = stability_failure[i];
      continue;
    }
    double f = 0.0;
    try {
      f = objective_.combine(results) + stability[i];  // = fitness(position, results), the term computed above
    } catch (const std::exception& ex) {
      e = PsoEvaluation::thrown(ex.what());
      continue;
    }
    if (std::isfinite(f))
      e.fitness = f;
    else
      e = PsoEvaluation::nonFiniteFitness(f);
  }
}

PsoBounds adrcTuningBounds(const std::string& name) {
  if (name == "table3") return adrcTable3Bounds();
  if (name == "wide") {
    // log10 of the gains; at most a quarter of a decade per move.
    PsoBounds b;
    b.dimensions = {{"log10_k1", 1.0, 5.0, 0.25},
                    {"log10_k2", 0.0, 3.0, 0.25},
                    {"log10_beta01", std::log10(50.0), std::log10(5000.0), 0.25},
                    {"log10_beta02", 3.0, 7.0, 0.25},
                    {"log10_beta03", 3.0, 8.0, 0.25}};
    return b;
  }
  throw std::invalid_argument("bounds '" + name + "' is not one of table3|wide");
}

}  // namespace lgsim
