// The anti-skid logic every controller shares (issue 4 item 4): locked-wheel protection, anti-skid off
// below v_off; open-loop commands are exempt from the protection.
#include <gtest/gtest.h>

#include <string>

#include "gear_dynamics/errors.hpp"
#include "models/reduced_model.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "controller/brake_system.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

/// An "anti-skid" that always asks for the pilot's full pressure: only the shared logic can save the wheel.
class GreedyController final : public Controller {
 public:
  [[nodiscard]] std::string type() const override { return "greedy"; }
  void reset(const ControllerInput&) override {}
  [[nodiscard]] double update(const ControllerInput& in) override { return in.pilot_pressure_Pa; }
};

TEST(AntiSkid, LockedWheelProtectionReleasesAWheelFarSlowerThanTheReference) {
  // Against full pilot pressure (19.4 kN m, over twice what the wet tire carries) a release at slip 0.5
  // cannot stop the slip from touching 1 within the valve's 20 ms; what it guarantees is that the wheel
  // never stays locked: it spins up again after every skid, and the aircraft stops far shorter.
  // A controller of its own, so the brake system is put together here rather than by assembleBrakeSystem.
  const Scenario sc = test::landingOn("wet");
  AntiSkidBrakeSystem brakes(std::make_unique<GreedyController>(), sc.brakes.anti_skid, sc.brakes.context());
  const RunMetrics protected_run = computeMetrics(sc, ReducedModel().run(sc.setup, brakes));

  AntiSkidSettings off = sc.brakes.anti_skid;
  off.locked_wheel_protection = false;
  AntiSkidBrakeSystem unprotected(std::make_unique<GreedyController>(), off, sc.brakes.context());
  const RunMetrics unprotected_run = computeMetrics(sc, ReducedModel().run(sc.setup, unprotected));

  ASSERT_TRUE(protected_run.stopped);
  EXPECT_LT(protected_run.deep_skid_longest_s, 0.5);
  EXPECT_GT(unprotected_run.deep_skid_longest_s, 10.0);
  EXPECT_LT(protected_run.stop_distance_m, 0.8 * unprotected_run.stop_distance_m);
}

TEST(AntiSkid, ProtectionReleasedTimeIsTheTimeTheReleaseWasTheCommand) {
  // Against a controller that always asks for the pilot's pressure, every zero command while braking is the
  // protection's: protection_released_s must equal h times those samples; switched off, it is zero.
  const Scenario sc = test::landingOn("wet");
  AntiSkidBrakeSystem brakes(std::make_unique<GreedyController>(), sc.brakes.anti_skid, sc.brakes.context());
  const RunRecord rec = ReducedModel().run(sc.setup, brakes);
  long released = 0;
  for (const ControlSample& c : rec.control) released += c.braking && c.command_Pa == 0.0;
  const BrakePort& port = brakes;
  ASSERT_EQ(port.durations().size(), 1u);
  EXPECT_EQ(port.durations()[0].name, "protection_released_s");
  EXPECT_GT(released, 0);
  EXPECT_NEAR(port.durations()[0].seconds, released * sc.brakes.controller.sample_time_s, 1e-12);
  // Each latched release lasts at least one sample.
  EXPECT_GE(released, port.counters()[0].count);

  AntiSkidSettings off = sc.brakes.anti_skid;
  off.locked_wheel_protection = false;
  AntiSkidBrakeSystem unprotected(std::make_unique<GreedyController>(), off, sc.brakes.context());
  (void)ReducedModel().run(sc.setup, unprotected);
  EXPECT_EQ(static_cast<const BrakePort&>(unprotected).durations()[0].seconds, 0.0);
}

TEST(AntiSkid, PilotPressureWithoutAntiSkidIsNotProtected) {
  const RunResult r = runScenario(
      test::with(test::landingOn("wet"), test::controller(PilotPressureParams{})));
  EXPECT_TRUE(r.metrics.wheel_locked);
}

TEST(AntiSkid, LockedWheelSettingsAreChecked) {
  // A scenario file of the test's own (the loader's checks are the subject), on the reference aircraft.
  const test::TempDir dir("lgsim_anti_skid");
  const std::string file =
      dir.write("wet.yaml", test::scenarioYaml("wet", "runway: {segments: [{from_m: 0, condition: wet}]}\n"));
  EXPECT_NO_THROW((void)loadScenarioFile(file));
  EXPECT_THROW((void)loadScenarioFile(file, {"anti_skid.locked_wheel_reapply_slip=0.7"}), InputError);
  // The same check on the struct itself: the reapply slip must lie below the release slip.
  AntiSkidSettings bad;
  bad.locked_wheel_reapply_slip = 0.7;
  EXPECT_THROW(bad.validate(), FieldRangeError);
}

TEST(SlipReference, TapersBelowItsSpeedToHalfAtHalfThatSpeed) {
  ControllerContext ctx;
  ctx.slip_ref = 0.10;
  EXPECT_EQ(slipReferenceAt(ctx, 3.0), 0.10);  // off: the same at every speed
  ctx.slip_ref_taper_speed_mps = 10.0;
  EXPECT_EQ(slipReferenceAt(ctx, 40.0), 0.10);
  EXPECT_EQ(slipReferenceAt(ctx, 10.0), 0.10);
  EXPECT_DOUBLE_EQ(slipReferenceAt(ctx, 8.0), 0.08);  // slip_ref v / v_t
  EXPECT_DOUBLE_EQ(slipReferenceAt(ctx, 5.0), 0.05);
  EXPECT_DOUBLE_EQ(slipReferenceAt(ctx, 2.0), 0.05);  // held at half
}

/// Keeps what it was given: the measured slip of the last sample.
class RecordingController final : public Controller {
 public:
  [[nodiscard]] std::string type() const override { return "recording"; }
  void reset(const ControllerInput&) override {}
  [[nodiscard]] double update(const ControllerInput& in) override {
    measured_slip = in.sensors.slip;
    return 0.0;
  }
  double measured_slip = 0.0;
};

TEST(WheelRadiusCalibration, TheMeasuredSlipUsesTheCalibratedRadius) {
  // Spec 10: a real sensor computes 1 - omega r / v with its own r, not the loaded radius R the tire rolls on. A
  // wheel at true slip 0.10 on R = 0.36 m reads 1 - 0.9 r / R: with r = 0.35, 0.125 (so a controller holding 0.10
  // on that reading brakes the tire at 1 - 0.9 R / r = 0.074); calibrated to r = R, 0.10.
  PlantTruth truth;
  truth.t_s = 0.0;
  truth.speed_mps = 40.0;
  truth.rolling_radius_m = 0.36;
  truth.slip = 0.10;
  truth.wheel_omega_radps = truth.speed_mps * (1.0 - truth.slip) / truth.rolling_radius_m;
  SensorSettings sensors;
  sensors.ideal = false;  // no noise, no quantum, no latency, the true ground speed: only the radius differs
  BrakeSystemSpec spec = test::landingOn("dry").brakes;
  spec.sensors = sensors;
  for (double calibration : {0.0, 0.36}) {
    spec.controller.wheel_radius_m = calibration;
    auto recorder = std::make_unique<RecordingController>();
    RecordingController* seen = recorder.get();
    AntiSkidBrakeSystem brakes(std::move(recorder), spec.anti_skid, spec.context(), spec.sensors);
    brakes.reset(truth, 10e6, true);
    (void)brakes.sample(truth, 10e6);
    const double r = calibration > 0.0 ? calibration : spec.nominal_wheel.rolling_radius_m;
    EXPECT_NEAR(seen->measured_slip, 1.0 - 0.9 * r / truth.rolling_radius_m, 1e-12) << calibration;
  }
}

TEST(WheelRadiusCalibration, OnTheMultibodyModelTheTireSlipFollowsTheRadiusRatio) {
  // The controller holds its measured slip at slip_ref; the tire then runs at 1 - (1 - slip_ref) R / r, R the loaded
  // radius (about 0.36 m at speed: lift and the braking load transfer unload the main tires, docs/model.md 6.2).
  // So with the aircraft's r = 0.35 the tire brakes at about 0.075 on dry, and with r calibrated to 0.358 at about
  // 0.095. Checked over the braking above 20 m/s against R taken from the same rows (R = v (1 - slip) / omega).
  for (double calibration : {0.0, 0.358}) {
    std::vector<std::string> overrides = {"model=multibody", "sensors={ideal: false}", "controller.type=adrc_torque",
                                          "anti_skid.locked_wheel_protection=false"};
    if (calibration > 0.0) overrides.push_back("controller.wheel_radius_m=" + std::to_string(calibration));
    const Scenario sc = loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/dry.yaml", overrides);
    const RunResult run = runScenario(sc);
    double slip = 0.0, expected = 0.0;
    int n = 0;
    for (const OutputRow& row : run.record.rows) {
      if (row.v_mps < 20.0 || row.t_s < 0.5 || row.wheel_omega_radps <= 0.0) continue;
      const double R = row.v_mps * (1.0 - row.slip) / row.wheel_omega_radps;
      const double r = calibration > 0.0 ? calibration : sc.setup.aircraft.mainWheel().rolling_radius_m;
      slip += row.slip;
      expected += 1.0 - (1.0 - sc.brakes.controller.slip_ref) * R / r;
      ++n;
    }
    ASSERT_GT(n, 100);
    EXPECT_NEAR(slip / n, expected / n, 0.003) << calibration;  // the loop's tracking error on dry
    if (calibration == 0.0) EXPECT_LT(slip / n, 0.085);
    if (calibration > 0.0) EXPECT_GT(slip / n, 0.09);
  }
}

}  // namespace
}  // namespace lgsim
