#include "scenarios/run/tuning_objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controller/tuning/pso_bounds.hpp"
#include "models/landing_model.hpp"
#include "scenarios/run/metrics.hpp"

namespace lgsim {

TuningObjective::TuningObjective(std::vector<Scenario> scenarios, TuningObjectiveSettings settings)
    : scenarios_(std::move(scenarios)), settings_(settings) {
  if (scenarios_.empty()) throw std::invalid_argument("tuning needs at least one scenario");
  for (const Scenario& sc : scenarios_) {
    if (!std::holds_alternative<AdrcParams>(sc.brakes.controller.params))
      throw std::invalid_argument("scenario '" + sc.name + "': tuning needs an adrc controller, not '" +
                                  sc.brakes.controller.type() + "'");
  }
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
  if (position.size() != 5)
    throw std::invalid_argument("the ADRC gains vector has 5 entries (k1, k2, beta01, beta02, beta03)");
  std::vector<double> g = position;
  if (settings_.log_scale)
    for (double& x : g) x = std::pow(10.0, x);
  return g;
}

AdrcParams TuningObjective::paramsFor(const std::vector<double>& position) const {
  const std::vector<double> g = gainsAt(position);
  return base().withGains({g[0], g[1], g[2], g[3], g[4]});
}

std::vector<TuningCaseResult> TuningObjective::evaluate(const std::vector<double>& gains) const {
  const std::vector<double> g = gainsAt(gains);
  std::vector<TuningCaseResult> out;
  for (const Scenario& sc : scenarios_) {
    // The scenario's own brake system, with the candidate's gains in its ADRC.
    BrakeSystemSpec spec = sc.brakes;
    spec.controller.params = std::get<AdrcParams>(sc.brakes.controller.params).withGains({g[0], g[1], g[2], g[3], g[4]});
    AntiSkidBrakeSystem brakes = assembleBrakeSystem(spec);
    const auto model = makeLandingModel(sc.model);
    const RunRecord rec = model->run(sc.setup, brakes);
    const RunMetrics m = computeMetrics(sc, rec);
    TuningCaseResult r;
    r.itae = m.itae;
    r.stopped = m.stopped;
    r.braking_efficiency = m.braking_efficiency.value_or(0.0);
    r.deep_skids = m.deep_skid_count;
    r.locked = m.wheel_locked;
    r.fitness = tuningFitness(m, settings_);
    out.push_back(r);
  }
  return out;
}

double TuningObjective::operator()(const std::vector<double>& gains) const {
  const auto cases = evaluate(gains);
  double total = 0.0;
  for (const auto& c : cases)
    total = settings_.combine == TuningCombine::Sum ? total + c.fitness : std::max(total, c.fitness);
  return total;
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
