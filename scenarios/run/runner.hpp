// Runs a scenario end to end: model, brake system, metrics, outputs.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/control_sink.hpp"
#include "models/output_sink.hpp"
#include "models/run_record.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

struct RunResult {
  RunRecord record;
  RunMetrics metrics;
  /// A port with several channels (the 3D model: left, right): each channel's own metrics (channel 0's equal
  /// `metrics`); empty for the planar models' one channel.
  std::vector<RunMetrics> channel_metrics;
  nlohmann::json summary;
  nlohmann::json drawing;  ///< drawing.json (makeDrawing): the renderer's geometry, not a result
};

/// Simulates the scenario with its model and controller, the time-series rows kept in record.rows (consumers of
/// the rows); the metrics are computed as the samples arrive, none is kept. Throws SimulationError on numerical
/// trouble, or at the first sample or row that breaks an invariant (scenarios/run/invariants.hpp).
[[nodiscard]] RunResult runScenario(const Scenario& scenario);

/// The same, each row handed to `rows` as the model computes it (checked on the way: CheckedRows); the record's
/// rows stay empty, so memory does not grow with simulated time.
[[nodiscard]] RunResult runScenario(const Scenario& scenario, OutputSink& rows);

/// The same, each controller sample also handed to `samples` once it has been checked and counted (for a
/// consumer of the whole history, which pays for it: ControlSamplesInMemory).
[[nodiscard]] RunResult runScenario(const Scenario& scenario, OutputSink& rows, ControlSink& samples);

/// runScenario(scenario) keeping the controller samples too, in record.control (tests, studies of the history).
[[nodiscard]] RunResult runScenarioKeepingSamples(const Scenario& scenario);

/// Runs the scenario with its time series streamed to `out_dir`/timeseries.csv (through a .tmp file, removed if
/// the run fails), then writes summary.json and drawing.json there: what `lgsim run` and `compare` write.
[[nodiscard]] RunResult runScenarioInto(const Scenario& scenario, const std::filesystem::path& out_dir);

/// Writes timeseries.csv (from record.rows), summary.json and drawing.json into `out_dir` (created if needed),
/// atomically: for a result of runScenario(scenario) whose rows are in memory.
void writeRunOutputs(const RunResult& result, const std::filesystem::path& out_dir);

}  // namespace lgsim
