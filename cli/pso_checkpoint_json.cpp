#include "cli/pso_checkpoint_json.hpp"

#include <algorithm>
#include <stdexcept>

#include "gear_dynamics/errors.hpp"

namespace lgsim::cli {

namespace {

const char* failureKindName(PsoFailureKind kind) {
  switch (kind) {
    case PsoFailureKind::None: return "none";
    case PsoFailureKind::Exception: return "exception";
    case PsoFailureKind::NonFiniteFitness: return "non_finite_fitness";
  }
  return "none";
}

PsoFailureKind failureKindNamed(const std::string& name) {
  for (PsoFailureKind kind : {PsoFailureKind::None, PsoFailureKind::Exception, PsoFailureKind::NonFiniteFitness})
    if (name == failureKindName(kind)) return kind;
  throw std::invalid_argument("unknown failure_kind '" + name + "'");
}

}  // namespace

nlohmann::json psoEvaluationToJson(const PsoEvaluation& e) {
  return {{"fitness", e.fitness},
          {"failed", e.failed},
          {"failure", e.failure},
          {"failure_kind", failureKindName(e.failure_kind)},
          {"failure_message", e.failure_message}};
}

PsoEvaluation psoEvaluationFromJson(const nlohmann::json& j) {
  return {j.at("fitness").get<double>(), j.at("failed").get<bool>(), j.at("failure").get<std::string>(),
          failureKindNamed(j.at("failure_kind").get<std::string>()), j.at("failure_message").get<std::string>()};
}

nlohmann::json psoCheckpointToJson(const PsoCheckpoint& c) {
  nlohmann::json swarm = nlohmann::json::array();
  for (const PsoParticle& p : c.swarm)
    swarm.push_back({{"position", p.position}, {"velocity", p.velocity}, {"fitness", p.fitness},
                     {"best_position", p.best_position}, {"best_fitness", p.best_fitness}});
  nlohmann::json history = nlohmann::json::array();
  for (const PsoIterationRecord& h : c.result.history)
    history.push_back({{"iteration", h.iteration}, {"swarm_best", h.swarm_best}, {"swarm_mean", h.swarm_mean},
                       {"swarm_worst", h.swarm_worst}, {"global_best", h.global_best}, {"wall_time_s", h.wall_time_s},
                       {"failed_evaluations", h.failed_evaluations}});
  const PsoResult& r = c.result;
  nlohmann::json seeded = nlohmann::json::array();
  for (const PsoEvaluation& e : r.seeded_evaluations) seeded.push_back(psoEvaluationToJson(e));
  return {{"next_iteration", c.next_iteration},
          {"swarm", swarm},
          {"random_state", c.random_state},
          {"elapsed_s", c.elapsed_s},
          {"best_position", r.best_position},
          {"best_fitness", r.best_fitness},
          {"evaluations", r.evaluations},
          {"failed_evaluations", r.failed_evaluations},
          {"first_failure", r.first_failure},
          {"seeded_evaluations", seeded},
          {"history", history}};
}

PsoCheckpoint psoCheckpointFromJson(const nlohmann::json& j, const std::string& file) {
  try {
    PsoCheckpoint c;
    c.next_iteration = j.at("next_iteration").get<int>();
    for (const auto& p : j.at("swarm")) {
      c.swarm.push_back(PsoParticle{p.at("position").get<std::vector<double>>(), p.at("velocity").get<std::vector<double>>(),
                                    p.at("fitness").get<double>(), p.at("best_position").get<std::vector<double>>(),
                                    p.at("best_fitness").get<double>()});
    }
    c.random_state = j.at("random_state").get<std::string>();
    c.elapsed_s = j.at("elapsed_s").get<double>();
    PsoResult& r = c.result;
    r.best_position = j.at("best_position").get<std::vector<double>>();
    r.best_fitness = j.at("best_fitness").get<double>();
    r.evaluations = j.at("evaluations").get<std::size_t>();
    r.failed_evaluations = j.at("failed_evaluations").get<std::size_t>();
    r.first_failure = j.at("first_failure").get<std::string>();
    // Absent from a checkpoint written before the swarm kept its seeds' evaluations, and without their failure's
    // kind from one written before the evaluations had it: then none are known (and lgsim tune evaluates a
    // refinement's start for its summary itself, to the same figures).
    const auto seeded = j.find("seeded_evaluations");
    if (seeded != j.end() &&
        std::all_of(seeded->begin(), seeded->end(), [](const nlohmann::json& e) { return e.contains("failure_kind"); })) {
      for (const auto& e : *seeded) r.seeded_evaluations.push_back(psoEvaluationFromJson(e));
    }
    for (const auto& h : j.at("history")) {
      PsoIterationRecord rec;
      rec.iteration = h.at("iteration").get<int>();
      rec.swarm_best = h.at("swarm_best").get<double>();
      rec.swarm_mean = h.at("swarm_mean").get<double>();
      rec.swarm_worst = h.at("swarm_worst").get<double>();
      rec.global_best = h.at("global_best").get<double>();
      rec.wall_time_s = h.at("wall_time_s").get<double>();
      rec.failed_evaluations = h.at("failed_evaluations").get<std::size_t>();
      r.history.push_back(rec);
    }
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not a tuning checkpoint (" + e.what() + ")");
  } catch (const std::invalid_argument& e) {
    throw InputError(file + ": not a tuning checkpoint (" + e.what() + ")");
  }
}

}  // namespace lgsim::cli
