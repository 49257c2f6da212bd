// The ADRC gains file (controller.gains_file; the PSO's best_gains.yaml): round trip, precedence, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "controller/adrc.hpp"
#include "controller/brake_system.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/io/adrc_gains_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/files.hpp"

namespace lgsim {
namespace {

std::filesystem::path tempDir() {
  auto d = std::filesystem::temp_directory_path() / ("lgsim_gains_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(d);
  return d;
}

TEST(AdrcGainsFile, WritesAndReadsBackEveryParameter) {
  AdrcParams p = AdrcParams{}.withGains({1234.5, 67.25, 890.0, 4.5e4, 2.5e5});
  p.compensation = AdrcCompensation::Printed;
  p.eso_feed = AdrcEsoFeed::SaturatedRate;
  p.b0_mode = AdrcB0Mode::Constant;
  p.b0_speed_mps = 33.0;
  p.measurement_td_h0_s = 0.004;
  p.measurement_td_r0 = 2.5e5;
  p.measurement_td_speed_mps = 20.0;
  const auto file = (tempDir() / "best_gains.yaml").string();
  writeAdrcGainsFile(file, p, "test");
  const AdrcParams q = loadAdrcGainsFile(file, AdrcParams{});
  EXPECT_EQ(q.gains(), p.gains());
  EXPECT_EQ(q.compensation, p.compensation);
  EXPECT_EQ(q.eso_feed, p.eso_feed);
  EXPECT_EQ(q.b0_mode, p.b0_mode);
  EXPECT_EQ(q.b0_speed_mps, p.b0_speed_mps);
  EXPECT_EQ(q.r0, p.r0);
  EXPECT_EQ(q.measurement_td_h0_s, p.measurement_td_h0_s);
  EXPECT_EQ(q.measurement_td_r0, p.measurement_td_r0);
  EXPECT_EQ(q.measurement_td_speed_mps, p.measurement_td_speed_mps);
}

TEST(AdrcGainsFile, UnknownKeyOrBadValueIsAnInputErrorNamingTheKey) {
  const auto dir = tempDir();
  {
    std::ofstream(dir / "bad_key.yaml") << "k1: 100\nk3: 5\n";
    std::ofstream(dir / "bad_value.yaml") << "k1: -100\n";
  }
  try {
    (void)loadAdrcGainsFile((dir / "bad_key.yaml").string(), AdrcParams{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("k3"), std::string::npos) << e.what();
  }
  try {
    (void)loadAdrcGainsFile((dir / "bad_value.yaml").string(), AdrcParams{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("k1"), std::string::npos) << e.what();
  }
}

TEST(AdrcGainsFile, ScenarioLoadsItRelativeToItselfAndItsOwnKeysWin) {
  const auto dir = tempDir();
  writeAdrcGainsFile((dir / "gains.yaml").string(), AdrcParams{}.withGains({111.0, 22.0, 333.0, 4.4e4, 5.5e5}));
  // A scenario file of the test's own beside the gains file (relative paths are the subject).
  std::ofstream(dir / "scenario.yaml") << test::scenarioYaml(
      "dry", "runway: {segments: [{from_m: 0, condition: dry}]}\ncontroller: {type: oracle, sample_time_s: 0.001}\n");
  const Scenario sc = loadScenarioFile((dir / "scenario.yaml").string(),
                                       {"controller.type=adrc", "controller.gains_file=gains.yaml", "controller.k2=7"});
  const auto ctl = makeController(sc.brakes.controller, sc.brakes.context());
  const auto& adrc = dynamic_cast<const AdrcController&>(*ctl);
  EXPECT_EQ(adrc.params().k1, 111.0);
  EXPECT_EQ(adrc.params().k2, 7.0);
  EXPECT_EQ(adrc.params().beta03, 5.5e5);
  EXPECT_THROW((void)loadScenarioFile((dir / "scenario.yaml").string(),
                                      {"controller.type=adrc", "controller.gains_file=missing.yaml"}),
               InputError);
}

// A checkpoint fingerprints Scenario::input_files: every file the loader read must be there (the aircraft file, the
// gains file wherever it was named), absolute and normal, and a file an override replaced must not.
TEST(AdrcGainsFile, ScenarioRecordsEveryFileItReadsAndOnlyThose) {
  const auto dir = tempDir();
  std::filesystem::create_directories(dir / "sub");
  writeAdrcGainsFile((dir / "gains.yaml").string(), AdrcParams{});
  writeAdrcGainsFile((dir / "other_gains.yaml").string(), AdrcParams{});
  std::filesystem::copy_file(test::referenceAircraftFile(), dir / "aircraft.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(test::referenceAircraftFile(), dir / "other_aircraft.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "scenario.yaml") << "name: files\naircraft: sub/../aircraft.yaml\ninitial: {speed_mps: 72}\n"
                                          "runway: {segments: [{from_m: 0, condition: dry}]}\n"
                                          "controller: {type: adrc, gains_file: sub/../gains.yaml}\n";
  const std::string scenario = (dir / "scenario.yaml").string();
  const auto abs = [&](const std::string& name) { return std::filesystem::absolute(dir / name).lexically_normal().string(); };

  EXPECT_EQ(loadScenarioFile(scenario).input_files,
            (std::vector<std::string>{abs("scenario.yaml"), abs("aircraft.yaml"), abs("gains.yaml")}));
  // --set: the files named there, not the ones they replace.
  EXPECT_EQ(loadScenarioFile(scenario, {"controller.gains_file=other_gains.yaml", "aircraft=other_aircraft.yaml"}).input_files,
            (std::vector<std::string>{abs("scenario.yaml"), abs("other_aircraft.yaml"), abs("other_gains.yaml")}));
  // A controller without a gains file reads none.
  EXPECT_EQ(loadScenarioFile(scenario, {"controller={type: oracle}"}).input_files,
            (std::vector<std::string>{abs("scenario.yaml"), abs("aircraft.yaml")}));
}

}  // namespace
}  // namespace lgsim
