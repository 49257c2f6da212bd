#include "scenarios/tuning_objective.hpp"

#include <algorithm>
#include <stdexcept>

#include "controller/tuning/pso_bounds.hpp"
#include "models/landing_model.hpp"
#include "scenarios/metrics.hpp"

namespace lgsim {

TuningObjective::TuningObjective(std::vector<Scenario> scenarios, AdrcParams base, TuningObjectiveSettings settings)
    : scenarios_(std::move(scenarios)), base_(base), settings_(settings) {
  if (scenarios_.empty()) throw std::invalid_argument("tuning needs at least one scenario");
}

AdrcParams TuningObjective::paramsFor(const std::vector<double>& g) const {
  if (g.size() != 5) throw std::invalid_argument("the ADRC gains vector has 5 entries (k1, k2, beta01, beta02, beta03)");
  return base_.withGains({g[0], g[1], g[2], g[3], g[4]});
}

std::vector<TuningCaseResult> TuningObjective::evaluate(const std::vector<double>& gains) const {
  const AdrcParams params = paramsFor(gains);
  std::vector<TuningCaseResult> out;
  for (const Scenario& sc : scenarios_) {
    const ControllerContext ctx = sc.controllerContext();
    AntiSkidBrakeSystem brakes(std::make_unique<AdrcController>(params, ctx), sc.anti_skid, ctx);
    const auto model = makeLandingModel(sc.model);
    const RunRecord rec = model->run(sc, brakes);
    const RunMetrics m = computeMetrics(sc, rec);
    TuningCaseResult r;
    r.itae = m.itae;
    r.stopped = m.stopped;
    r.braking_efficiency = m.braking_efficiency.value_or(0.0);
    r.deep_skids = m.deep_skid_count;
    r.locked = m.wheel_locked;
    switch (settings_.fitness) {
      case TuningFitness::Itae: r.fitness = m.itae; break;
      case TuningFitness::Iae: r.fitness = m.iae; break;
      case TuningFitness::Inefficiency: r.fitness = 1.0 - r.braking_efficiency; break;
    }
    r.fitness += settings_.deep_skid_penalty * m.deep_skid_count + (m.wheel_locked ? settings_.lock_penalty : 0.0);
    if (!m.stopped) r.fitness += settings_.time_limit_penalty;  // ITAE up to the limit plus a fixed penalty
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
    // Velocity limits a tenth of each range, so the swarm can cross it in ten moves.
    PsoBounds b;
    b.dimensions = {{"k1", 1e3, 4e5, 4e4},
                    {"k2", 1.0, 1e3, 1e2},
                    {"beta01", 300.0, 3000.0, 270.0},
                    {"beta02", 1e4, 3e6, 3e5},
                    {"beta03", 1e5, 1e8, 1e7}};
    return b;
  }
  throw std::invalid_argument("bounds '" + name + "' is not one of table3|wide");
}

}  // namespace lgsim
