// Writing a run's results: DIR/timeseries.csv and DIR/summary.json, each written under a temporary
// name and renamed at the end, so a failed run leaves nothing that looks complete.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "models/run_record.hpp"
#include "scenarios/run/metrics.hpp"

namespace lgsim {

struct Scenario;

/// The summary.json document of a run (keys: README "Outputs").
[[nodiscard]] nlohmann::json makeSummary(const Scenario& sc, const RunRecord& rec, const RunMetrics& m,
                                         double wall_time_s);

/// The drawing.json document of a run: what the renderer (render/) needs to draw it and is not a result: the
/// wheels' rolling radii (wheel speed in m/s), the gear geometry of the side view, the runway's segments and
/// their tire coefficients, the struts' full strokes.
[[nodiscard]] nlohmann::json makeDrawing(const Scenario& sc);

/// Writes `text` to `path` through `path.tmp` and a rename.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

/// The CSV text of a run's time series.
[[nodiscard]] std::string timeseriesCsv(const RunRecord& rec);

/// The short table printed after a run.
[[nodiscard]] std::string summaryTable(const nlohmann::json& summary);

}  // namespace lgsim
