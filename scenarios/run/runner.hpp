// Runs a scenario end to end: model, brake system, metrics, outputs.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "models/run_record.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

struct RunResult {
  RunRecord record;
  RunMetrics metrics;
  nlohmann::json summary;
  nlohmann::json drawing;  ///< drawing.json (makeDrawing): the renderer's geometry, not a result
};

/// Simulates the scenario with its model and controller. Throws SimulationError on numerical trouble.
[[nodiscard]] RunResult runScenario(const Scenario& scenario);

/// Writes timeseries.csv and summary.json into `out_dir` (created if needed), atomically.
void writeRunOutputs(const RunResult& result, const std::filesystem::path& out_dir);

}  // namespace lgsim
