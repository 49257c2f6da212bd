// The anti-skid channels of a model that brakes its main wheels apart (spec 12): the combiner's closed forms
// (independent, low-select, yaw-limited), the channelled brake system against the one-channel one, the per-wheel
// constant pressure, and the scenario keys that the planar models refuse.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "controller/brake_system.hpp"
#include "controller/channel_combiner.hpp"
#include "controller/channelled_brake_system.hpp"
#include "gear_dynamics/errors.hpp"
#include "models/reduced_model.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

constexpr double kH = 1e-3;  // the anti-skid's sample period [s]

TEST(ChannelCombiner, IndependentPassesTheCommandsThrough) {
  ChannelCombiner c({ChannelMode::Independent, 5e6}, kH, 2);
  EXPECT_EQ(c.combine({1e6, 7e6}), (std::vector<double>{1e6, 7e6}));
  EXPECT_EQ(c.combine({9e6, 0.0}), (std::vector<double>{9e6, 0.0}));
}

TEST(ChannelCombiner, LowSelectGivesEveryWheelTheLowestCommand) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> p(0.0, 10e6);
  for (int n : {1, 2, 3}) {
    ChannelCombiner c({ChannelMode::LowSelect, 5e6}, kH, n);
    for (int k = 0; k < 200; ++k) {
      std::vector<double> cmd(static_cast<std::size_t>(n));
      for (double& x : cmd) x = p(rng);
      const double lowest = *std::min_element(cmd.begin(), cmd.end());
      for (double applied : c.combine(cmd)) EXPECT_EQ(applied, lowest);
    }
  }
}

TEST(ChannelCombiner, YawLimitedDifferenceGrowsAtExactlyTheRateAndFallsAtOnce) {
  const double rate = 5e6;  // 5 MPa/s: 5 kPa per 1 ms sample
  ChannelCombiner c({ChannelMode::YawLimited, rate}, kH, 2);
  // The right wheel asks 6 MPa more than the left from the first sample on: the left keeps its command, the right's
  // excess grows by rate h per sample until it reaches 6 MPa (1.2 s), then follows the command.
  const double left = 2e6, right = 8e6;
  for (int k = 1; k <= 1300; ++k) {
    const std::vector<double> applied = c.combine({left, right});
    EXPECT_EQ(applied[0], left);
    EXPECT_NEAR(applied[1] - left, std::min(k * rate * kH, right - left), 1e-6) << k;
  }
  // The difference falls at once: to 1 MPa.
  std::vector<double> applied = c.combine({left, left + 1e6});
  EXPECT_EQ(applied[0], left);
  EXPECT_DOUBLE_EQ(applied[1], left + 1e6);
  // ... and grows again from there at the rate.
  applied = c.combine({left, right});
  EXPECT_NEAR(applied[1] - left, 1e6 + rate * kH, 1e-6);
  // The sides swap: the new high side starts from no excess, the new low side gets its own command at once.
  applied = c.combine({right, left});
  EXPECT_EQ(applied[1], left);
  EXPECT_NEAR(applied[0], left + rate * kH, 1e-6);
  // Both commands falling together is not a difference: each gets its own.
  c.reset();
  applied = c.combine({3e6, 3e6});
  EXPECT_EQ(applied, (std::vector<double>{3e6, 3e6}));
}

TEST(ChannelCombiner, YawLimitedNeverRaisesAWheelAndNeverTheLowerOne) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> p(0.0, 10e6);
  std::bernoulli_distribution jump(0.05);
  const double rate = 5e6;
  for (int n : {2, 3}) {
    ChannelCombiner c({ChannelMode::YawLimited, rate}, kH, n);
    std::vector<double> cmd(static_cast<std::size_t>(n), 5e6), previous_excess(static_cast<std::size_t>(n), 0.0);
    for (int k = 0; k < 5000; ++k) {
      for (double& x : cmd)
        if (jump(rng)) x = p(rng);
      const std::vector<double> applied = c.combine(cmd);
      const double lowest = *std::min_element(cmd.begin(), cmd.end());
      for (std::size_t i = 0; i < cmd.size(); ++i) {
        EXPECT_LE(applied[i], cmd[i]);    // never more than the channel asked
        EXPECT_GE(applied[i], lowest);    // never below the lowest command
        if (cmd[i] == lowest) EXPECT_EQ(applied[i], cmd[i]);  // the lower side untouched
        const double excess = applied[i] - lowest;
        EXPECT_LE(excess - previous_excess[i], rate * kH * (1.0 + 1e-9) + 1e-6);
        previous_excess[i] = excess;
      }
    }
  }
}

TEST(ChannelCombiner, ParamsAreChecked) {
  ChannelCombinerParams p{ChannelMode::YawLimited, 0.0};
  try {
    p.validate();
    ADD_FAILURE() << "a zero rate passed";
  } catch (const FieldRangeError& e) {
    EXPECT_EQ(e.field(), "yaw_limit_rate_Pa_per_s");
  }
  EXPECT_THROW(ChannelCombiner(ChannelCombinerParams{}, kH, 0), std::invalid_argument);
  ChannelCombiner c(ChannelCombinerParams{}, kH, 2);
  EXPECT_THROW((void)c.combine({1.0}), std::invalid_argument);
  EXPECT_EQ(channelModeName(ChannelMode::YawLimited), "yaw_limited");
}

/// The true states an ADRC-braked reduced run on wet hands its port: a realistic sequence (skids, recoveries).
std::vector<PlantTruth> recordedTruths(const Scenario& sc) {
  AntiSkidBrakeSystem brakes = assembleBrakeSystem(sc.brakes);
  LandingSetup setup = sc.setup;
  setup.end.time_max_s = 3.0;
  const RunRecord rec = ReducedModel().run(setup, brakes);
  std::vector<PlantTruth> truths;
  for (const ControlSample& c : rec.control) {
    PlantTruth t;
    t.t_s = c.t_s;
    t.wheel_x_m = c.wheel_x_m;
    t.speed_mps = c.hub_speed_mps;
    t.wheel_omega_radps = c.wheel_omega_radps;
    t.rolling_radius_m = c.rolling_radius_m;
    t.main_load_per_wheel_N = c.Fz_main_N;
    t.slip = c.slip;
    t.brake_pressure_Pa = c.brake_pressure_Pa;
    t.force_slip = c.force_slip;
    t.friction_coefficient = c.mu;
    t.runway = &sc.setup.runway;
    truths.push_back(t);
  }
  return truths;
}

TEST(ChannelledBrakeSystem, IndependentChannelsOnIdenticalTruthsGiveTheOneChannelCommands) {
  // A deliberately bad bang-bang on ice (release only at slip 0.9) locks the wheel again and again, so the
  // locked-wheel protection (release at 0.5) fires: the counters below are compared on counts that are not 0.
  BangBangParams late;
  late.release_slip = 0.9;
  late.reapply_slip = 0.8;
  const std::vector<std::pair<Scenario, bool>> cases = {
      {test::with(test::landingOn("wet"), test::adrc()), false},
      {test::with(test::landingOn("wet"), test::controller(OracleParams{})), false},
      {test::with(test::landingOn("wet"), test::controller(BangBangParams{})), false},
      {test::with(test::landingOn("ice"), test::controller(late)), true}};
  for (const auto& [sc, protection_fires] : cases) {
    const ControllerConfig& controller = sc.brakes.controller;
    const std::vector<PlantTruth> truths = recordedTruths(sc);
    ASSERT_GT(truths.size(), 1000u);
    AntiSkidBrakeSystem single = assembleBrakeSystem(sc.brakes);
    ChannelledBrakeSystem two = assembleChannelledBrakeSystem(sc.brakes, 2);
    EXPECT_EQ(two.channelCount(), 2);
    EXPECT_EQ(two.samplePeriod(), single.samplePeriod());
    const double pilot = sc.setup.pilot_pressure_Pa;
    single.reset(truths[0], pilot, true);
    two.resetChannels({truths[0], truths[0]}, pilot, true);
    bool some_release = false;
    for (std::size_t k = 1; k < truths.size(); ++k) {
      const double one = single.sample(truths[k], pilot);
      const std::vector<double> both = two.sampleChannels({truths[k], truths[k]}, pilot);
      ASSERT_EQ(both.size(), 2u);
      ASSERT_EQ(both[0], one) << controller.type() << " at sample " << k;
      ASSERT_EQ(both[1], one) << controller.type() << " at sample " << k;
      some_release = some_release || one < pilot;
    }
    EXPECT_TRUE(some_release) << controller.type();  // the anti-skid acted: the comparison saw more than a constant
    // Counters: the sum under the one-channel name, each channel's own beside it.
    const BrakePort& port = two;
    const long activations = single.counters().at(0).count;
    const double released = single.durations().at(0).seconds;
    if (protection_fires) {
      EXPECT_GT(activations, 0) << controller.type();
      EXPECT_GT(released, 0.0) << controller.type();
    }
    const std::vector<BrakePortCounter> counters = port.counters();
    ASSERT_EQ(counters.size(), 3u);
    EXPECT_EQ(counters[0].name, "protection_activations");
    EXPECT_EQ(counters[0].count, 2 * activations);
    EXPECT_EQ(counters[1].name, "protection_activations_left");
    EXPECT_EQ(counters[1].count, activations);
    EXPECT_EQ(counters[2].name, "protection_activations_right");
    EXPECT_EQ(counters[2].count, activations);
    const std::vector<BrakePortDuration> durations = port.durations();
    ASSERT_EQ(durations.size(), 3u);
    EXPECT_EQ(durations[0].name, "protection_released_s");
    EXPECT_DOUBLE_EQ(durations[0].seconds, 2.0 * released);
    EXPECT_EQ(durations[1].name, "protection_released_left_s");
    EXPECT_DOUBLE_EQ(durations[1].seconds, released);
    EXPECT_EQ(durations[2].name, "protection_released_right_s");
    EXPECT_DOUBLE_EQ(durations[2].seconds, released);
  }
}

TEST(ChannelledBrakeSystem, LowSelectAppliesTheLowerWheelsCommandToBoth) {
  // The left wheel's truths from a wet run, the right wheel's from a dry run: each channel's bang-bang asks for its own,
  // low-select applies the lower of the two (the independent pair shows what each asked).
  const Scenario wet = test::with(test::landingOn("wet"), test::controller(BangBangParams{}));
  const Scenario dry = test::with(test::landingOn("dry"), test::controller(BangBangParams{}));
  const std::vector<PlantTruth> left = recordedTruths(wet), right = recordedTruths(dry);
  const std::size_t n = std::min(left.size(), right.size());
  BrakeSystemSpec spec = wet.brakes;
  ChannelledBrakeSystem independent = assembleChannelledBrakeSystem(spec, 2);
  spec.channels.mode = ChannelMode::LowSelect;
  ChannelledBrakeSystem low = assembleChannelledBrakeSystem(spec, 2);
  const double pilot = wet.setup.pilot_pressure_Pa;
  independent.resetChannels({left[0], right[0]}, pilot, true);
  low.resetChannels({left[0], right[0]}, pilot, true);
  int differing = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const std::vector<double> own = independent.sampleChannels({left[k], right[k]}, pilot);
    const std::vector<double> both = low.sampleChannels({left[k], right[k]}, pilot);
    const double lower = std::min(own[0], own[1]);
    ASSERT_EQ(both[0], lower) << k;
    ASSERT_EQ(both[1], lower) << k;
    differing += own[0] != own[1];
  }
  EXPECT_GT(differing, 10);
}

TEST(ChannelledBrakeSystem, OneChannelCallsAreProgrammingErrors) {
  const Scenario sc = test::landingOn("wet");
  ChannelledBrakeSystem two = assembleChannelledBrakeSystem(sc.brakes, 2);
  BrakePort& port = two;
  PlantTruth t;
  t.runway = &sc.setup.runway;
  EXPECT_THROW(port.reset(t, 1e7, true), std::logic_error);
  EXPECT_THROW((void)port.sample(t, 1e7), std::logic_error);
  EXPECT_THROW(port.resetChannels({t}, 1e7, true), std::invalid_argument);
}

TEST(ConstantPressure, EachChannelTakesItsOwnSidesCommand) {
  Scenario sc = test::landingOn("dry");
  ConstantPressureParams p{4e6};
  p.left_Pa = 2e6;
  p.right_Pa = 6e6;
  sc.brakes.controller = test::controller(p);
  ChannelledBrakeSystem two = assembleChannelledBrakeSystem(sc.brakes, 2);
  PlantTruth t;
  t.speed_mps = 60.0;
  t.wheel_omega_radps = 60.0 * 0.9 / 0.35;
  t.rolling_radius_m = 0.35;
  t.runway = &sc.setup.runway;
  two.resetChannels({t, t}, 10e6, true);
  EXPECT_EQ(two.sampleChannels({t, t}, 10e6), (std::vector<double>{2e6, 6e6}));
  // One side given: the other takes pressure_MPa. The lumped channel takes the common command, and refuses two.
  ConstantPressureParams one{4e6};
  one.right_Pa = 6e6;
  EXPECT_EQ(one.pressureFor(kLeftChannel), 4e6);
  EXPECT_EQ(one.pressureFor(kRightChannel), 6e6);
  EXPECT_THROW((void)one.pressureFor(kLumpedChannel), std::invalid_argument);
  ConstantPressureParams same{4e6};
  same.left_Pa = 3e6;
  same.right_Pa = 3e6;
  EXPECT_FALSE(same.sidesDiffer());
  EXPECT_EQ(same.pressureFor(kLumpedChannel), 3e6);
  EXPECT_EQ(ConstantPressureParams{4e6}.pressureFor(kLumpedChannel), 4e6);
}

TEST(ThreeDScenarioKeys, LandInTheScenarioForTheThreeDModel) {
  const test::TempDir dir("lgsim_3d_keys");
  const std::string file = dir.write(
      "split.yaml", test::scenarioYaml("split", "model: multibody3d\n"
                                                "runway:\n"
                                                "  half_width_m: 30\n"
                                                "  segments:\n"
                                                "    - {from_m: 0, condition: dry}\n"
                                                "    - {from_m: 200, condition: ice, side: right}\n"
                                                "    - {from_m: 400, condition: wet, side: left}\n"
                                                "anti_skid: {channels: yaw_limited, yaw_limit_rate_MPa_per_s: 3}\n"
                                                "controller: {type: constant_pressure, pressure_MPa: 4, left_MPa: 2}\n"
                                                "nose_steering: {mode: pilot, heading_gain: 0.5, max_rate_degps: 15}\n"));
  const Scenario sc = loadScenarioFile(file);
  const Runway& rw = sc.setup.runway;
  EXPECT_TRUE(rw.isSplit());
  EXPECT_EQ(rw.firstSplitFrom(), 200.0);
  EXPECT_EQ(rw.halfWidth_m(), 30.0);
  EXPECT_EQ(rw.segmentAt(100.0, 0.0, RunwaySide::Right).condition, "dry");
  EXPECT_EQ(rw.segmentAt(300.0, 0.0, RunwaySide::Right).condition, "ice");
  EXPECT_EQ(rw.segmentAt(500.0, 0.0, RunwaySide::Right).condition, "ice");
  EXPECT_EQ(rw.segmentAt(300.0, 0.0, RunwaySide::Left).condition, "dry");
  EXPECT_EQ(rw.segmentAt(500.0, 0.0, RunwaySide::Left).condition, "wet");
  EXPECT_EQ(rw.sideSegments(RunwaySide::Left), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(sc.brakes.channels.mode, ChannelMode::YawLimited);
  EXPECT_DOUBLE_EQ(sc.brakes.channels.yaw_limit_rate_Pa_per_s, 3e6);
  const auto& cp = std::get<ConstantPressureParams>(sc.brakes.controller.params);
  EXPECT_EQ(cp.pressureFor(kLeftChannel), 2e6);
  EXPECT_EQ(cp.pressureFor(kRightChannel), 4e6);
  EXPECT_EQ(sc.setup.nose_steering.mode, NoseSteeringMode::Pilot);
  EXPECT_DOUBLE_EQ(sc.setup.nose_steering.pilot.heading_gain, 0.5);
  EXPECT_DOUBLE_EQ(sc.setup.nose_steering.pilot.max_rate_radps, 15.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(sc.setup.nose_steering.pilot.lateral_gain_rad_per_m, PilotSteeringParams{}.lateral_gain_rad_per_m);
  // The defaults: both sides, 22.5 m, independent channels, the caster.
  const Scenario plain = loadScenarioFile(file, {"runway={segments: [{from_m: 0, condition: dry}]}",
                                                 "anti_skid={}", "nose_steering={}", "controller={type: oracle}"});
  EXPECT_FALSE(plain.setup.runway.isSplit());
  EXPECT_EQ(plain.setup.runway.halfWidth_m(), 22.5);
  EXPECT_EQ(plain.brakes.channels.mode, ChannelMode::Independent);
  EXPECT_EQ(plain.setup.nose_steering.mode, NoseSteeringMode::Caster);
}

TEST(ThreeDScenarioKeys, BothSidePressuresNeedNoCommonOne) {
  const test::TempDir dir("lgsim_3d_sides_pressure");
  const std::string file = dir.write(
      "both.yaml", test::scenarioYaml("both", "model: multibody3d\n"
                                              "runway:\n"
                                              "  half_width_m: 1.25\n"
                                              "  segments: [{from_m: 0, condition: dry}]\n"
                                              "controller: {type: constant_pressure, left_MPa: 2, right_MPa: 5}\n"));
  const Scenario sc = loadScenarioFile(file);
  const auto& cp = std::get<ConstantPressureParams>(sc.brakes.controller.params);
  EXPECT_EQ(cp.pressureFor(kLeftChannel), 2e6);
  EXPECT_EQ(cp.pressureFor(kRightChannel), 5e6);
  EXPECT_EQ(sc.setup.runway.halfWidth_m(), 1.25);  // just over half the 2.4 m track
  // Equal sides on a planar model: the lumped channel takes their common command.
  const Scenario planar = loadScenarioFile(file, {"model=reduced", "runway={segments: [{from_m: 0, condition: dry}]}",
                                                  "controller.right_MPa=2"});
  EXPECT_EQ(std::get<ConstantPressureParams>(planar.brakes.controller.params).pressureFor(kLumpedChannel), 2e6);
  EXPECT_THROW((void)loadScenarioFile(file, {"controller.pressure_MPa=3"}), InputError);
}

TEST(ThreeDScenarioKeys, SidesThatAgreeAreNotSplitAndThePlanarModelsTakeThem) {
  // The same friction written as two lists, one of them in two pieces: not split-mu; the reduced model accepts it.
  const test::TempDir dir("lgsim_3d_sides");
  const std::string file = dir.write(
      "sides.yaml", test::scenarioYaml("sides", "runway:\n"
                                                "  segments:\n"
                                                "    - {from_m: 0, condition: dry, side: left}\n"
                                                "    - {from_m: 0, condition: dry, side: right}\n"
                                                "    - {from_m: 250, condition: dry, side: right}\n"));
  const Scenario sc = loadScenarioFile(file);
  EXPECT_FALSE(sc.setup.runway.isSplit());
  EXPECT_EQ(sc.setup.runway.segmentAt(300.0, 0.0).tire, sc.setup.runway.segmentAt(300.0, 0.0, RunwaySide::Right).tire);
  EXPECT_THROW((void)loadScenarioFile(file, {"runway.segments[2].condition=wet"}), InputError);
}

TEST(ThreeDScenarioKeys, TheShippedSplitMuScenariosLoad) {
  for (const char* name : {"split_mu", "split_mu_wet"}) {
    const Scenario sc = loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    EXPECT_EQ(sc.model, "multibody3d");
    EXPECT_EQ(sc.setup.initial.speed_mps, 72.0);
    EXPECT_TRUE(sc.setup.runway.isSplit());
    EXPECT_EQ(sc.setup.runway.segmentAt(0.0, 0.0, RunwaySide::Left).condition, "dry");
    EXPECT_EQ(sc.setup.runway.segmentAt(0.0, 0.0, RunwaySide::Right).condition,
              std::string(name) == "split_mu" ? "ice" : "wet");
    // The planar models refuse them.
    EXPECT_THROW((void)loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml",
                                        {"model=multibody"}),
                 InputError);
  }
}

}  // namespace
}  // namespace lgsim
