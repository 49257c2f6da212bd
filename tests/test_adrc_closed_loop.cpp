// ADRC regression on the reduced model against the issue-4 targets: slip in [0.08, 0.12] for at least 80 %
// of braking time, no deep skid, no wheel lock, braking efficiency >= 0.95; on the mixed runway the slip
// is back in the band within 0.3 s of each high-to-low switch.
#include <gtest/gtest.h>

#include <string>

#include "scenarios/metrics.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {
namespace {

Scenario load(const std::string& name, std::vector<std::string> overrides) {
  return loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", overrides);
}

class AdrcTargets : public ::testing::TestWithParam<const char*> {};

TEST_P(AdrcTargets, MeetsTheSlipBandEfficiencyAndSkidTargets) {
  const RunResult r = runScenario(load(GetParam(), {"controller.type=adrc"}));
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_GE(r.metrics.slip_in_band_fraction, 0.80);
  ASSERT_TRUE(r.metrics.braking_efficiency.has_value());
  EXPECT_GE(*r.metrics.braking_efficiency, 0.95);
  EXPECT_EQ(r.metrics.deep_skid_count, 0);
  EXPECT_FALSE(r.metrics.wheel_locked);
}

INSTANTIATE_TEST_SUITE_P(ReducedModel, AdrcTargets,
                         ::testing::Values("dry", "wet", "ice", "paper_mixed_runway", "ice_to_dry"),
                         [](const auto& info) { return std::string(info.param); });

TEST(AdrcMixedRunway, SlipReturnsToTheBandWithin300msOfEachHighToLowSwitch) {
  const RunResult r = runScenario(load("paper_mixed_runway", {"controller.type=adrc", "output.sample_time_s=0.001"}));
  const auto& rows = r.record.rows;
  int switches = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].runway == rows[i - 1].runway) continue;
    ++switches;
    const double t_switch = rows[i].t_s;
    bool left = false;
    double back_after = -1.0;
    for (std::size_t j = i; j < rows.size() && rows[j].t_s < t_switch + 1.0; ++j) {
      const bool in_band = rows[j].slip >= kSlipBandLow && rows[j].slip <= kSlipBandHigh;
      if (!in_band) left = true;
      if (left && in_band) {
        back_after = rows[j].t_s - t_switch;
        break;
      }
    }
    if (left) {
      EXPECT_GE(back_after, 0.0) << rows[i - 1].runway << " -> " << rows[i].runway;
      EXPECT_LE(back_after, 0.3) << rows[i - 1].runway << " -> " << rows[i].runway;
    }
  }
  EXPECT_EQ(switches, 2);  // dry -> wet, wet -> ice
}

TEST(AdrcCompensationForms, PrintedFormWithGainsOverB0MatchesCanonicalAtConstantB0) {
  // Spec 6 step 4: u = u0 - z3/b0 equals (u0 - z3)/b0 when k_printed = k_canonical / b0 (constant b0).
  const double b0 = 0.35 / (3.6 * 40.0);
  const RunResult canonical = runScenario(load("wet", {"controller.type=adrc", "controller.b0_mode=constant"}));
  const RunResult printed =
      runScenario(load("wet", {"controller.type=adrc", "controller.b0_mode=constant", "controller.compensation=printed",
                               "controller.k1=" + std::to_string(500.0 / b0), "controller.k2=" + std::to_string(50.0 / b0)}));
  EXPECT_NEAR(printed.metrics.stop_distance_m, canonical.metrics.stop_distance_m, 1e-3);
  EXPECT_NEAR(printed.metrics.slip_in_band_fraction, canonical.metrics.slip_in_band_fraction, 1e-3);
}

}  // namespace
}  // namespace lgsim
