// Runs a scenario end to end: model, brake system, metrics, outputs.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "models/output_sink.hpp"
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

/// Simulates the scenario with its model and controller, the time-series rows kept in record.rows (tests,
/// consumers of the rows). Throws SimulationError on numerical trouble.
[[nodiscard]] RunResult runScenario(const Scenario& scenario);

/// The same, each row handed to `rows` as the model computes it (checked on the way: CheckedRows); the record's
/// rows stay empty, so memory does not grow with the number of rows.
[[nodiscard]] RunResult runScenario(const Scenario& scenario, OutputSink& rows);

/// Runs the scenario with its time series streamed to `out_dir`/timeseries.csv (through a .tmp file, removed if
/// the run fails), then writes summary.json and drawing.json there: what `lgsim run` and `compare` write.
[[nodiscard]] RunResult runScenarioInto(const Scenario& scenario, const std::filesystem::path& out_dir);

/// Writes timeseries.csv (from record.rows), summary.json and drawing.json into `out_dir` (created if needed),
/// atomically: for a result of runScenario(scenario) whose rows are in memory.
void writeRunOutputs(const RunResult& result, const std::filesystem::path& out_dir);

}  // namespace lgsim
