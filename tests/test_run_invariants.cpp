// A run checks its own invariants before it reports success (scenarios/run/invariants.hpp): a physically
// impossible record is an error naming the time and the quantity, and aircraft data that would lift a gear off
// the ground are refused when the scenario is loaded.
#include <gtest/gtest.h>

#include <fstream>

#include "gear_dynamics/errors.hpp"
#include "scenarios/run/invariants.hpp"
#include "scenarios/run/runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

/// A short real run of the reduced model, whose record the tests then break one quantity at a time.
RunResult shortRun() {
  Scenario sc = test::landing(test::uniformRunway("dry"));
  sc.setup.end.time_max_s = 1.0;
  return runScenarioKeepingSamples(sc);
}

TEST(RunInvariants, AnOrdinaryRunPassesAndReportsItsLowestSlip) {
  const RunResult r = shortRun();
  EXPECT_NO_THROW(checkRunInvariants(test::landing(test::uniformRunway("dry")), r.record, r.metrics));
  EXPECT_LE(r.metrics.slip_min, r.metrics.peak_slip);
  EXPECT_GE(r.metrics.slip_min, 0.0);  // the oracle brakes from the first sample: the wheel never over-spins
}

TEST(RunInvariants, ANegativeNoseLoadInTheReducedModelIsAnErrorNamingTheTime) {
  const Scenario sc = test::landing(test::uniformRunway("dry"));
  RunResult r = shortRun();
  r.record.control[250].Fz_nose_N = -10.0;
  try {
    checkRunInvariants(sc, r.record, r.metrics);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("t = 0.25 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nose-gear load"), std::string::npos) << e.what();
  }
}

TEST(RunInvariants, ASlipBelowTheFloorOrANonFiniteValueIsAnError) {
  const Scenario sc = test::landing(test::uniformRunway("dry"));
  RunResult r = shortRun();
  RunRecord over_spin = r.record;
  over_spin.control[100].slip = kSlipFloor - 0.01;
  EXPECT_THROW(checkRunInvariants(sc, over_spin, r.metrics), SimulationError);
  RunRecord nan_row = r.record;
  nan_row.rows[5].mu = std::nan("");
  EXPECT_THROW(checkRunInvariants(sc, nan_row, r.metrics), SimulationError);
}

TEST(RunInvariants, AReducedModelStopShorterThanItsPhysicalLimitIsAnError) {
  const Scenario sc = test::landing(test::uniformRunway("dry"));
  RunResult r = shortRun();
  RunMetrics beyond = r.metrics;
  beyond.stop_distance_m = 400.0;
  beyond.ideal_stop_distance_m = 428.3;
  beyond.braking_efficiency = beyond.ideal_stop_distance_m / beyond.stop_distance_m;  // 1.07
  EXPECT_THROW(checkRunInvariants(sc, r.record, beyond), SimulationError);
}

TEST(RunInvariants, AircraftDataThatLiftAGearOffTheGroundAreBadInputAtLoadTime) {
  // The nose gear 5 cm ahead of the CG and the thrust line 40 m above it: the quasi-static main load of Eqs. 2-3 is
  // negative at 7 m/s, so the aircraft would tip over; before the check this ran to exit 0 with efficiency > 1.
  test::TempDir dir;
  std::string text = test::readText(test::referenceAircraftFile());
  text.replace(text.find("nose_gear_ahead_m: 3.9"), 22, "nose_gear_ahead_m: 0.05");
  text.replace(text.find("thrust_line_above_cg_m: 0.1"), 27, "thrust_line_above_cg_m: 40");
  std::ofstream(dir.path() / "tipping.yaml") << text;
  std::ofstream(dir.path() / "s.yaml") << "name: tipping\naircraft: " << (dir.path() / "tipping.yaml").string()
                                       << "\ninitial: {speed_mps: 72}\nrunway:\n  segments:\n    - {from_m: 0, condition: dry}\n";
  const test::CliOutcome o = test::runLgsim("run " + (dir.path() / "s.yaml").string() + " --out " +
                                            (dir.path() / "out").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("s.yaml:2: key 'aircraft'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("main-gear load"), std::string::npos) << o.output;
}

// A touchdown nose up past the tip-back angle atan(a / hc) is close to sitting back from the start (the tail
// would strike): known at load time, so bad input naming initial.pitch_deg, on both multibody models. A CG 2 m high
// makes the angle 16.7 deg: 18 deg is refused, 16 deg runs.
TEST(RunInvariants, ATouchdownPastTheTipBackAngleIsBadInputAtLoadTime) {
  test::TempDir dir;
  const std::string touchdown = "run " + std::string(LGSIM_SOURCE_DIR) + "/scenarios/touchdown_dry.yaml " +
                                "--set aircraft.geometry.cg_height_m=2 --set end.time_max_s=3";
  for (const char* model : {"multibody", "multibody3d"}) {
    const std::string out = (dir.path() / model).string();
    const test::CliOutcome past =
        test::runLgsim(touchdown + " --set model=" + model + " --set initial.pitch_deg=18 --out " + out);
    EXPECT_EQ(past.exit_code, 2) << past.output;
    EXPECT_NE(past.output.find("key 'initial.pitch_deg'"), std::string::npos) << past.output;
    EXPECT_NE(past.output.find("tip-back angle"), std::string::npos) << past.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    const test::CliOutcome below =
        test::runLgsim(touchdown + " --set model=" + model + " --set initial.pitch_deg=16 --out " + out);
    EXPECT_EQ(below.exit_code, 0) << model << "\n" << below.output;
  }
}

}  // namespace
}  // namespace lgsim
