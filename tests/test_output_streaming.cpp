// Time series streamed to disk (issue "Reliability": memory flat in simulated time): the model hands each row
// to an OutputSink and keeps none; lgsim run and compare stream timeseries.csv into the staging folder, byte for
// byte what the in-memory path writes; a failed run leaves no time series (and no .tmp) behind. And the progress
// line of lgsim compare, validate and loads --vary: quiet in a pipe, shown with --progress.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "gear_dynamics/errors.hpp"
#include "models/output_sink.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/run/runner.hpp"
#include "tests/support/files.hpp"

namespace lgsim {
namespace {

namespace fs = std::filesystem;

/// Counts the rows and remembers the columns; keeps nothing else.
class CountingSink final : public OutputSink {
 public:
  void columns(const std::vector<std::string>& extra) override {
    ++column_calls;
    extra_columns = extra;
  }
  void row(const OutputRow& r) override {
    EXPECT_EQ(column_calls, 1) << "the columns come once, before the first row";
    EXPECT_GT(r.t_s, last_t) << "rows in time order";
    last_t = r.t_s;
    ++rows;
  }
  int column_calls = 0;
  long rows = 0;
  double last_t = -1.0;
  std::vector<std::string> extra_columns;
};

std::string shortScenario(const test::TempDir& dir, const std::string& extra) {
  return dir.write("s.yaml", test::scenarioYaml("s", "runway:\n  segments:\n    - {from_m: 0, condition: dry}\n"
                                                     "end: {time_max_s: 3}\n" + extra));
}

TEST(OutputStreaming, TheModelsHandEveryRowToTheSinkAndKeepNone) {
  test::TempDir dir("lgsim_stream");
  for (const std::string extra : {"model: reduced\nreduced_model: {tire_relaxation: true}\n",
                                  "model: multibody\n", "model: multibody\nmultibody: {coupling: monolithic}\n"}) {
    const Scenario sc = loadScenarioFile(shortScenario(dir, extra), {});
    CountingSink sink;
    const RunResult streamed = runScenario(sc, sink);
    EXPECT_TRUE(streamed.record.rows.empty()) << extra;
    const RunResult kept = runScenario(sc);
    EXPECT_EQ(sink.rows, static_cast<long>(kept.record.rows.size())) << extra;
    EXPECT_EQ(sink.extra_columns, kept.record.extra_columns) << extra;
    // 3 s at 0.01 s: the rows at 0, 0.01, ..., 3.00 (the time limit), none twice.
    EXPECT_EQ(sink.rows, 301) << extra;
    nlohmann::json a = streamed.summary, b = kept.summary;
    for (const char* wall : {"wall_time_s", "real_time_factor"}) {
      a.erase(wall);
      b.erase(wall);
    }
    EXPECT_EQ(a.dump(), b.dump()) << extra;
  }
}

TEST(OutputStreaming, TheStreamedTimeSeriesIsByteForByteTheInMemoryOne) {
  test::TempDir dir("lgsim_stream");
  for (const std::string extra : {"model: reduced\nreduced_model: {tire_relaxation: true}\n", "model: multibody\n"}) {
    const Scenario sc = loadScenarioFile(shortScenario(dir, extra + "output: {sample_time_s: 0.001}\n"), {});
    const fs::path out = dir / "out";
    fs::remove_all(out);
    const RunResult streamed = runScenarioInto(sc, out);
    EXPECT_EQ(test::readText(out / "timeseries.csv"), timeseriesCsv(runScenario(sc).record)) << extra;
    EXPECT_TRUE(fs::exists(out / "summary.json"));
    EXPECT_FALSE(fs::exists(out / "timeseries.csv.tmp"));
    EXPECT_TRUE(streamed.record.rows.empty());
  }
}

TEST(OutputStreaming, AFailedRunLeavesNoTimeSeries) {
  // The budget ends the run at once (a microsecond of wall time per simulated second): the rows streamed so far
  // go with their .tmp file, and no summary is written.
  test::TempDir dir("lgsim_stream");
  const Scenario sc = loadScenarioFile(shortScenario(dir, "reduced_model: {max_wall_s_per_sim_s: 1e-6}\n"), {});
  const fs::path out = dir / "out";
  EXPECT_THROW((void)runScenarioInto(sc, out), SimulationError);
  EXPECT_TRUE(fs::is_empty(out)) << "left: " << fs::directory_iterator(out)->path();
}

TEST(ProgressLine, CompareIsQuietInAPipeAndShowsDoneTotalAndEtaWhenAsked) {
  test::TempDir dir("lgsim_stream");
  const std::string f = shortScenario(dir, "");
  const std::string common = "compare " + f + " --controllers none,oracle --out " + (dir / "cmp").string();
  const test::CliOutcome quiet = test::runLgsim(common);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("elapsed"), std::string::npos) << quiet.output;
  const test::CliOutcome shown = test::runLgsim(common + " --progress");
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  EXPECT_NE(shown.output.find("run 1/2"), std::string::npos) << shown.output;
  EXPECT_NE(shown.output.find("left ~"), std::string::npos) << shown.output;  // the ETA, once a run is done
  EXPECT_NE(shown.output.find("run 2/2"), std::string::npos) << shown.output;
}

// validate and loads --vary run case after case (each a multibody and a reduced run, or a multibody study): their
// per-case lines are results and stay on stdout; the progress line is on stderr on a terminal or with --progress.
TEST(ProgressLine, ValidateAndLoadsVaryAreQuietInAPipeAndShowDoneTotalWhenAsked) {
  test::TempDir dir("lgsim_stream");
  const std::string f = shortScenario(dir, "");
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"validate " + f + " --controller oracle,constant_pressure --out " + (dir / "val").string(), "case 2/2"},
      {"loads " + f + " --vary end.time_max_s=0.5,0.6 --out " + (dir / "loads").string(), "point 2/2"}};
  for (const auto& [command, done] : commands) {
    const test::CliOutcome quiet = test::runLgsim(command);
    ASSERT_TRUE(quiet.exit_code == 0 || quiet.exit_code == 3) << quiet.output;  // validate: 3 is a failing comparison
    EXPECT_EQ(quiet.output.find("elapsed"), std::string::npos) << quiet.output;
    const test::CliOutcome shown = test::runLgsim(command + " --progress");
    ASSERT_EQ(shown.exit_code, quiet.exit_code) << shown.output;
    EXPECT_NE(shown.output.find(done), std::string::npos) << shown.output;
    EXPECT_NE(shown.output.find("left ~"), std::string::npos) << shown.output;  // the ETA, once a case is done
  }
}

}  // namespace
}  // namespace lgsim
