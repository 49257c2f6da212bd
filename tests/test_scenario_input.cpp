// Bad input: every case exits with code 2 and one line naming the file, the line and the key, and
// leaves no output that looks complete. Runs the real executable, as a user would.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Outcome runLgsim(const std::string& args) {
  const std::string cmd = std::string(LGSIM_EXE) + " " + args + " 2>&1";
  Outcome o;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) o.output += buf.data();
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgsim_bad_input_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A valid scenario with one line replaced: `line` (1-based) of the base text becomes `replacement`.
  std::string writeScenario(const std::string& text) {
    const fs::path p = dir_ / "scenario.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string base() const {
    return "name: bad\n"                                                              // 1
           "aircraft: " + std::string(LGSIM_SOURCE_DIR) + "/models/aircraft/fighter_chute.yaml\n"  // 2
           "model: reduced\n"                                                          // 3
           "initial: {speed_mps: 72}\n"                                                // 4
           "runway:\n"                                                                 // 5
           "  segments:\n"                                                             // 6
           "    - {from_m: 0, condition: dry}\n"                                       // 7
           "    - {from_m: 300, condition: wet}\n"                                     // 8
           "controller: {type: oracle, slip_ref: 0.1}\n"                               // 9
           "end: {speed_mps: 7, time_max_s: 120}\n";                                   // 10
  }
  std::string withLine(int line, const std::string& replacement) const {
    std::string text = base();
    std::size_t start = 0;
    for (int i = 1; i < line; ++i) start = text.find('\n', start) + 1;
    const std::size_t end = text.find('\n', start);
    return text.replace(start, end - start, replacement);
  }
  void expectBadInput(const Outcome& o, const std::string& must_contain) {
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_NE(o.output.find(must_contain), std::string::npos) << "message: " << o.output;
    // One line.
    EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << o.output;
    // Nothing left behind that looks complete.
    EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
    EXPECT_FALSE(fs::exists(dir_ / "out" / "timeseries.csv"));
  }
  std::string run(const std::string& scenario, const std::string& extra = "") {
    return scenario + " --out " + (dir_ / "out").string() + " " + extra;
  }

  fs::path dir_;
};

TEST_F(BadInput, TheValidBaseRuns) {
  const Outcome o = runLgsim("run " + run(writeScenario(base())));
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(BadInput, MalformedYamlNamesTheLine) {
  const std::string f = writeScenario(withLine(4, "initial: {speed_mps: 72"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:");
}

TEST_F(BadInput, UnknownKeyIsNamedWithItsLine) {
  const std::string f = writeScenario(withLine(9, "controller: {type: oracle, slip_rf: 0.1}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:9: key 'controller.slip_rf': unknown key");
}

TEST_F(BadInput, SlipRefAboveOne) {
  const std::string f = writeScenario(withLine(9, "controller: {type: oracle, slip_ref: 1.5}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:9: key 'controller.slip_ref'");
}

TEST_F(BadInput, OracleSlipTargetOutOfRangeOrWithTheMargin) {
  const std::string f = writeScenario(withLine(9, "controller: {type: oracle, slip_target: 0.01}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:9: key 'controller.slip_target'");
  const std::string n = writeScenario(withLine(9, "controller: {type: oracle, slip_target: -0.1}"));
  expectBadInput(runLgsim("run " + run(n)), "scenario.yaml:9: key 'controller.slip_target'");
  const std::string both = writeScenario(withLine(9, "controller: {type: oracle, slip_target: 0.1, slip_margin: 0.02}"));
  expectBadInput(runLgsim("run " + run(both)), "scenario.yaml:9: key 'controller.slip_margin': cannot be used with slip_target");
}

TEST_F(BadInput, ControllerWheelRadiusTooSmallAndTaperOutOfRange) {
  const std::string f = writeScenario(withLine(9, "controller: {type: oracle, slip_ref: 0.1, wheel_radius_m: 0.01}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:9: key 'controller.wheel_radius_m'");
  const std::string n = writeScenario(withLine(9, "controller: {type: oracle, slip_ref: 0.1, wheel_radius_m: -0.35}"));
  expectBadInput(runLgsim("run " + run(n)), "scenario.yaml:9: key 'controller.wheel_radius_m'");
  const std::string g = writeScenario(withLine(9, "controller: {type: oracle, slip_ref: 0.1, slip_ref_taper_speed_mps: -1}"));
  expectBadInput(runLgsim("run " + run(g)), "scenario.yaml:9: key 'controller.slip_ref_taper_speed_mps'");
}

TEST_F(BadInput, SegmentsOutOfOrder) {
  // No segment names a side: the messages speak of the runway's one list, as before runways had sides.
  const std::string f = writeScenario(withLine(8, "    - {from_m: 0, condition: wet}"));
  expectBadInput(runLgsim("run " + run(f)),
                 "scenario.yaml:8: key 'runway.segments[1].from_m': segments must be in increasing order of their start");
  EXPECT_EQ(runLgsim("run " + run(f)).output.find("side"), std::string::npos);
  const std::string g = writeScenario(withLine(7, "    - {from_m: 5, condition: dry}"));
  const Outcome o = runLgsim("run " + run(g));
  expectBadInput(o, "scenario.yaml:7: key 'runway.segments[0].from_m': the first segment must start at 0");
  EXPECT_EQ(o.output.find("side"), std::string::npos) << o.output;
}

TEST_F(BadInput, ASplitMuRunwayNeedsTheThreeDModel) {
  // Dry left, ice right, then wet on both from 300 m.
  const std::string f = writeScenario(
      withLine(7, "    - {from_m: 0, condition: dry, side: left}\n    - {from_m: 0, condition: ice, side: right}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:7: key 'runway.segments[0].side': the left and right sides "
                                            "differ from 0 m on: a split-mu runway needs model: multibody3d");
  // From 300 m on only.
  const std::string g = writeScenario(withLine(8, "    - {from_m: 300, condition: wet, side: right}"));
  expectBadInput(runLgsim("run " + run(g, "--set model=multibody")),
                 "scenario.yaml:8: key 'runway.segments[1].side': the left and right sides differ from 300 m on");
}

TEST_F(BadInput, EachSideNeedsItsSegments) {
  std::string text = withLine(7, "    - {from_m: 0, condition: dry, side: left}");
  const std::string f = writeScenario(text);
  expectBadInput(runLgsim("run " + run(f)), "key 'runway.segments[1].from_m': the right side's first segment must start at 0");
  const std::string g = writeScenario(withLine(8, "    - {from_m: 300, condition: wet, side: left}"));
  expectBadInput(runLgsim("run " + run(g, "--set runway.segments[0].side=left")), "no segment covers the right side");
}

TEST_F(BadInput, ChannelsOtherThanIndependentNeedTheThreeDModel) {
  const std::string f = writeScenario(withLine(10, "end: {speed_mps: 7, time_max_s: 120}\nanti_skid: {channels: low_select}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:11: key 'anti_skid.channels': channels: low_select needs model: multibody3d");
}

TEST_F(BadInput, AYawLimitRateOnlyWithYawLimitedChannels) {
  const std::string f = writeScenario(withLine(10, "end: {speed_mps: 7}\nanti_skid: {yaw_limit_rate_MPa_per_s: 3}"));
  expectBadInput(runLgsim("run " + run(f, "--set model=multibody3d")),
                 "key 'anti_skid.yaw_limit_rate_MPa_per_s': only applies to channels: yaw_limited");
  const std::string g = writeScenario(withLine(10, "end: {speed_mps: 7}\nanti_skid: {channels: yaw_limited, yaw_limit_rate_MPa_per_s: 0}"));
  expectBadInput(runLgsim("run " + run(g, "--set model=multibody3d")), "key 'anti_skid.yaw_limit_rate_MPa_per_s'");
}

TEST_F(BadInput, SidePressuresThatDifferNeedTheThreeDModel) {
  const std::string f = writeScenario(withLine(9, "controller: {type: constant_pressure, pressure_MPa: 4, right_MPa: 6}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:9: key 'controller.right_MPa': left and right commands that differ need model: multibody3d");
}

TEST_F(BadInput, TheSidePressureErrorNamesTheSideThatDiffers) {
  // Both sides given (pressure_MPa not needed then) and the right one differs from the left: right_MPa is named.
  const std::string f = writeScenario(withLine(9, "controller: {type: constant_pressure, left_MPa: 4, right_MPa: 6}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:9: key 'controller.right_MPa': left and right commands that differ");
  const std::string g = writeScenario(withLine(9, "controller: {type: constant_pressure, pressure_MPa: 4, left_MPa: 6}"));
  expectBadInput(runLgsim("run " + run(g)), "scenario.yaml:9: key 'controller.left_MPa': left and right commands that differ");
}

TEST_F(BadInput, APressureBesideBothSidePressuresIsRefused) {
  // It would command nothing: each wheel has its own.
  const std::string f = writeScenario(withLine(9, "controller: {type: constant_pressure, pressure_MPa: 5, left_MPa: 4, right_MPa: 4}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:9: key 'controller.pressure_MPa': does nothing when both");
  // With one side only it is still required (the other side's command).
  const std::string g = writeScenario(withLine(9, "controller: {type: constant_pressure, left_MPa: 4}"));
  expectBadInput(runLgsim("run " + run(g)), "scenario.yaml:9: key 'controller.pressure_MPa'");
}

TEST_F(BadInput, AHalfWidthOnlyWithTheThreeDModelAndWiderThanHalfTheTrack) {
  // The planar models never leave the centreline: the key would be read by nothing.
  const std::string f = writeScenario(withLine(5, "runway:\n  half_width_m: 30"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:6: key 'runway.half_width_m': only applies to model: multibody3d");
  // The main wheels are 1.2 m either side of the centreline: a half width of 1.2 m puts them on the edge.
  const std::string g = writeScenario(withLine(5, "runway:\n  half_width_m: 1.2"));
  expectBadInput(runLgsim("run " + run(g, "--set model=multibody3d")),
                 "scenario.yaml:6: key 'runway.half_width_m': must be > 1.2 m, half the aircraft's main-gear track");
  // The bound is the aircraft's track, not spec 12's 2.4 m: a 4 m track needs more than 2 m.
  const std::string h = writeScenario(withLine(5, "runway:\n  half_width_m: 1.5"));
  expectBadInput(runLgsim("run " + run(h, "--set model=multibody3d --set aircraft.geometry.main_gear_track_m=4")),
                 "scenario.yaml:6: key 'runway.half_width_m': must be > 2 m");
  // The planar models roll on the centreline: their runway has no edge to check against any track.
  const std::string planar = writeScenario(base());
  EXPECT_EQ(runLgsim("run " + run(planar, "--set aircraft.geometry.main_gear_track_m=50")).exit_code, 0);
}

TEST_F(BadInput, PilotSteeringNeedsTheThreeDModelAndItsKeysThePilot) {
  const std::string f = writeScenario(withLine(10, "end: {speed_mps: 7}\nnose_steering: {mode: pilot}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:11: key 'nose_steering.mode': mode: pilot needs model: multibody3d");
  const std::string g = writeScenario(withLine(10, "end: {speed_mps: 7}\nnose_steering: {heading_gain: 0.5}"));
  expectBadInput(runLgsim("run " + run(g, "--set model=multibody3d")),
                 "key 'nose_steering.heading_gain': only applies to mode: pilot");
  const std::string h = writeScenario(withLine(10, "end: {speed_mps: 7}\nnose_steering: {mode: pilot, max_angle_deg: 95}"));
  expectBadInput(runLgsim("run " + run(h, "--set model=multibody3d")), "key 'nose_steering.max_angle_deg': max_angle_deg = 95 is out of range (0, 90)");
}

TEST_F(BadInput, UnknownRunwayCondition) {
  const std::string f = writeScenario(withLine(8, "    - {from_m: 300, condition: slush}"));
  expectBadInput(runLgsim("run " + run(f)), "key 'runway.segments[1].condition'");
}

TEST_F(BadInput, MissingScenarioFile) {
  expectBadInput(runLgsim("run " + run((dir_ / "nope.yaml").string())), "nope.yaml: cannot open file");
}

TEST_F(BadInput, MissingAircraftFile) {
  const std::string f = writeScenario(withLine(2, "aircraft: no_such_aircraft.yaml"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:2: key 'aircraft'");
}

TEST_F(BadInput, NegativeMassInTheAircraftFile) {
  std::ifstream in(std::string(LGSIM_SOURCE_DIR) + "/models/aircraft/fighter_chute.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("mass_kg: 15000");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "mass_kg: -15000");
  const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + 1;
  std::ofstream(dir_ / "aircraft.yaml") << text;
  const std::string f = writeScenario(withLine(2, "aircraft: aircraft.yaml"));
  expectBadInput(runLgsim("run " + run(f)), "aircraft.yaml:" + std::to_string(line) + ": key 'mass_kg'");
}

TEST_F(BadInput, OverrideOfAnUnknownKeyIsNamed) {
  const std::string f = writeScenario(base());
  expectBadInput(runLgsim("run " + run(f, "--set controller.gain=3")), "--set controller.gain");
}

TEST_F(BadInput, OverrideOutOfRange) {
  const std::string f = writeScenario(base());
  expectBadInput(runLgsim("run " + run(f, "--set initial.speed_mps=-5")), "key 'initial.speed_mps'");
}

TEST_F(BadInput, OverridePastTheEndOfAList) {
  const std::string f = writeScenario(base());
  expectBadInput(runLgsim("run " + run(f, "--set runway.segments[5].condition=ice")), "runway.segments[5]");
}

TEST_F(BadInput, ImpossibleEndSpeed) {
  const std::string f = writeScenario(withLine(10, "end: {speed_mps: 80}"));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:10: key 'end.speed_mps'");
}

TEST_F(BadInput, DuplicateKeyIsNamedWithTheLineOfTheSecond) {
  const std::string f = writeScenario(base() + "name: again\n");
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:11: key 'name': duplicate key");
}

TEST_F(BadInput, AFolderGivenAsScenarioOrAircraft) {
  expectBadInput(runLgsim("run " + run(dir_.string())), "not a file");
  const std::string f = writeScenario(withLine(2, "aircraft: " + dir_.string()));
  expectBadInput(runLgsim("run " + run(f)), "scenario.yaml:2: key 'aircraft'");
}

TEST_F(BadInput, AnItemCreatedByAnOverrideIsNamedByThatOverride) {
  const std::string f = writeScenario(base());
  expectBadInput(runLgsim("run " + run(f, "--set runway.segments[2].condition=wet")), "(--set runway.segments[2].condition)");
}

TEST_F(BadInput, NegativeTuningSeed) {
  const std::string f = writeScenario(base());
  expectBadInput(runLgsim("tune " + f + " --seed -1 --out " + (dir_ / "out").string()), "--seed");
}

TEST_F(BadInput, OverridesChangeTheRun) {
  // --set is not only checked: it changes the scenario (a wet first segment brakes less).
  const std::string f = writeScenario(base());
  ASSERT_EQ(runLgsim("run " + run(f, "--set runway.segments[0].condition=wet")).exit_code, 0);
  std::ifstream s(dir_ / "out" / "summary.json");
  std::string text((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("\"stop_distance_m\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stod(text.substr(at + 19)), 600.0);  // wet physical limit 675.8 m; dry would be ~430 m
}

TEST_F(BadInput, AListElementIsAddressedWithADottedIndexToo) {
  // segments.0 is segments[0]: the wet first segment brakes less, as in OverridesChangeTheRun.
  const std::string f = writeScenario(base());
  ASSERT_EQ(runLgsim("run " + run(f, "--set runway.segments.0.condition=wet")).exit_code, 0);
  std::ifstream s(dir_ / "out" / "summary.json");
  std::string text((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("\"stop_distance_m\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stod(text.substr(at + 19)), 600.0);
}

TEST_F(BadInput, AKeyBelowAListSaysHowToAddressAnElement) {
  const std::string f = writeScenario(base());
  expectBadInput(runLgsim("run " + run(f, "--set runway.segments.from_m=5")),
                 "'runway.segments' is a list: address its elements as runway.segments[0].from_m");
  expectBadInput(runLgsim("run " + run(f, "--set initial.speed_mps.x=1")),
                 "'initial.speed_mps' holds a value (72), not a mapping of keys, so it has no key 'x'");
  expectBadInput(runLgsim("run " + run(f, "--set initial[0]=1")), "'initial' is not a list");
}

// --set aircraft.<path>=value overrides a key of the aircraft file, checked like the file's own keys.
TEST_F(BadInput, AnAircraftKeyIsSetThroughAircraftAndCheckedLikeTheFile) {
  const std::string f = writeScenario(base());
  expectBadInput(runLgsim("run " + run(f, "--set aircraft.gear.main.tire.damping_Nspm=-1")),
                 "fighter_chute.yaml (--set aircraft.gear.main.tire.damping_Nspm): key 'gear.main.tire.damping_Nspm'");
  expectBadInput(runLgsim("run " + run(f, "--set aircraft.gear.main.tire.bogus=1")),
                 "(--set aircraft.gear.main.tire.bogus): key 'gear.main.tire.bogus': unknown key");
  expectBadInput(runLgsim("run " + run(f, "--set aircraft.mass_kg=heavy")), "(--set aircraft.mass_kg): key 'mass_kg'");
  expectBadInput(runLgsim("run " + run(f, "--set aircraft.gear.main.tire.stiffness_Npm.x=1")),
                 "'aircraft.gear.main.tire.stiffness_Npm' holds a value");
  // Written without the prefix, the key is not the scenario's: the message says where it belongs.
  expectBadInput(runLgsim("run " + run(f, "--set gear.main.tire.damping_Nspm=1")),
                 "key 'gear': unknown key of a scenario: it is a key of the aircraft file (set it there, or with "
                 "--set aircraft.gear.<key>=value)");
}

TEST_F(BadInput, AnAircraftOverrideRunsAsTheEditedFileDoes) {
  std::ifstream in(std::string(LGSIM_SOURCE_DIR) + "/models/aircraft/fighter_chute.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("mass_kg: 15000");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "mass_kg: 12500");
  std::ofstream(dir_ / "aircraft.yaml") << text;
  auto stopDistance = [this](const std::string& scenario, const std::string& extra) {
    const Outcome o = runLgsim("run " + run(scenario, extra));
    EXPECT_EQ(o.exit_code, 0) << o.output;
    std::ifstream s(dir_ / "out" / "summary.json");
    std::string summary((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
    const std::size_t key = summary.find("\"stop_distance_m\": ");
    return key == std::string::npos ? std::string() : summary.substr(key, summary.find(',', key) - key);
  };
  const std::string overridden = stopDistance(writeScenario(base()), "--set aircraft.mass_kg=12500");
  const std::string nominal = stopDistance(writeScenario(base()), "");
  const std::string edited = stopDistance(writeScenario(withLine(2, "aircraft: aircraft.yaml")), "");
  ASSERT_FALSE(overridden.empty());
  EXPECT_EQ(overridden, edited);
  EXPECT_NE(overridden, nominal);
}

}  // namespace
