// Determinism (issue 13 item 5): the same command gives the same bytes. Two reruns of `lgsim run` (both models,
// noisy sensors too) write identical timeseries.csv and summary.json apart from the wall-time fields; `lgsim tune`
// gives the same swarm with one thread and with two (the result depends on the seed only); two reruns of
// `lgsim compare` write the same compare.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include "support/files.hpp"
#include "support/outputs.hpp"

namespace lgsim {
namespace {

using test::readText;
using test::withoutKeys;
using test::withoutLastColumn;
using test::runLgsim;
using test::scenarioYaml;
using test::TempDir;

/// Runs the scenario twice; returns its time series (after checking that both runs wrote the same bytes).
std::string expectRunIsRepeatable(const std::string& name, const std::string& sections,
                                  const std::string& extra_args = "") {
  TempDir dir(name);
  const std::string file = dir.write(name + ".yaml", scenarioYaml(name, sections));
  const auto a = runLgsim("run " + file + extra_args + " --out " + (dir / "a").string());
  EXPECT_EQ(a.exit_code, 0) << a.output;
  const auto b = runLgsim("run " + file + extra_args + " --out " + (dir / "b").string());
  EXPECT_EQ(b.exit_code, 0) << b.output;
  if (a.exit_code != 0 || b.exit_code != 0) return "";
  const std::string ts_a = readText(dir / "a" / "timeseries.csv");
  EXPECT_GT(ts_a.size(), 1000u);  // a real time series, not an empty file compared with another
  EXPECT_EQ(ts_a, readText(dir / "b" / "timeseries.csv"));
  const std::vector<std::string> wall = {"wall_time_s", "real_time_factor"};
  EXPECT_EQ(withoutKeys(readText(dir / "a" / "summary.json"), wall),
            withoutKeys(readText(dir / "b" / "summary.json"), wall));
  return ts_a;
}

TEST(Determinism, ReducedRunRepeatsByteForByte) {
  expectRunIsRepeatable("det_reduced", "runway:\n  segments:\n    - {from_m: 0, condition: dry}\n"
                                       "    - {from_m: 300, condition: wet}\n    - {from_m: 450, condition: ice}\n"
                                       "controller: {type: adrc}\n");
}

TEST(Determinism, ReducedRunWithNoisySensorsRepeatsByteForByte) {
  const std::string noisy = "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                            "controller: {type: adrc}\n"
                            "sensors: {ideal: false, ground_speed: nose_wheel, wheel_speed_noise_radps: 1.0,"
                            " ground_speed_noise_mps: 0.2, wheel_speed_quantum_radps: 0.1,"
                            " latency_s: 0.002, seed: 7}\n";
  const std::string seed7 = expectRunIsRepeatable("det_noisy", noisy);
  // The noise is really drawn (from the seed): another seed gives another landing.
  const std::string seed8 = expectRunIsRepeatable("det_noisy8", noisy, " --set sensors.seed=8");
  EXPECT_FALSE(seed7.empty());
  EXPECT_NE(seed7, seed8);
}

TEST(Determinism, MultibodyRunWithNoisySensorsRepeatsByteForByte) {
  expectRunIsRepeatable("det_multibody", "model: multibody\n"
                                         "runway: {segments: [{from_m: 0, condition: dry}, {from_m: 40, condition: ice}]}\n"
                                         "controller: {type: pid}\nend: {time_max_s: 1.5}\n"
                                         "sensors: {ideal: false, wheel_speed_noise_radps: 0.5, seed: 3}\n");
}

TEST(Determinism, TuneGivesTheSameSwarmOnOneAndTwoThreads) {
  TempDir dir("det_tune");
  const std::string file =
      dir.write("tune.yaml", scenarioYaml("det_tune", "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                                      "controller: {type: adrc}\n"));
  const std::string args = "tune " + file + " --particles 4 --iterations 2 --seed 5 --model reduced";
  const auto one = runLgsim(args + " --threads 1 --out " + (dir / "t1").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = runLgsim(args + " --threads 2 --out " + (dir / "t2").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const std::string s1 = readText(dir / "t1" / "summary.json");
  EXPECT_NE(s1.find("\"threads\": 1"), std::string::npos) << s1;
  EXPECT_NE(readText(dir / "t2" / "summary.json").find("\"threads\": 2"), std::string::npos);
  const std::vector<std::string> keys = {"wall_time_s", "threads"};
  EXPECT_EQ(withoutKeys(s1, keys), withoutKeys(readText(dir / "t2" / "summary.json"), keys));
  const std::string c1 = readText(dir / "t1" / "convergence.csv");
  EXPECT_EQ(std::count(c1.begin(), c1.end(), '\n'), 3) << c1;  // header and two iterations
  EXPECT_EQ(withoutLastColumn(c1), withoutLastColumn(readText(dir / "t2" / "convergence.csv")));
  EXPECT_EQ(readText(dir / "t1" / "best_gains.yaml"), readText(dir / "t2" / "best_gains.yaml"));
}

TEST(Determinism, CompareRepeatsByteForByte) {
  // lgsim compare has no --threads option: it runs its cases one after another; two reruns must agree.
  TempDir dir("det_compare");
  const std::string file = dir.write(
      "cmp.yaml", scenarioYaml("det_compare", "runway: {segments: [{from_m: 0, condition: dry}, "
                                              "{from_m: 250, condition: ice}]}\n"
                                              "sensors: {ideal: false, wheel_speed_noise_radps: 0.5, seed: 11}\n"));
  const std::string args = "compare " + file + " --controllers adrc,pid,bang_bang,oracle";
  const auto a = runLgsim(args + " --out " + (dir / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = runLgsim(args + " --out " + (dir / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string csv = readText(dir / "a" / "compare.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_EQ(csv, readText(dir / "b" / "compare.csv"));
}

}  // namespace
}  // namespace lgsim
