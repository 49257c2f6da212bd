// ADRC regression on the reduced model against the issue-4 targets: slip in [0.08, 0.12] for at least 80 %
// of braking time, no deep skid, no wheel lock, braking efficiency >= 0.95; on the mixed runway the slip
// is back in the band within 0.3 s of each high-to-low switch.
#include <gtest/gtest.h>

#include "controller/adrc.hpp"
#include "controller/basic_controllers.hpp"
#include "gear_dynamics/errors.hpp"
#include "gear_dynamics/pacejka.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/issue10_targets.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

using test::landingOn;  // the standard landing on a runway (tests/support/setups.hpp), the oracle at 1 kHz

/// The same with the shipped ADRC defaults at 1 kHz.
Scenario adrcOn(const std::string& runway, const std::string& model = "reduced") {
  return test::with(landingOn(runway, model), test::adrc());
}

class AdrcTargets : public ::testing::TestWithParam<const char*> {};

TEST_P(AdrcTargets, MeetsTheSlipBandEfficiencyAndSkidTargets) {
  const RunResult r = runScenario(adrcOn(GetParam()));
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_GE(r.metrics.slip_in_band_fraction, 0.80);
  ASSERT_TRUE(r.metrics.braking_efficiency.has_value());
  EXPECT_GE(*r.metrics.braking_efficiency, 0.95);
  EXPECT_EQ(r.metrics.deep_skid_count, 0);
  EXPECT_FALSE(r.metrics.wheel_locked);
}

INSTANTIATE_TEST_SUITE_P(ReducedModel, AdrcTargets,
                         ::testing::Values("dry", "wet", "ice", "mixed", "ice_to_dry"),
                         [](const auto& info) { return std::string(info.param); });

TEST(AdrcMixedRunway, SlipReturnsToTheBandWithin300msOfEachHighToLowSwitch) {
  // Recovered: back in [0.08, 0.12] and staying there for 100 ms (metrics.hpp, kSettleTime_s), so a slip
  // that only crosses the band on its way down does not count.
  const Scenario sc = adrcOn("mixed");
  const RunResult r = runScenario(sc);
  const std::vector<double>& recoveries = r.metrics.switch_recoveries_s;
  ASSERT_EQ(recoveries.size(), 2u);  // dry -> wet, wet -> ice
  for (double t : recoveries) EXPECT_LE(t, 0.3);
}

// The same controller object on the multibody model (issue 4: "on both models").
class AdrcTargetsMultibody : public ::testing::TestWithParam<const char*> {};

TEST_P(AdrcTargetsMultibody, MeetsTheSlipBandEfficiencyAndSkidTargets) {
  const Scenario sc = adrcOn(GetParam(), "multibody");
  const RunResult r = runScenario(sc);
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_GE(r.metrics.slip_in_band_fraction, 0.80);
  EXPECT_EQ(r.metrics.deep_skid_count, 0);
  EXPECT_FALSE(r.metrics.wheel_locked);
  ASSERT_TRUE(r.metrics.braking_efficiency.has_value());
  if (std::string(GetParam()) == "mixed") {
    // S_ideal is the reduced model's limit; on the mixed runway the multibody's braking attitude costs even
    // the oracle 4 % (efficiency 0.959, see test_multibody_vs_reduced), so the 0.95 target is taken against
    // what the oracle reaches on the same model, and the slip must recover after each switch.
    const RunResult oracle = runScenario(landingOn(GetParam(), "multibody"));
    EXPECT_GE(oracle.metrics.stop_distance_m / r.metrics.stop_distance_m, 0.95);
    for (double t : r.metrics.switch_recoveries_s) EXPECT_LE(t, 0.3);
  } else {
    EXPECT_GE(*r.metrics.braking_efficiency, 0.95);
  }
}

INSTANTIATE_TEST_SUITE_P(IssueFourScenarios, AdrcTargetsMultibody,
                         ::testing::Values("dry", "wet", "ice", "mixed", "ice_to_dry"),
                         [](const auto& info) { return std::string(info.param); });

// controller/gains/adrc_robust.yaml, the ADRC tuned with the locked-wheel protection off (README, "Tuned with the
// protection off"), meets issue 10's targets for paper_mixed_runway_time on the multibody model with the protection
// off: its 10 s switch at 14 m/s allows one deep skid of at most 120 ms and a lock under 60 ms (spec 11's causal
// bound), and the slip must then come back to the band rather than cycle (the shipped gains skid 54 times there).
// Measured: 1 skid of 107 ms, a 47 ms lock, 0.962 in band.
TEST(AdrcRobustGains, MeetTheTimeLayoutsTargetsOnTheMultibodyModelWithoutTheProtection) {
  const std::string root = LGSIM_SOURCE_DIR;
  // Efficiency measured at 0.991 of the multibody oracle's on the same scenario.
  test::expectTimeLayoutTargets(loadScenarioFile(
      root + "/scenarios/paper_mixed_runway_time.yaml",
      {"controller.type=adrc", "controller.gains_file=" + root + "/controller/gains/adrc_robust.yaml", "model=multibody",
       "anti_skid.locked_wheel_protection=false"}));
}

// Issue 10 asks every controller for >= 0.99 of the oracle's efficiency on ice, and for slip in [0.08, 0.12]. A
// controller that holds the spec's slip_ref 0.10 exactly cannot have both on ice, where lambda* = 0.130 (spec 2):
// mu(0.10)/D = sin(C atan(0.10 B)) = 0.9643 there (0.9833 wet, 0.9939 dry). Measured with the oracle itself held
// 0.03 below lambda* (so at 0.10): 0.977 of the oracle at lambda* on the reduced model (0.9762 / 0.9992) -- the
// ratio the ADRC reaches on ice (README, "Issue 10's targets"). So that target on ice is the reference's, not the
// controller's.
TEST(SlipReference, HoldingTenPercentSlipOnIceCostsMoreThanTheOnePercentTheTargetAllows) {
  const double B = 7.201788, C = 2.0875;  // ice, spec 2
  const double friction_ratio = std::sin(C * std::atan(0.10 * B));
  EXPECT_NEAR(friction_ratio, 0.9643, 5e-5);
  const Scenario at_peak = landingOn("ice");
  OracleParams held_low;
  held_low.slip_margin = 0.03;  // lambda* 0.130 - 0.03 = 0.10
  const Scenario at_ref = test::with(landingOn("ice"), test::controller(held_low));
  const RunResult peak = runScenario(at_peak), ref = runScenario(at_ref);
  ASSERT_TRUE(peak.metrics.braking_efficiency.has_value() && ref.metrics.braking_efficiency.has_value());
  const double ratio = *ref.metrics.braking_efficiency / *peak.metrics.braking_efficiency;
  EXPECT_LT(ratio, 0.99);
  // Between the friction ratio and 1: drag and the chute brake too, at any slip (measured 0.977; not asserted,
  // the two bounds are the physics).
  EXPECT_GT(ratio, friction_ratio);
}

// The oracle's slip_target holds a fixed slip on every segment, capped at the segment's lambda*. On a uniform
// runway that is the same target as lambda* - slip_margin when the two agree, and lambda* itself when the
// target lies beyond it (dry: lambda* = 0.117, spec 2); the cap is what keeps it off the falling side of mu.
TEST(SlipReference, OracleSlipTargetIsLambdaStarMinusTheMarginOrCappedAtLambdaStar) {
  PacejkaCoefficients ice;
  ASSERT_TRUE(findNamedCondition("ice", ice));
  OracleParams margin, target, beyond;
  margin.slip_margin = 0.03;  // ice: lambda* 0.1300 - 0.03
  target.slip_target = ice.peakSlip() - 0.03;
  beyond.slip_target = 0.20;  // above every runway's lambda*: capped
  const RunResult by_margin = runScenario(test::with(landingOn("ice"), test::controller(margin)));
  const RunResult by_target = runScenario(test::with(landingOn("ice"), test::controller(target)));
  const RunResult at_peak = runScenario(landingOn("dry"));
  const RunResult capped = runScenario(test::with(landingOn("dry"), test::controller(beyond)));
  ASSERT_TRUE(by_margin.metrics.stopped && by_target.metrics.stopped && at_peak.metrics.stopped && capped.metrics.stopped);
  // The same target, so the same landing (to the last bits of the one subtraction each makes).
  EXPECT_NEAR(by_target.metrics.stop_distance_m, by_margin.metrics.stop_distance_m, 1e-6);
  EXPECT_EQ(capped.metrics.stop_distance_m, at_peak.metrics.stop_distance_m);
}

TEST(SlipReference, OracleSlipTargetIsValidatedAndExcludesTheMargin) {
  OracleParams p;
  p.slip_target = 0.5;
  EXPECT_THROW(p.validate(), FieldRangeError);
  p.slip_target = 0.10;
  p.slip_margin = 0.01;
  EXPECT_THROW(p.validate(), FieldRangeError);
  p.slip_margin = 0.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(AdrcCompensationForms, PrintedFormWithGainsOverB0MatchesCanonicalAtConstantB0) {
  // Spec 6 step 4: u = u0 - z3/b0 equals (u0 - z3)/b0 when k_printed = k_canonical / b0 (constant b0).
  // An identity of the control law, so it is checked sample by sample on the same inputs (a closed loop
  // would amplify rounding differences through the slip dynamics and say nothing more).
  ControllerContext ctx;
  AdrcParams canonical_params;
  canonical_params.b0_mode = AdrcB0Mode::Constant;
  const double b0 = ctx.wheel_radius_m / (ctx.wheel_inertia_kgm2 * canonical_params.b0_speed_mps);
  AdrcParams printed_params = canonical_params;
  printed_params.compensation = AdrcCompensation::Printed;
  printed_params.k1 = canonical_params.k1 / b0;
  printed_params.k2 = canonical_params.k2 / b0;
  AdrcController canonical(canonical_params, ctx);
  AdrcController printed(printed_params, ctx);

  auto input = [&](int k) {
    ControllerInput in;
    in.t_s = k * ctx.sample_time_s;
    in.pilot_pressure_Pa = 10e6;
    in.sensors.ground_speed_mps = 60.0 - 3.0 * in.t_s;
    in.sensors.slip = 0.1 + 0.05 * std::sin(20.0 * in.t_s) + 0.02 * std::sin(170.0 * in.t_s);
    in.sensors.wheel_omega_radps = in.sensors.ground_speed_mps * (1.0 - in.sensors.slip) / ctx.wheel_radius_m;
    return in;
  };
  canonical.reset(input(0));
  printed.reset(input(0));
  double largest = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const ControllerInput in = input(k);
    const double a = canonical.update(in);
    const double b = printed.update(in);
    EXPECT_NEAR(b, a, 1e-6 * std::max(1.0, std::abs(a))) << "sample " << k;
    largest = std::max(largest, std::abs(a));
    canonical.onCommandApplied(std::clamp(a, 0.0, in.pilot_pressure_Pa));
    printed.onCommandApplied(std::clamp(a, 0.0, in.pilot_pressure_Pa));  // both see the same applied command
  }
  EXPECT_GT(largest, 1e5);  // the commands were not trivially zero
}

}  // namespace
}  // namespace lgsim
