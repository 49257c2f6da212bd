// The multibody model against the reduced model (spec 3, 5): where the reduced model's assumptions hold
// (rigid pitch, no strut dynamics) the two agree. They legitimately differ by: the pitch and heave
// dynamics (the load transfer of Eqs. 2-3 is reached through the struts and tires, with overshoot at
// each friction change), the strut stroke (the fuselage sinks and pitches, moving the CG), and the
// tire radius (the loaded radius R is the hub height, 0.348-0.355 m, not the constant r = 0.35 m), and
// the main contact sits a = 0.6 m behind the CG, where the runway under it is looked up. The reduced model
// runs with the relaxation-length tire (reduced_model.tire_relaxation: true), the same tire law as the
// multibody model's: the fairer comparison.
#include <gtest/gtest.h>

#include <string>

#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {
namespace {

struct Case {
  const char* scenario;
  const char* controller;  // "oracle" or "constant_pressure"
};

std::string path(const std::string& n) { return std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + n + ".yaml"; }

class VsReduced : public ::testing::TestWithParam<Case> {};

TEST_P(VsReduced, StopDistanceWithinTwoPercentAndMainLoadWithinThreePercent) {
  std::vector<std::string> common = {std::string("controller.type=") + GetParam().controller,
                                     "output.sample_time_s=0.01"};
  // 2 MPa (Tb = 3.4 kN m per wheel) stays below the ice friction torque (about 4.5 kN m): no lock on any runway.
  if (std::string(GetParam().controller) == "constant_pressure") common.push_back("controller.pressure_MPa=2");
  auto red = common, mbo = common;
  red.push_back("model=reduced");
  red.push_back("reduced_model.tire_relaxation=true");
  mbo.push_back("model=multibody");
  const RunResult r = runScenario(loadScenarioFile(path(GetParam().scenario), red));
  const RunResult m = runScenario(loadScenarioFile(path(GetParam().scenario), mbo));
  ASSERT_TRUE(r.metrics.stopped);
  ASSERT_TRUE(m.metrics.stopped);
  EXPECT_NEAR(m.metrics.stop_distance_m, r.metrics.stop_distance_m, 0.02 * r.metrics.stop_distance_m);
  // Mean main-gear load after the first second (the start transient), over the common time span.
  auto meanLoad = [](const RunRecord& rec, double t_end) {
    double sum = 0.0;
    int n = 0;
    for (const OutputRow& row : rec.rows) {
      if (row.t_s >= 1.0 && row.t_s <= t_end) {
        sum += row.Fz_main_N;
        ++n;
      }
    }
    return sum / n;
  };
  const double t_end = std::min(r.record.t_end_s, m.record.t_end_s);
  const double load_r = meanLoad(r.record, t_end), load_m = meanLoad(m.record, t_end);
  EXPECT_NEAR(load_m, load_r, 0.03 * load_r);
}

INSTANTIATE_TEST_SUITE_P(Runways, VsReduced,
                         ::testing::Values(Case{"dry", "oracle"}, Case{"wet", "oracle"}, Case{"ice", "oracle"},
                                           Case{"paper_mixed_runway", "oracle"}, Case{"dry", "constant_pressure"},
                                           Case{"wet", "constant_pressure"}, Case{"ice", "constant_pressure"},
                                           Case{"paper_mixed_runway", "constant_pressure"}),
                         [](const auto& info) {
                           return std::string(info.param.scenario) + "_" + info.param.controller;
                         });

}  // namespace
}  // namespace lgsim
