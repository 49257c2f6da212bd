// adrc_torque (controller/adrc_torque.hpp), the ADRC with the brake torque as its input, against the issue-10
// targets it is shipped for (controller/gains/adrc_torque.yaml, tuned with the protection off) and against the
// causal bound with a reaction time (gear_dynamics/release_bound.hpp): its observer holds the tire's torque, so it
// releases at a friction step within a few milliseconds, where the paper's torque-rate form releases like a
// controller 10-15 ms late (README, "How much of the causal bound a reacting controller keeps").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "controller/adrc_torque.hpp"
#include "controller/basic_controllers.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/friction_steps.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

const std::string kRoot = LGSIM_SOURCE_DIR;

/// A shipped scenario run with a controller file, the protection off (the issue's targets), on `model`.
Scenario withFile(const std::string& scenario, const std::string& controller_file, const std::string& model) {
  std::vector<std::string> overrides = controllerFileOverrides(kRoot + "/" + controller_file);
  overrides.push_back("model=" + model);
  overrides.push_back("anti_skid.locked_wheel_protection=false");
  return loadScenarioFile(kRoot + "/scenarios/" + scenario + ".yaml", overrides);
}

double oracleRatio(const Scenario& sc, const RunResult& r) {
  Scenario oracle = sc;
  oracle.brakes.controller = test::controller(OracleParams{});
  const RunResult o = runScenario(oracle);
  EXPECT_TRUE(r.metrics.braking_efficiency.has_value() && o.metrics.braking_efficiency.has_value());
  return *r.metrics.braking_efficiency / *o.metrics.braking_efficiency;
}

TEST(AdrcTorque, ReleasesAtTheMixedRunwaysStepsWithinTheBoundOfAFiveMillisecondReaction) {
  // Multibody model, nominal plant. At each step the run's time above 0.3 must not exceed the bound of a
  // controller that notices the step 5 ms late and then releases fully (friction_steps.hpp); the paper's form with
  // the gains tuned the same way (adrc_robust.yaml) exceeds even the bound of a 10 ms reaction at the dry-to-wet
  // step, where it skids (peak 0.59).
  const auto react = [](const FrictionStep& s, double d) {
    for (std::size_t i = 0; i < kFrictionStepReactionTimes_s.size(); ++i)
      if (kFrictionStepReactionTimes_s[i] == d) return s.bound_reacting[i].time_above_deep_s;
    ADD_FAILURE() << "no bound for a reaction of " << d << " s";
    return 0.0;
  };
  const RunResult torque = runScenario(withFile("paper_mixed_runway", "controller/gains/adrc_torque.yaml", "multibody"));
  ASSERT_EQ(torque.metrics.friction_steps.steps.size(), 2u);
  for (const FrictionStep& s : torque.metrics.friction_steps.steps) {
    std::printf("adrc_torque %s->%s at %.1f m/s: run %.1f ms above 0.3 (peak %.3f); bound %.1f, 5 ms late %.1f\n",
                s.from.c_str(), s.to.c_str(), s.v_mps, s.run_time_above_0p3_s * 1e3, s.run_peak_slip,
                s.bound_time_above_0p3_s * 1e3, react(s, 0.005) * 1e3);
    EXPECT_LE(s.run_time_above_0p3_s, react(s, 0.005));
  }
  EXPECT_EQ(torque.metrics.deep_skid_count, 0);
  EXPECT_FALSE(torque.metrics.wheel_locked);
  EXPECT_GE(torque.metrics.slip_in_band_fraction, 0.8);

  const RunResult rate = runScenario(withFile("paper_mixed_runway", "controller/gains/adrc_robust.yaml", "multibody"));
  ASSERT_EQ(rate.metrics.friction_steps.steps.size(), 2u);
  const FrictionStep& dry_to_wet = rate.metrics.friction_steps.steps[0];
  EXPECT_GT(dry_to_wet.run_time_above_0p3_s, react(dry_to_wet, 0.010));
  EXPECT_GT(dry_to_wet.run_time_above_0p3_s, kDeepSkidMinDuration_s);
}

TEST(AdrcTorque, MeetsTheTimeLayoutsTargetsOnTheMultibodyModelWithoutTheProtection) {
  // Issue 10: at most one deep skid, no longer than 120 ms; any lock under 60 ms; in band >= 0.8; >= 0.99 of the
  // multibody oracle's efficiency. Measured: 1 skid of 91 ms, a 32 ms lock, 0.980 in band, 0.995 of the oracle.
  const Scenario sc = withFile("paper_mixed_runway_time", "controller/gains/adrc_torque.yaml", "multibody");
  const RunResult r = runScenario(sc);
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_LE(r.metrics.deep_skid_count, 1);
  EXPECT_LT(r.metrics.deep_skid_longest_s, 0.120);
  EXPECT_LT(r.metrics.wheel_lock_longest_s, 0.060);
  EXPECT_GE(r.metrics.slip_in_band_fraction, 0.8);
  EXPECT_GE(oracleRatio(sc, r), 0.99);
}

class AdrcTorqueUniformRunways : public ::testing::TestWithParam<const char*> {};

TEST_P(AdrcTorqueUniformRunways, HoldsTheBandWithoutSkidOrLockOnTheMultibodyModel) {
  // Issue 10's per-scenario targets that a slip reference of 0.10 allows: no lock, no deep skid, in band >= 0.8,
  // peak slip <= 0.30. (Efficiency >= 0.99 of the oracle holds on dry and ice_to_dry; on wet and ice the 0.10
  // reference itself costs more than 1 %: SlipReference in test_adrc_closed_loop.cpp.)
  const Scenario sc = withFile(GetParam(), "controller/gains/adrc_torque.yaml", "multibody");
  const RunResult r = runScenario(sc);
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_EQ(r.metrics.deep_skid_count, 0);
  EXPECT_FALSE(r.metrics.wheel_locked);
  EXPECT_GE(r.metrics.slip_in_band_fraction, 0.8);
  EXPECT_LE(r.metrics.peak_slip, 0.30);
  const std::string name = GetParam();
  if (name == "dry" || name == "ice_to_dry") EXPECT_GE(oracleRatio(sc, r), 0.99);
}

INSTANTIATE_TEST_SUITE_P(IssueTenScenarios, AdrcTorqueUniformRunways, ::testing::Values("dry", "wet", "ice", "ice_to_dry"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace lgsim
