#include "scenarios/run/runner.hpp"

#include <chrono>
#include <cmath>

#include "models/landing_model.hpp"
#include "scenarios/run/invariants.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/run/timeseries_csv.hpp"

namespace lgsim {

RunResult runScenario(const Scenario& sc) {
  std::vector<OutputRow> rows;
  RowsInMemory memory(rows);
  RunResult r = runScenario(sc, memory);
  r.record.rows = std::move(rows);
  return r;
}

RunResult runScenarioKeepingSamples(const Scenario& sc) {
  std::vector<OutputRow> rows;
  RowsInMemory memory(rows);
  std::vector<ControlSample> samples;
  ControlSamplesInMemory kept(samples);
  RunResult r = runScenario(sc, memory, kept);
  r.record.rows = std::move(rows);
  r.record.control = std::move(samples);
  return r;
}

namespace {
/// Counts nothing: the samples' consumer of a run that only needs its metrics.
class NoFurtherSamples final : public ControlSink {
 public:
  void brakeApplied(double) override {}
  void sample(const ControlSample&) override {}
};
}  // namespace

RunResult runScenario(const Scenario& sc, OutputSink& rows) {
  NoFurtherSamples none;
  return runScenario(sc, rows, none);
}

RunResult runScenario(const Scenario& sc, OutputSink& rows, ControlSink& samples) {
  const auto model = makeLandingModel(sc.model);
  AntiSkidBrakeSystem brakes = assembleBrakeSystem(sc.brakes);
  const auto start = std::chrono::steady_clock::now();
  RunResult r;
  CheckedRows checked(rows);
  // Each sample is checked, then counted by the metrics, then handed to `samples`.
  RunMetricsAccumulator metrics(sc);
  ControlSinkPair counted(metrics, samples);
  CheckedSamples checked_samples(sc, counted);
  r.record = model->run(sc.setup, brakes, checked, checked_samples);
  // The brake system's own event counts (protection_activations), read through the port after the run.
  const BrakePort& port = brakes;
  for (const BrakePortCounter& c : port.counters()) r.record.extra_summary[c.name] = c.count;
  for (const BrakePortDuration& d : port.durations()) r.record.extra_summary[d.name] = d.seconds;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.metrics = metrics.finish(r.record);
  checkRunInvariants(sc, r.record, r.metrics);
  r.summary = makeSummary(sc, r.record, r.metrics, wall);
  r.drawing = makeDrawing(sc);
  for (const auto& [k, v] : r.summary.items()) {
    if (v.is_number_float() && !std::isfinite(v.get<double>()))
      throw SimulationError("summary value '" + k + "' is not finite");
  }
  return r;
}

namespace {
void writeSummaryAndDrawing(const RunResult& r, const std::filesystem::path& out_dir) {
  writeFileAtomically(out_dir / "summary.json", r.summary.dump(2) + "\n");
  writeFileAtomically(out_dir / "drawing.json", r.drawing.dump(2) + "\n");
}
}  // namespace

RunResult runScenarioInto(const Scenario& sc, const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  // A stale summary from an earlier run must not sit beside a new time series (commands write into a fresh
  // staging folder, scenarios/run/output_folder.hpp; this guards direct callers).
  std::filesystem::remove(out_dir / "summary.json");
  TimeseriesCsvSink csv(out_dir / "timeseries.csv");  // removes its .tmp file if the run throws
  RunResult r = runScenario(sc, csv);
  csv.commit();
  writeSummaryAndDrawing(r, out_dir);
  return r;
}

void writeRunOutputs(const RunResult& r, const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  std::filesystem::remove(out_dir / "summary.json");  // as in runScenarioInto
  writeFileAtomically(out_dir / "timeseries.csv", timeseriesCsv(r.record));
  writeSummaryAndDrawing(r, out_dir);
}

}  // namespace lgsim
