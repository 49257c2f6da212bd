// The anti-skid logic every controller shares (issue 4 item 4): locked-wheel protection, anti-skid off
// below v_off; open-loop commands are exempt from the protection.
#include <gtest/gtest.h>

#include <string>

#include "gear_dynamics/errors.hpp"
#include "models/reduced_model.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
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

}  // namespace
}  // namespace lgsim
