// The anti-skid logic every controller shares (issue 4 item 4): locked-wheel protection, anti-skid off
// below v_off; open-loop commands are exempt from the protection.
#include <gtest/gtest.h>

#include "models/reduced_model.hpp"
#include "scenarios/metrics.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"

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
  const Scenario sc = loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/wet.yaml");
  AntiSkidBrakeSystem brakes(std::make_unique<GreedyController>(), sc.anti_skid, sc.controllerContext());
  const RunMetrics protected_run = computeMetrics(sc, ReducedModel().run(sc, brakes));

  AntiSkidSettings off = sc.anti_skid;
  off.locked_wheel_protection = false;
  AntiSkidBrakeSystem unprotected(std::make_unique<GreedyController>(), off, sc.controllerContext());
  const RunMetrics unprotected_run = computeMetrics(sc, ReducedModel().run(sc, unprotected));

  ASSERT_TRUE(protected_run.stopped);
  EXPECT_LT(protected_run.deep_skid_longest_s, 0.5);
  EXPECT_GT(unprotected_run.deep_skid_longest_s, 10.0);
  EXPECT_LT(protected_run.stop_distance_m, 0.8 * unprotected_run.stop_distance_m);
}

TEST(AntiSkid, PilotPressureWithoutAntiSkidIsNotProtected) {
  const RunResult r = runScenario(
      loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/wet.yaml", {"controller.type=none"}));
  EXPECT_TRUE(r.metrics.wheel_locked);
}

TEST(AntiSkid, LockedWheelSettingsAreChecked) {
  const std::string file = std::string(LGSIM_SOURCE_DIR) + "/scenarios/wet.yaml";
  EXPECT_THROW((void)loadScenarioFile(file, {"anti_skid.locked_wheel_reapply_slip=0.7"}), InputError);
}

}  // namespace
}  // namespace lgsim
