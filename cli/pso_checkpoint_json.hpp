// A PSO checkpoint (controller/tuning/pso.hpp: PsoCheckpoint) as JSON, for `lgsim tune`'s checkpoint file. Every
// double is written in the shortest form that reads back as the same double (nlohmann::json), so a resumed run
// continues from exactly the state the interrupted one saved.
#pragma once

#include <nlohmann/json.hpp>

#include "controller/tuning/pso.hpp"

namespace lgsim::cli {

[[nodiscard]] nlohmann::json psoCheckpointToJson(const PsoCheckpoint& c);
/// One evaluation: {"fitness", "failed", "failure", "failure_kind", "failure_message"}, as a checkpoint holds the
/// swarm's seeded evaluations and as the ranks of an mpirun tuning hand theirs to rank 0.
[[nodiscard]] nlohmann::json psoEvaluationToJson(const PsoEvaluation& e);
/// Throws nlohmann::json::exception, or std::invalid_argument for an unknown failure_kind, when the JSON is not
/// such an evaluation.
[[nodiscard]] PsoEvaluation psoEvaluationFromJson(const nlohmann::json& j);
/// Throws InputError (naming `file`) when the JSON is not such a checkpoint.
[[nodiscard]] PsoCheckpoint psoCheckpointFromJson(const nlohmann::json& j, const std::string& file);

}  // namespace lgsim::cli
