#include "scenarios/run/runner.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "models/landing_model.hpp"
#include "scenarios/run/invariants.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/run/timeseries_csv.hpp"

namespace lgsim {

namespace {
/// A run with several brake channels (the 3D model): each main wheel's own skid and lock figures, from its own
/// control samples (the common metrics are channel 0's, the left wheel's: README, "The 3D model").
void addChannelMetrics(RunRecord& rec, const std::vector<RunMetrics>& channels) {
  for (std::size_t channel = 0; channel < channels.size(); ++channel) {
    const RunMetrics& m = channels[channel];
    const std::string w = channelName(static_cast<int>(channel));
    rec.extra_summary["deep_skid_count_" + w] = m.deep_skid_count;
    rec.extra_summary["deep_skid_longest_" + w + "_s"] = m.deep_skid_longest_s;
    rec.extra_summary["wheel_locked_" + w] = m.wheel_locked;
    rec.extra_summary["wheel_lock_longest_" + w + "_s"] = m.wheel_lock_longest_s;
    rec.extra_summary["peak_slip_" + w] = m.peak_slip;
    rec.extra_summary["slip_in_band_fraction_" + w] = m.slip_in_band_fraction;
  }
}
}  // namespace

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
  void channelSample(int, const ControlSample&) override {}
};
}  // namespace

RunResult runScenario(const Scenario& sc, OutputSink& rows) {
  NoFurtherSamples none;
  return runScenario(sc, rows, none);
}

RunResult runScenario(const Scenario& sc, OutputSink& rows, ControlSink& samples) {
  const auto model = makeLandingModel(sc.model);
  // A model that brakes wheels apart (the 3D model's left and right main wheels, spec 12): one anti-skid channel each.
  std::unique_ptr<BrakePort> brakes;
  if (const int model_channels = model->brakeChannels(); model_channels > 1)
    brakes = std::make_unique<ChannelledBrakeSystem>(assembleChannelledBrakeSystem(sc.brakes, model_channels));
  else
    brakes = std::make_unique<AntiSkidBrakeSystem>(assembleBrakeSystem(sc.brakes));
  const auto start = std::chrono::steady_clock::now();
  RunResult r;
  CheckedRows checked(rows);
  // Each sample is checked, then counted by the metrics (a port with several channels: also each channel's own,
  // for the per-wheel figures), then handed to `samples`; none is kept.
  RunMetricsAccumulator metrics(sc);
  const int channels = brakes->channelCount();
  ChannelMetricsAccumulator channel_metrics(sc, channels > 1 ? channels : 0);
  ControlSinkPair channels_and_samples(channel_metrics, samples);
  ControlSinkPair counted(metrics, channels_and_samples);
  CheckedSamples checked_samples(sc, counted);
  r.record = model->run(sc.setup, *brakes, checked, checked_samples);
  // The brake system's own event counts (protection_activations), read through the port after the run.
  const BrakePort& port = *brakes;
  for (const BrakePortCounter& c : port.counters()) r.record.extra_summary[c.name] = c.count;
  for (const BrakePortDuration& d : port.durations()) r.record.extra_summary[d.name] = d.seconds;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.metrics = metrics.finish(r.record);
  r.channel_metrics = channel_metrics.finish(r.record, r.metrics);
  addChannelMetrics(r.record, r.channel_metrics);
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
