// A PSO checkpoint (controller/tuning/pso.hpp: PsoCheckpoint) as JSON, for `lgsim tune`'s checkpoint file. Every
// double is written in the shortest form that reads back as the same double (nlohmann::json), so a resumed run
// continues from exactly the state the interrupted one saved.
#pragma once

#include <nlohmann/json.hpp>

#include "controller/tuning/pso.hpp"

namespace lgsim::cli {

[[nodiscard]] nlohmann::json psoCheckpointToJson(const PsoCheckpoint& c);
/// Throws InputError (naming `file`) when the JSON is not such a checkpoint.
[[nodiscard]] PsoCheckpoint psoCheckpointFromJson(const nlohmann::json& j, const std::string& file);

}  // namespace lgsim::cli
