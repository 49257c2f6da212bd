// adrc_torque (controller/adrc_torque.hpp), the ADRC with the brake torque as its input, against the issue-10
// targets it is shipped for (controller/gains/adrc_torque.yaml, tuned with the protection off) and against the
// causal bound with a reaction time (gear_dynamics/release_bound.hpp): its observer holds the tire's torque, so it
// releases at a friction step within a few milliseconds, where the paper's torque-rate form releases like a
// controller 10-15 ms late (README, "How much of the causal bound a reacting controller keeps").
#include <gtest/gtest.h>

#include "gear_dynamics/errors.hpp"

#include <string>
#include <variant>
#include <tuple>
#include <vector>

#include <cmath>

#include "controller/adrc_torque.hpp"
#include "controller/basic_controllers.hpp"
#include "gear_dynamics/brake_actuator.hpp"
#include "gear_dynamics/pacejka.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/friction_steps.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/issue10_targets.hpp"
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

PacejkaCoefficients named(const char* c) {
  PacejkaCoefficients p;
  findNamedCondition(c, p);
  return p;
}

// The controller alone on one braked wheel at a held speed (J omega_dot = mu(lambda) Fz r - Tb, no bearing
// damping), through the plant's valve (spec 4: delay, rate-limited lag) that the valve copy of feed (b) models
// exactly. Dry until t_step, then wet.
struct WheelLoopResult {
  double slip_before = 0.0, torque_before = 0.0;  // at t_step
  double t_release_s = -1.0;  // from the step until the command's torque has fallen by 90 % of the tire's drop
  double slip_after = 0.0, torque_after = 0.0;    // at the end
};

WheelLoopResult runWheelLoop(const AdrcTorqueParams& p, double t_step, double t_end) {
  const AircraftParams ac = referenceAircraft();
  const BrakeActuatorParams valve = ac.brake;
  ControllerContext ctx;
  ctx.wheel_radius_m = ac.mainWheel().rolling_radius_m;
  ctx.wheel_inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
  ctx.wheel_bearing_damping_Nms = 0.0;
  ctx.brake = valve;  // the designer's valve is the plant's here
  const double v = 40.0, r = ctx.wheel_radius_m, J = ctx.wheel_inertia_kgm2, Fz = 50e3, h = ctx.sample_time_s;
  const PacejkaCoefficients dry = named("dry"), wet = named("wet");
  AdrcTorqueController c(p, ctx);
  double omega = v / r, pressure = 0.0, command = 0.0;
  CommandDelayLine line(valve.delay_s, 0.0);
  auto input = [&](double t) {
    ControllerInput in;
    in.t_s = t;
    in.sensors.wheel_omega_radps = omega;
    in.sensors.ground_speed_mps = v;
    in.sensors.slip = 1.0 - omega * r / v;
    in.sensors.brake_pressure_Pa = pressure;
    in.pilot_pressure_Pa = 10e6;
    return in;
  };
  c.reset(input(0.0));
  WheelLoopResult out;
  const double drop = (dry.mu(0.10) - wet.mu(0.10)) * Fz * r;  // the tire torque lost at the held slip
  const int fine = 20;
  const long samples = std::lround(t_end / h);
  for (long k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * h;
    const ControllerInput in = input(t);
    if (std::abs(t - t_step) < 0.5 * h) {
      out.slip_before = in.sensors.slip;
      out.torque_before = brakeTorqueCapacity(valve, command);
    }
    command = c.update(in);
    c.onCommandApplied(command);
    line.issue(t, command);
    const double torque_cmd = brakeTorqueCapacity(valve, command);
    if (t > t_step && out.t_release_s < 0.0 && torque_cmd <= out.torque_before - 0.9 * drop) out.t_release_s = t - t_step;
    for (int i = 0; i < fine; ++i) {  // the plant over the sample
      const double tau = t + i * h / fine, dt = h / fine;
      pressure += dt * brakePressureRate(valve, line.delayedAt(tau + 1e-12), pressure);
      const double slip = 1.0 - omega * r / v;
      const double mu = (tau < t_step ? dry : wet).mu(slip);
      omega = std::max(0.0, omega + dt * (mu * Fz * r - brakeTorqueCapacity(valve, pressure)) / J);
    }
  }
  out.slip_after = 1.0 - omega * r / v;
  out.torque_after = brakeTorqueCapacity(valve, command);
  return out;
}

TEST(AdrcTorque, SettlesOnTheTireTorqueAtTheReferenceSlipAndFollowsAFrictionDropWithinItsObserversTime) {
  // At a held speed the wheel is at rest in slip only where Tb = mu(lambda) Fz r, and the ESO's integral action
  // (z2 -> f = -b0 Psi) leaves no slip error: so the command settles on the dry tire's torque at lambda_ref. After a
  // drop to wet, z2 follows f within the observer's time: with the default gains (a double pole at wo = 300 rad/s in
  // fal's linear zone), an error that decays as (1 + wo t) e^(-wo t) is down to 10 % at wo t = 3.89, 13 ms; the slip
  // error the drop causes only speeds the release (k1 fal(e1) < 0). Then the command settles on the wet tire's torque.
  AdrcTorqueParams p;  // the tuning's first guesses: a double observer pole at 300 rad/s, a slip loop near 30 rad/s
  p.beta01 = 600.0;
  p.beta02 = 9000.0;
  p.k1 = 10.0;
  p.k2 = 0.0;
  const double wo = 300.0;
  ASSERT_NEAR(p.beta01, 2.0 * wo, 1e-9);
  ASSERT_NEAR(p.beta02 * 10.0, wo * wo, 1e-6);  // fal(e, 0.5, 0.01) = 10 e in the linear zone
  const WheelLoopResult w = runWheelLoop(p, 1.0, 2.0);
  const PacejkaCoefficients dry = named("dry"), wet = named("wet");
  const double Fz = 50e3, r = 0.35;
  EXPECT_NEAR(w.slip_before, 0.10, 1e-3);
  EXPECT_NEAR(w.torque_before, dry.mu(0.10) * Fz * r, 0.005 * dry.mu(0.10) * Fz * r);
  ASSERT_GT(w.t_release_s, 0.0);
  std::printf("90 %% of the drop released in %.1f ms (observer bound %.1f ms)\n", w.t_release_s * 1e3, 3.89 / wo * 1e3);
  EXPECT_LE(w.t_release_s, 3.89 / wo + 0.002);
  EXPECT_NEAR(w.slip_after, 0.10, 1e-3);
  EXPECT_NEAR(w.torque_after, wet.mu(0.10) * Fz * r, 0.005 * wet.mu(0.10) * Fz * r);
}

TEST(AdrcTorque, DefaultsAreTheGainsOfTheDocumentedTuningRun) {
  // controller/gains/adrc_torque.yaml is the output of the README's tuning run; `controller.type: adrc_torque`
  // without keys must run those gains, so that what the README measured is what a user gets.
  const Scenario sc = withFile("dry", "controller/gains/adrc_torque.yaml", "reduced");
  const auto* file = std::get_if<AdrcTorqueParams>(&sc.brakes.controller.params);
  ASSERT_NE(file, nullptr);
  const AdrcTorqueParams defaults;
  EXPECT_DOUBLE_EQ(file->k1, defaults.k1);
  EXPECT_DOUBLE_EQ(file->k2, defaults.k2);
  EXPECT_DOUBLE_EQ(file->beta01, defaults.beta01);
  EXPECT_DOUBLE_EQ(file->beta02, defaults.beta02);
  EXPECT_EQ(file->eso_feed, defaults.eso_feed);
  EXPECT_DOUBLE_EQ(file->r0, defaults.r0);
  EXPECT_DOUBLE_EQ(file->delta, defaults.delta);
  EXPECT_DOUBLE_EQ(file->alpha1, defaults.alpha1);
  EXPECT_DOUBLE_EQ(file->alpha2, defaults.alpha2);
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
  // multibody oracle's efficiency. Measured: 1 skid of 93 ms, a 35 ms lock, 0.981 in band, 0.996 of the oracle.
  test::expectTimeLayoutTargets(withFile("paper_mixed_runway_time", "controller/gains/adrc_torque.yaml", "multibody"));
}

TEST(AdrcTorqueInnovationRelease, NeverFiresWithoutAStepAndCutsTheMixedRunwaysPeakSlip) {
  // release_innovation_radps: a full release while the wheel speed is more than the threshold below the observer's
  // prediction. With ideal sensors on a uniform runway the prediction never falls that far behind, so the run is the
  // same to the last digit; at the mixed runway's steps it lets go before the law does (peak slip 0.367 -> 0.340).
  const auto run = [](const char* scenario, double threshold) {
    Scenario sc = withFile(scenario, "controller/gains/adrc_torque.yaml", "multibody");
    std::get<AdrcTorqueParams>(sc.brakes.controller.params).release_innovation_radps = threshold;
    return runScenario(sc).metrics;
  };
  for (const char* uniform : {"dry", "wet", "ice"}) {
    const RunMetrics off = run(uniform, 0.0), on = run(uniform, 1.5);
    EXPECT_EQ(*on.braking_efficiency, *off.braking_efficiency) << uniform;
    EXPECT_EQ(on.peak_slip, off.peak_slip) << uniform;
  }
  const RunMetrics off = run("paper_mixed_runway", 0.0), on = run("paper_mixed_runway", 1.5);
  EXPECT_LT(on.peak_slip, off.peak_slip - 0.01);
  // The summary counts the samples it released at: none on a uniform runway, some at the mixed runway's steps.
  const auto releases = [](const char* scenario, double threshold) {
    Scenario sc = withFile(scenario, "controller/gains/adrc_torque.yaml", "multibody");
    std::get<AdrcTorqueParams>(sc.brakes.controller.params).release_innovation_radps = threshold;
    return runScenario(sc).summary.at("innovation_releases").get<long>();
  };
  EXPECT_EQ(releases("dry", 1.5), 0);
  EXPECT_GT(releases("paper_mixed_runway", 1.5), 0);
  EXPECT_EQ(releases("paper_mixed_runway", 0.0), 0);
  EXPECT_EQ(on.deep_skid_count, 0);
  EXPECT_GE(*on.braking_efficiency, *off.braking_efficiency - 1e-3);
  AdrcTorqueParams bad;
  bad.release_innovation_radps = -1.0;
  EXPECT_THROW(bad.validate(), FieldRangeError);
  bad.release_innovation_radps = 0.0;
  bad.release_innovation_slip = 1.5;
  EXPECT_THROW(bad.validate(), FieldRangeError);
}

TEST(AdrcTorqueInnovationRelease, TheSlipThresholdGatesTheRadPerSecondOne) {
  // release_innovation_slip: both thresholds must be exceeded. The shortfall in slip is (lambda - z1), the rad/s one
  // that times v / r; at the dry-to-wet step (38 m/s) 1.5 rad/s is 0.014 slip. A slip threshold no surprise can pass
  // (the whole slip range) leaves the run as with the release off; a small one (0.005) keeps the release that cuts
  // the peak slip. Below 105 m/s a shortfall of 1.5 rad/s is more than 0.005 slip (1.5 r / v), so 1.5 rad/s with
  // 0.005 is the rad/s threshold alone, to the last digit; 0.005 alone releases on smaller surprises, so it differs.
  const auto run = [](double radps, double slip) {
    Scenario sc = withFile("paper_mixed_runway", "controller/gains/adrc_torque.yaml", "multibody");
    auto& p = std::get<AdrcTorqueParams>(sc.brakes.controller.params);
    p.release_innovation_radps = radps;
    p.release_innovation_slip = slip;
    return runScenario(sc).metrics;
  };
  const RunMetrics off = run(0.0, 0.0), gated = run(1.5, 1.0), open = run(1.5, 0.005), slip_only = run(0.0, 0.005),
                   radps_only = run(1.5, 0.0);
  EXPECT_EQ(*gated.braking_efficiency, *off.braking_efficiency);
  EXPECT_EQ(gated.peak_slip, off.peak_slip);
  EXPECT_LT(open.peak_slip, off.peak_slip - 0.01);
  EXPECT_EQ(*open.braking_efficiency, *radps_only.braking_efficiency);
  EXPECT_EQ(open.peak_slip, radps_only.peak_slip);
  EXPECT_LT(slip_only.peak_slip, off.peak_slip - 0.01);
  EXPECT_NE(slip_only.peak_slip, radps_only.peak_slip);
}

// The two shipped files: the tuned set of feed (b), and the transducer's set for spec 11's robustness set (feed (c),
// the sensor's radius, the taper and the release in slip).
constexpr const char* kShippedTorqueFiles[] = {"controller/gains/adrc_torque.yaml",
                                               "controller/gains/adrc_torque_transducer.yaml"};

class AdrcTorqueUniformRunways : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(AdrcTorqueUniformRunways, HoldsTheBandWithoutSkidOrLockOnTheMultibodyModel) {
  // Issue 10's per-scenario targets that a slip reference of 0.10 allows: no lock, no deep skid, in band >= 0.8,
  // peak slip <= 0.30. (Efficiency >= 0.99 of the oracle holds on dry and ice_to_dry; on wet and ice the 0.10
  // reference itself costs more than 1 %: SlipReference in test_adrc_closed_loop.cpp.)
  const auto [scenario, file] = GetParam();
  const Scenario sc = withFile(scenario, file, "multibody");
  const RunResult r = runScenario(sc);
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_EQ(r.metrics.deep_skid_count, 0);
  EXPECT_FALSE(r.metrics.wheel_locked);
  EXPECT_GE(r.metrics.slip_in_band_fraction, 0.8);
  EXPECT_LE(r.metrics.peak_slip, 0.30);
  const std::string name = scenario;
  if (name == "dry" || name == "ice_to_dry") EXPECT_GE(test::oracleEfficiencyRatio(sc, r), 0.99);
}

INSTANTIATE_TEST_SUITE_P(IssueTenScenarios, AdrcTorqueUniformRunways,
                         ::testing::Combine(::testing::Values("dry", "wet", "ice", "ice_to_dry"),
                                            ::testing::ValuesIn(kShippedTorqueFiles)),
                         [](const auto& info) {
                           const std::string file = std::get<1>(info.param);
                           return std::string(std::get<0>(info.param)) +
                                  (file.find("transducer") != std::string::npos ? "_transducer" : "_valve_copy");
                         });

TEST(AdrcTorqueTransducerSet, MeetsTheTimeLayoutsTargetsAndItsReleaseNeverFiresOnAUniformRunway) {
  // The transducer's set on the nominal plant (ideal sensors, so its radius only sets b0): the time layout's targets
  // (measured: one skid of 87 ms, a 28 ms lock, 0.958 in band, 0.996 of the oracle) and no deep skid on the mixed
  // runway. Its release is for the robustness set's plants: on a uniform runway from a ground start the observer's
  // prediction never falls 1 rad/s and 0.01 slip behind, so the runs with and without it are the same to the last
  // digit and the summary counts no release. (From a touchdown it does fire: 7 samples on touchdown_dry.)
  const char* file = "controller/gains/adrc_torque_transducer.yaml";
  test::expectTimeLayoutTargets(withFile("paper_mixed_runway_time", file, "multibody"));
  EXPECT_EQ(runScenario(withFile("paper_mixed_runway", file, "multibody")).metrics.deep_skid_count, 0);
  for (const char* uniform : {"dry", "wet", "ice"}) {
    const RunResult with_release_run = runScenario(withFile(uniform, file, "multibody"));
    EXPECT_EQ(with_release_run.summary.at("innovation_releases").get<long>(), 0) << uniform;
    const RunMetrics& with_release = with_release_run.metrics;
    Scenario sc = withFile(uniform, file, "multibody");
    auto& p = std::get<AdrcTorqueParams>(sc.brakes.controller.params);
    ASSERT_GT(p.release_innovation_slip, 0.0);
    p.release_innovation_radps = 0.0;
    p.release_innovation_slip = 0.0;
    const RunMetrics without = runScenario(sc).metrics;
    EXPECT_EQ(*with_release.braking_efficiency, *without.braking_efficiency) << uniform;
    EXPECT_EQ(with_release.peak_slip, without.peak_slip) << uniform;
  }
}

}  // namespace
}  // namespace lgsim
