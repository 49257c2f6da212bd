// Regression tests for bad input that used to be found late or with the wrong exit code, and for output
// folders (issue "Reliability"): each case failed before its fix. Bad input is exit 2 before any simulation,
// with one line naming the file, the line and the key; a run owns its output folder.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/files.hpp"

namespace lgsim {
namespace {

namespace fs = std::filesystem;

using Outcome = test::CliOutcome;
using test::runLgsim;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class InputReliability : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgsim_reliability_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A short valid scenario (dry, reduced model, 2 s limit) with `extra` lines appended.
  std::string scenario(const std::string& extra = "", const std::string& name = "short") {
    const fs::path p = dir_ / (name + ".yaml");
    std::ofstream(p) << "name: " << name << "\n"
                     << "aircraft: " << LGSIM_SOURCE_DIR << "/models/aircraft/fighter_chute.yaml\n"
                     << "initial: {speed_mps: 72}\n"
                     << "runway:\n  segments:\n    - {from_m: 0, condition: dry}\n"
                     << "end: {speed_mps: 7, time_max_s: 2}\n"
                     << extra;
    return p.string();
  }
  /// Exit 2, one line, naming the file and the key.
  static void expectBadInput(const Outcome& o, const std::string& file_part, const std::string& key) {
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << o.output;
    EXPECT_NE(o.output.find(file_part), std::string::npos) << o.output;
    EXPECT_NE(o.output.find(key), std::string::npos) << o.output;
  }
  fs::path dir_;
};

TEST_F(InputReliability, AntiSkidOffSpeedAboveTheInitialSpeedIsBadInputBeforeAnyRun) {
  const std::string f = scenario("anti_skid: {off_speed_mps: 80}\n");
  const Outcome o = runLgsim("run " + f + " --out " + (dir_ / "out").string() + " --set end.speed_mps=5");
  expectBadInput(o, "short.yaml", "anti_skid.off_speed_mps");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(InputReliability, TouchdownOnTheReducedModelIsBadInputAtItsKey) {
  const Outcome o = runLgsim("run " + scenario() + " --out " + (dir_ / "out").string() + " --set initial.start=touchdown");
  expectBadInput(o, "short.yaml", "initial.start");
}

TEST_F(InputReliability, AHugeListIndexInSetIsBadInputNotALibraryException) {
  const Outcome o = runLgsim("run " + scenario() + " --out " + (dir_ / "out").string() +
                             " --set 'runway.segments[99999999999].condition=wet'");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("runway.segments[99999999999]"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("stoi"), std::string::npos) << o.output;
}

TEST_F(InputReliability, AnOutputFolderThatCannotBeCreatedIsBadInputBeforeTheRun) {
  // A path below a regular file can never be a folder.
  std::ofstream(dir_ / "a_file") << "x";
  const Outcome o = runLgsim("run " + scenario() + " --out " + (dir_ / "a_file" / "out").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_EQ(o.output.find("stop distance"), std::string::npos) << "the run went ahead: " << o.output;
}

TEST_F(InputReliability, AScenarioNameThatLeavesTheResultsFolderIsRefused) {
  for (const std::string name : {"../escape", "/tmp/abs", "a/b", "..", "caf\xc3\xa9"}) {
    const Outcome o = runLgsim("run " + scenario() + " --set 'name=" + name + "'");
    expectBadInput(o, "short.yaml", "name");
  }
}

TEST_F(InputReliability, AnAircraftThatCannotSlowDownIsBadInputAtLoadTime) {
  // Residual thrust that grows with speed (720 kN at 72 m/s) or a huge one at rest: the aircraft speeds up past v0,
  // where the load-time checks never looked (the run used to end with exit 1 on a negative main-gear load at 1.3 s),
  // or cannot reach the stop speed (found by the physical limit, without file or key).
  for (const std::string set : {"aircraft.thrust.slope_N_per_mps=1e4", "aircraft.thrust.at_rest_N=2e5"}) {
    const Outcome o = runLgsim("run " + scenario() + " --out " + (dir_ / "out").string() + " --set " + set);
    expectBadInput(o, "short.yaml", "key 'aircraft'");
    EXPECT_NE(o.output.find("cannot slow down"), std::string::npos) << o.output;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }
}

TEST_F(InputReliability, AGroundStartWithoutAnEquilibriumOnTheGearIsBadInputAtLoadTime) {
  // A CG 5 m high: at 72 m/s the lift and the chute pitch the aircraft nose up, the high CG shifts aft with the pitch
  // and the nose unloads faster than its strut extends, so the multibody trim has no root (followed in speed from
  // rest it is lost between 67.5 and 72 m/s). It used to be exit 1 after Newton's iteration ran to a NaN residual.
  // At 4 m the same models trim and run (the reduced model, which has no pitch, runs both).
  for (const std::string model : {"multibody", "multibody3d"}) {
    SCOPED_TRACE(model);
    const fs::path out = dir_ / ("out_" + model);
    const std::string run = "run " + scenario() + " --out " + out.string() + " --set model=" + model +
                            " --set aircraft.geometry.cg_height_m=";
    const Outcome bad = runLgsim(run + "5");
    expectBadInput(bad, "short.yaml", "key 'aircraft'");
    EXPECT_NE(bad.output.find("no quasi-static equilibrium"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("geometry.cg_height_m (5 m)"), std::string::npos) << bad.output;
    EXPECT_FALSE(fs::exists(out));
    const Outcome good = runLgsim(run + "4 --set end.time_max_s=0.2");
    EXPECT_EQ(good.exit_code, 0) << good.output;
  }
}

TEST_F(InputReliability, AnExplicitEmptyValueIsAnErrorNotTheDefault) {
  expectBadInput(runLgsim("run " + scenario("chute: {deploy_time_s: }\n") + " --out " + (dir_ / "o").string()),
                 "short.yaml:8", "chute.deploy_time_s");
  expectBadInput(runLgsim("run " + scenario() + " --out " + (dir_ / "o").string() + " --set chute.deploy_time_s="),
                 "--set chute.deploy_time_s", "chute.deploy_time_s");
  expectBadInput(runLgsim("run " + scenario("anti_skid:\n") + " --out " + (dir_ / "o").string()), "short.yaml:8",
                 "anti_skid");
}

TEST_F(InputReliability, ASecondYamlDocumentIsAnError) {
  const std::string f = scenario("---\nname: another\n");
  const Outcome o = runLgsim("run " + f + " --out " + (dir_ / "o").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("short.yaml:8"), std::string::npos) << o.output;  // the '---' line
}

TEST_F(InputReliability, NonFiniteTuningPenaltiesAreBadInput) {
  for (const std::string flag : {"--skid-penalty nan", "--lock-penalty inf", "--recovery-penalty nan"}) {
    const Outcome o = runLgsim("tune " + scenario() + " --particles 2 --iterations 1 --out " +
                               (dir_ / "tune").string() + " " + flag);
    EXPECT_EQ(o.exit_code, 2) << flag << ": " << o.output;
    EXPECT_FALSE(fs::exists(dir_ / "tune" / "best_gains.yaml")) << flag;
  }
}

TEST_F(InputReliability, AircraftDataOutOfRangeIsBadInputNamingTheKeyInItsOwnUnit) {
  // An aircraft lighter than its own gear, and a torque gain far out of range, in a copy of the reference file.
  const std::string reference = readFile(fs::path(LGSIM_SOURCE_DIR) / "models/aircraft/fighter_chute.yaml");
  {
    std::string text = reference;
    text.replace(text.find("mass_kg: 15000"), 14, "mass_kg: 200");
    std::ofstream(dir_ / "light.yaml") << text;
    const std::string f = scenario("", "light_aircraft");
    std::string s = readFile(f);
    s = std::regex_replace(s, std::regex("aircraft: .*"), "aircraft: " + (dir_ / "light.yaml").string());
    std::ofstream(f) << s;
    const Outcome o = runLgsim("run " + f + " --out " + (dir_ / "o").string() + " --set model=multibody");
    expectBadInput(o, "light.yaml:6", "mass_kg");
  }
  {
    std::string text = reference;
    text.replace(text.find("torque_gain_Nm_per_MPa: 2000"), 28, "torque_gain_Nm_per_MPa: 1e12");
    std::ofstream(dir_ / "gain.yaml") << text;
    const std::string f = scenario("", "gain_aircraft");
    std::string s = readFile(f);
    s = std::regex_replace(s, std::regex("aircraft: .*"), "aircraft: " + (dir_ / "gain.yaml").string());
    std::ofstream(f) << s;
    const Outcome o = runLgsim("run " + f + " --out " + (dir_ / "o").string());
    expectBadInput(o, "gain.yaml", "brake.torque_gain_Nm_per_MPa");
    // The range is stated in the key's unit (N m per MPa), not the field's (N m per Pa): (0, 1e+06].
    EXPECT_NE(o.output.find("1e+06]"), std::string::npos) << o.output;
  }
}

TEST_F(InputReliability, ARunReplacesItsFolderWholeAndAFailedRunLeavesThePreviousOneUntouched) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(runLgsim("run " + scenario() + " --out " + out.string()).exit_code, 0);
  const std::string first_summary = readFile(out / "summary.json");
  std::ofstream(out / "plots.png") << "stale";  // an old plot beside the data

  // A failed run (an observer far beyond its stable bandwidth at h = 1 ms diverges: numerical trouble,
  // exit 1) leaves the previous folder as it was.
  const Outcome failed =
      runLgsim("run " + scenario() + " --out " + out.string() + " --set controller.type=adrc --set controller.beta01=1e7");
  ASSERT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_EQ(readFile(out / "summary.json"), first_summary);
  EXPECT_TRUE(fs::exists(out / "plots.png"));
  // A successful rerun replaces the folder whole: no stale plot beside the new data, nothing partial left.
  ASSERT_EQ(runLgsim("run " + scenario() + " --out " + out.string() + " --set end.time_max_s=1").exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "plots.png"));
  EXPECT_NE(readFile(out / "summary.json"), first_summary);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

// Every command's own output is lgsim's: a second run into the same --out replaces it (before, robustness.* and a
// baseline tuning's best_controller.yaml were not on the list, and the rerun was refused as a folder of the user's).
TEST_F(InputReliability, EveryCommandRerunsIntoItsOwnOutputFolder) {
  const std::string short_run = scenario();
  const std::vector<std::string> commands = {
      "run " + short_run,
      "compare " + short_run + " --controllers oracle,pbm",
      "robustness " + short_run + " --samples 2 --model reduced --protection off --threads 1",
      "tune " + short_run + " --controller pbm --particles 2 --iterations 1 --one-tire-law --threads 1",
      "tune " + short_run + " --particles 2 --iterations 1 --one-tire-law --threads 1",
      "sweep " + short_run + " --samples 2 --vary 'initial.speed_mps=[60,70]' --threads 1",
  };
  int k = 0;
  for (const std::string& command : commands) {
    const fs::path out = dir_ / ("out" + std::to_string(k++));
    ASSERT_EQ(runLgsim(command + " --out " + out.string()).exit_code, 0) << command;
    const Outcome again = runLgsim(command + " --out " + out.string());
    EXPECT_EQ(again.exit_code, 0) << command << "\n" << again.output;
  }
}

TEST_F(InputReliability, AFolderOfTheUsersIsNeverReplaced) {
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "notes.txt") << "keep me";
  const Outcome o = runLgsim("run " + scenario() + " --out " + (dir_ / "mine").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_EQ(readFile(dir_ / "mine" / "notes.txt"), "keep me");
}

TEST_F(InputReliability, TuneOptionsThatDoNothingAreErrorsAndHelpShowsTheDefaults) {
  const std::string common = "tune " + scenario() + " --particles 2 --iterations 1 --out " + (dir_ / "t").string();
  EXPECT_EQ(runLgsim(common + " --seeds 3").exit_code, 2);  // --seeds without --compare-algorithms
  EXPECT_EQ(runLgsim(common + " --set controller.type=pid").exit_code, 2);  // tune tunes the ADRC
  EXPECT_EQ(runLgsim(common + " --refine-span 0.2").exit_code, 2);  // --refine-span without --refine-around
  const std::string pbm_file = (dir_ / "pbm.yaml").string();
  std::ofstream(pbm_file) << "type: pbm\n";
  const Outcome other_type = runLgsim(common + " --refine-around " + pbm_file);  // a PD+PBM file to refine an ADRC
  EXPECT_EQ(other_type.exit_code, 2) << other_type.output;
  EXPECT_NE(other_type.output.find("--refine-around"), std::string::npos) << other_type.output;
  EXPECT_EQ(runLgsim(common + " --refine-around " + (dir_ / "absent.yaml").string()).exit_code, 2);
  const std::string shipped = std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml";
  EXPECT_EQ(runLgsim(common + " --refine-around " + shipped + " --base-gains " + shipped).exit_code, 2);
  EXPECT_EQ(runLgsim(common + " --refine-around " + shipped + " --compensation printed").exit_code, 2);
  EXPECT_EQ(runLgsim(common + " --refine-around " + shipped + " --refine-span 5").exit_code, 2);  // out of range
  EXPECT_FALSE(fs::exists(dir_ / "t" / "best_gains.yaml"));
  EXPECT_EQ(runLgsim(common + " --bounds table3 --refine-around " + std::string(LGSIM_SOURCE_DIR) +
                     "/controller/gains/adrc_default.yaml").exit_code, 2);  // a refinement is a log10 box
  // The 3D model's two channels are not tuned: refused with one line before the swarm starts, nothing written.
  const Outcome three_d = runLgsim(common + " --set model=multibody3d");
  EXPECT_EQ(three_d.exit_code, 2) << three_d.output;
  EXPECT_NE(three_d.output.find("model multibody3d is not tunable"), std::string::npos) << three_d.output;
  EXPECT_FALSE(fs::exists(dir_ / "t" / "best_gains.yaml"));
  const Outcome help = runLgsim("tune --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("=30"), std::string::npos) << help.output;      // --particles default (preset default)
  EXPECT_NE(help.output.find("=improved"), std::string::npos) << help.output;
}

TEST_F(InputReliability, VersionIsPrinted) {
  const Outcome o = runLgsim("--version");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.output.find("lgsim "), std::string::npos) << o.output;
}

}  // namespace
}  // namespace lgsim
