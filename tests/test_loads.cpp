// lgsim loads (issue 11) and the pilot's brake application (brakes.rise_time_s): the multibody nose load against
// Eqs. 2-3 at each instant's deceleration, the dynamic factor of a step against a ramp, the pitch-mode damping
// identified from a sudden application against the simulated overshoot, 14 CFR 25.493(e) in closed form, and the
// --vary points against single runs of the same keys.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "gear_dynamics/errors.hpp"
#include "models/ground_loads.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/loads.hpp"
#include "scenarios/run/runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

const std::string kSource(LGSIM_SOURCE_DIR);

Scenario dryMultibody(double rise_time_s = 0.0) {
  Scenario sc = test::landingOn("dry", "multibody");  // the oracle: the peak friction, a sudden full application
  sc.setup.pilot_rise_time_s = rise_time_s;
  return sc;
}

// After the brake application's pitch transient has died out, the deceleration changes only slowly (drag, chute):
// the nose load is Eqs. 2-3's at the instant's deceleration and attitude (a + hc' theta, b - hc' theta, hc').
TEST(LoadsStudy, NoseLoadMatchesEqsTwoThreeAtTheMeasuredAttitudeAtSteadyDeceleration) {
  const LoadsStudy s = runLoadsStudy(dryMultibody());
  int n = 0;
  for (const LoadsRow& r : s.rows) {
    if (r.t_s < 6.0 || r.t_s > 9.0) continue;
    EXPECT_NEAR(r.nose_load_N, r.nose_quasi_static_attitude_N, 0.02 * r.nose_quasi_static_attitude_N) << r.t_s;
    ++n;
  }
  EXPECT_GT(n, 200);
}

// The step drives the pitch mode; a 0.5 s ramp (about half the pitch period) excites it less.
TEST(LoadsStudy, DynamicFactorOfAStepIsHigherThanOfAHalfSecondRamp) {
  const LoadsStudy step = runLoadsStudy(dryMultibody(0.0));
  const LoadsStudy ramp = runLoadsStudy(dryMultibody(0.5));
  EXPECT_GT(step.summary.dynamic_factor, 1.0);
  EXPECT_LT(ramp.summary.dynamic_factor, step.summary.dynamic_factor);
  EXPECT_LT(ramp.summary.nose_load_peak_N, step.summary.nose_load_peak_N);
  // The ramp run's pitch mode is identified from the same landing with a step: the same figures.
  EXPECT_EQ(ramp.summary.pitch.zeta, step.summary.pitch.zeta);
}

// 14 CFR 25.493(e)'s f = 1 + exp(-pi zeta / sqrt(1 - zeta^2)), with zeta identified from the decay of the nose
// load's oscillation, against the overshoot of the braking increment in the same run.
TEST(LoadsStudy, IdentifiedDampingReproducesTheSimulatedOvershootWithinTenPercent) {
  const LoadsStudy s = runLoadsStudy(dryMultibody());
  ASSERT_TRUE(s.summary.pitch.identified);
  EXPECT_GT(s.summary.pitch.zeta, 0.0);
  EXPECT_LT(s.summary.pitch.zeta, 1.0);
  EXPECT_GT(s.summary.pitch.f_simulated, 1.0);
  EXPECT_NEAR(s.summary.pitch.f_formula, s.summary.pitch.f_simulated, 0.10 * s.summary.pitch.f_simulated);
}

// V_N = W/(A+B) [B + f mu A E/(A + B + mu E)], A = CG to nose wheel (b), B = CG to main wheels (a), E = hc:
// with f = 1 it is Eq. 3's braked nose load without lift, chute or thrust (the regulation's quasi-static part).
TEST(Far25_493, NoseReactionInClosedForm) {
  AircraftParams ac = test::landingOn("dry").setup.aircraft;
  const double W = ac.weight_N(), a = ac.geometry.main_gear_aft_m, b = ac.geometry.nose_gear_ahead_m,
               hc = ac.geometry.cg_height_m;
  EXPECT_NEAR(far25_493NoseLoad(ac, 2.0), W / (a + b) * (a + 2.0 * 0.8 * b * hc / (a + b + 0.8 * hc)), 1e-9 * W);
  EXPECT_NEAR(far25_493NoseLoad(ac, 1.0, 0.0), W * a / (a + b), 1e-9 * W);  // no braking: the static split
  ac.aero.lift_coefficient = 0.0;
  ac.chute.drag_coefficient = 0.0;
  ac.thrust.at_rest_N = 0.0;
  ac.thrust.slope_N_per_mps = 0.0;
  const AirframeForces none = airframeForces(ac, 0.0, false);
  EXPECT_NEAR(far25_493NoseLoad(ac, 1.0), quasiStaticGearLoads(ac, none, 0.8).nose_N, 1e-9 * W);
}

// The pilot's pressure rises linearly from brake application over rise_time_s: the command of the controller
// `none` (the pilot's pressure) is P t / rise until rise, in both models (one definition: RunRecorder).
TEST(PilotRiseTime, CommandRisesLinearlyInBothModels) {
  for (const char* model : {"reduced", "multibody"}) {
    Scenario sc = test::with(test::landingOn("dry", model), test::controller(PilotPressureParams{}));
    sc.setup.pilot_pressure_Pa = 10e6;
    sc.setup.pilot_rise_time_s = 0.5;
    sc.setup.end.time_max_s = 0.8;
    const RunResult r = runScenario(sc);
    int checked = 0;
    for (const OutputRow& row : r.record.rows) {
      const double expected = 10e6 * std::min(row.t_s / 0.5, 1.0);
      // The command held since the last sample (1 ms): at most one sample's rise behind.
      EXPECT_LE(row.command_pressure_Pa, expected + 1.0) << model << " t = " << row.t_s;
      EXPECT_GE(row.command_pressure_Pa, expected - 10e6 * 0.001 / 0.5 - 1.0) << model << " t = " << row.t_s;
      ++checked;
    }
    EXPECT_GT(checked, 50) << model;
  }
}

TEST(PilotRiseTime, OutOfRangeIsBadInputAtTheKey) {
  test::TempDir dir;
  const std::string file =
      dir.write("s.yaml", test::scenarioYaml("s", "runway: {segments: [{from_m: 0, condition: dry}]}\n"
                                                  "brakes: {pilot_pressure_MPa: 10, rise_time_s: -0.1}\n"));
  try {
    (void)loadScenarioFile(file, {});
    FAIL() << "accepted a negative rise time";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("brakes.rise_time_s"), std::string::npos) << e.what();
  }
}

// One --vary point's files are those of a single run with the same key set (exactly: the same text).
TEST(LoadsCommand, SweptPointsEqualSingleRuns) {
  test::TempDir dir;
  const std::string scenario = kSource + "/scenarios/dry.yaml";
  const std::string common = " --set end.time_max_s=3 --set controller.type=oracle";
  const test::CliOutcome swept = test::runLgsim("loads " + scenario + common +
                                                " --vary aircraft_overrides.cg_height_offset_m=0.2,0 --out " + (dir / "s").string());
  ASSERT_EQ(swept.exit_code, 0) << swept.output;
  const test::CliOutcome single = test::runLgsim("loads " + scenario + common + " --set aircraft_overrides.cg_height_offset_m=0.2" +
                                                 " --out " + (dir / "one").string());
  ASSERT_EQ(single.exit_code, 0) << single.output;
  EXPECT_EQ(test::readText(dir / "s" / "point_0" / "loads_summary.json"),
            test::readText(dir / "one" / "loads_summary.json"));
  EXPECT_EQ(test::readText(dir / "s" / "point_0" / "loads.csv"), test::readText(dir / "one" / "loads.csv"));
  const std::string table = test::readText(dir / "s" / "loads_vary.csv");
  std::istringstream lines(table);
  std::string header, row0, row1;
  std::getline(lines, header);
  std::getline(lines, row0);
  std::getline(lines, row1);
  EXPECT_EQ(header.rfind("aircraft_overrides.cg_height_offset_m,nose_load_peak_N,", 0), 0u) << header;
  EXPECT_EQ(row0.rfind("0.2,", 0), 0u);
  EXPECT_EQ(row1.rfind("0,", 0), 0u);
  EXPECT_NE(row0.substr(row0.find(',')), row1.substr(row1.find(',')));  // the two points differ
}

}  // namespace
}  // namespace lgsim
