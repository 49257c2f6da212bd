// What every run checks of itself before it reports success: a physically impossible result is an error that
// names the time and the quantity (exit 1), never a silent wrong number.
#pragma once

#include "models/control_sink.hpp"
#include "models/output_sink.hpp"
#include "models/run_record.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

/// The most negative slip a braked wheel may show [-]: -1 means the wheel turns twice as fast as it rolls, which
/// a brake and the ground's friction cannot make it do (the relaxation-length tire's transient near a stop shows
/// about -0.3 on the multibody model: docs/model.md section 15).
inline constexpr double kSlipFloor = -1.0;
/// The highest slip [-]: 1 is a wheel at rest on its strut; in the multibody model a locked wheel turns with the
/// pitching fuselage, so its slip is 1 + q R / v (q the pitch rate), a few hundredths above 1 at most.
inline constexpr double kSlipCeiling = 1.1;
/// How far a stop in the reduced model may beat its own physical limit S_ideal (integration tolerance) [-].
inline constexpr double kEfficiencyTolerance = 1e-3;

/// Throws SimulationError at the first broken invariant: a reduced-model stop shorter than S_ideal; the record's
/// samples and rows as checkSampleInvariants and checkRowInvariants check them (when it kept them: a run checks
/// them as they pass, CheckedSamples and CheckedRows).
void checkRunInvariants(const Scenario& scenario, const RunRecord& record, const RunMetrics& metrics);

/// Throws SimulationError when a controller sample breaks an invariant: a non-finite value; in the reduced model
/// (no lift-off) a negative gear load; a slip outside [kSlipFloor, kSlipCeiling].
void checkSampleInvariants(const Scenario& scenario, const ControlSample& sample);

/// Throws SimulationError when a time-series row holds a non-finite value.
void checkRowInvariants(const OutputRow& row);

/// Checks each row as it passes (checkRowInvariants) and hands it on: the rows' invariants for a run whose rows
/// are streamed and never held.
class CheckedRows final : public OutputSink {
 public:
  explicit CheckedRows(OutputSink& next) : next_(next) {}
  void columns(const std::vector<std::string>& extra_columns) override { next_.columns(extra_columns); }
  void row(const OutputRow& row) override {
    checkRowInvariants(row);
    next_.row(row);
  }

 private:
  OutputSink& next_;
};

/// Checks each controller sample as it passes (checkSampleInvariants), of every channel, and hands it on, so a run
/// that breaks one ends at that sample, naming its time.
class CheckedSamples final : public ControlSink {
 public:
  /// `scenario` must outlive this.
  CheckedSamples(const Scenario& scenario, ControlSink& next) : sc_(scenario), next_(next) {}
  void brakeApplied(double t_s) override { next_.brakeApplied(t_s); }
  void sample(const ControlSample& c) override {
    checkSampleInvariants(sc_, c);
    next_.sample(c);
  }
  void channelSample(int channel, const ControlSample& c) override {
    checkSampleInvariants(sc_, c);
    next_.channelSample(channel, c);
  }

 private:
  const Scenario& sc_;
  ControlSink& next_;
};

}  // namespace lgsim
