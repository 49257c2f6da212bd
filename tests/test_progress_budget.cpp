// No hang on accepted values (issue "Reliability"): values that are simply unphysical for an aircraft wheel or
// tire are bad input with the physical reason (docs/model.md 2.4), and a run whose equations are too stiff to
// finish ends with a SimulationError naming the time, the rate and the likely parameter (docs/model.md 4.5).
// Before the fix the first two cases hung (a wheel of 1e-6 kg m^2 on the reduced model, a tire of 1 N/m on the
// monolithic multibody model) and the others ran for hours or had no budget key.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/runner.hpp"
#include "tests/support/files.hpp"

namespace lgsim {
namespace {

/// The reference aircraft with the first `key: old` replaced by `key: value` (after `after`, e.g. "main:").
std::string aircraftWith(const std::string& key, const std::string& value, const std::string& after = "") {
  std::string text = test::readText(test::referenceAircraftFile());
  const std::size_t from = after.empty() ? 0 : text.find(after);
  const std::size_t at = text.find(key + ":", from);
  const std::size_t end = text.find_first_of(" #\n", at + key.size() + 2);
  text.replace(at, end - at, key + ": " + value);
  return text;
}

struct Case {
  test::TempDir dir{"lgsim_budget"};
  std::string scenario(const std::string& aircraft_text, const std::string& sections) {
    const std::string ac = dir.write("aircraft.yaml", aircraft_text);
    return dir.write("s.yaml", "name: s\naircraft: " + ac + "\ninitial: {speed_mps: 72}\n" + sections);
  }
};

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(RangeLimits, AWheelOfAMicroKgM2IsBadInputWithItsPhysicalReason) {
  Case c;
  const std::string f = c.scenario(aircraftWith("spin_inertia_kgm2", "1e-6", "main:"),
                                   "runway:\n  segments:\n    - {from_m: 0, condition: dry}\n");
  try {
    (void)loadScenarioFile(f, {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("gear.main.wheel.spin_inertia_kgm2"), std::string::npos) << m;
    EXPECT_NE(m.find("[0.01, 10000]"), std::string::npos) << m;
    EXPECT_NE(m.find("too stiff to integrate"), std::string::npos) << m;  // the reason
  }
}

TEST(RangeLimits, ATireOfOneNewtonPerMetreIsBadInputWithItsPhysicalReason) {
  Case c;
  const std::string f = c.scenario(aircraftWith("stiffness_Npm", "1", "main:"),
                                   "runway:\n  segments:\n    - {from_m: 0, condition: dry}\nmodel: multibody\n");
  const std::string m = messageOf([&] { (void)loadScenarioFile(f, {}); });
  EXPECT_NE(m.find("gear.main.tire.stiffness_Npm"), std::string::npos) << m;
  EXPECT_NE(m.find("pressed flat"), std::string::npos) << m;
}

TEST(RangeLimits, ATireThatCannotCarryItsStaticLoadIsBadInput) {
  // 1e4 N/m passes the floor but deflects 6.4 m under the main tire's 63.8 kN (docs/model.md 2.3): the static
  // check asks for k_t >= 2 Fz / R0 = 3.36e5 N/m, and a tire just above it is accepted.
  Case c;
  const std::string runway = "runway:\n  segments:\n    - {from_m: 0, condition: dry}\nmodel: multibody\n";
  const std::string m = messageOf([&] { (void)loadScenarioFile(c.scenario(aircraftWith("stiffness_Npm", "1e4", "main:"), runway), {}); });
  EXPECT_NE(m.find("gear.main.tire.stiffness_Npm"), std::string::npos) << m;
  EXPECT_NE(m.find("half its free radius"), std::string::npos) << m;
  const double needed = 2.0 * 15000.0 * 9.81 * 3.9 / 4.5 / 2.0 / 0.38;
  EXPECT_NO_THROW((void)loadScenarioFile(c.scenario(aircraftWith("stiffness_Npm", std::to_string(1.01 * needed), "main:"),
                                                    runway), {}));
  EXPECT_THROW((void)loadScenarioFile(c.scenario(aircraftWith("stiffness_Npm", std::to_string(0.99 * needed), "main:"),
                                                 runway), {}),
               InputError);
}

TEST(RangeLimits, AMassOverrideTheTiresCannotCarryIsBadInputAtItsKey) {
  // 1e6 kg on the reference tires: 4.3 MN a main tire, 22 m of deflection at 2e6 N/m.
  Case c;
  const std::string f = c.scenario(test::readText(test::referenceAircraftFile()),
                                   "runway:\n  segments:\n    - {from_m: 0, condition: dry}\n"
                                   "aircraft_overrides: {mass_kg: 1e6}\n");
  const std::string m = messageOf([&] { (void)loadScenarioFile(f, {}); });
  EXPECT_NE(m.find("aircraft_overrides.mass_kg"), std::string::npos) << m;
  EXPECT_NE(m.find("half its free radius"), std::string::npos) << m;
}

TEST(ProgressBudget, ALightWheelOnASteepFrictionLawEndsWithTheDefaultBudgetNamingTheWheel) {
  // Both values are inside their ranges (the spin-inertia floor, the steepest custom B): the wheel's spin time
  // constant is about 10 ns at low speed, some 1e7 steps per simulated second; without the budget the run took
  // hours. The default budget (2e6 steps per simulated second) ends it after 2e5 steps.
  Case c;
  const std::string f = c.scenario(aircraftWith("spin_inertia_kgm2", "0.01", "main:"),
                                   "runway:\n  segments:\n    - {from_m: 0, condition: custom, B: 1000, C: 1.9, D: 0.8}\n");
  const Scenario sc = loadScenarioFile(f, {});
  try {
    (void)runScenario(sc);
    FAIL() << "the run finished";
  } catch (const SimulationError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(std::regex_search(m, std::regex("took [0-9.e+]+ steps per simulated second at t = [0-9.e-]+ s"))) << m;
    EXPECT_NE(m.find("reduced_model.max_steps_per_sim_s = 2e+06"), std::string::npos) << m;
    EXPECT_NE(m.find("gear.main.wheel.spin_inertia_kgm2"), std::string::npos) << m;
  }
}

TEST(ProgressBudget, TheReducedStepBudgetIsAScenarioKey) {
  // The light wheel alone (0.01 kg m^2, dry) needs about 1.5e5 steps per simulated second: it finishes under the
  // default budget and ends under a budget of 1e4.
  Case c;
  const std::string ac = aircraftWith("spin_inertia_kgm2", "0.01", "main:");
  const std::string base = "runway:\n  segments:\n    - {from_m: 0, condition: dry}\nend: {time_max_s: 2}\n";
  EXPECT_NO_THROW((void)runScenario(loadScenarioFile(c.scenario(ac, base), {})));
  const Scenario tight = loadScenarioFile(c.scenario(ac, base + "reduced_model: {max_steps_per_sim_s: 1e4}\n"), {});
  const std::string m = messageOf([&] { (void)runScenario(tight); });
  EXPECT_NE(m.find("steps per simulated second"), std::string::npos) << m;
  EXPECT_NE(m.find("reduced_model.max_steps_per_sim_s = 10000"), std::string::npos) << m;
}

TEST(ProgressBudget, TheWallTimeBudgetIsABackstopInBothModels) {
  // A budget of a microsecond of wall time per simulated second: no run can keep it (a window of 0.1 s of
  // simulated time may take 0.1 us).
  Case c;
  const std::string ac = test::readText(test::referenceAircraftFile());
  const std::string base = "runway:\n  segments:\n    - {from_m: 0, condition: dry}\nend: {time_max_s: 2}\n";
  for (const std::string& section : {std::string("reduced_model"), std::string("multibody")}) {
    const Scenario sc = loadScenarioFile(
        c.scenario(ac, base + "model: " + (section == "reduced_model" ? "reduced" : "multibody") + "\n" + section +
                           ": {max_wall_s_per_sim_s: 1e-6}\n"),
        {});
    const std::string m = messageOf([&] { (void)runScenario(sc); });
    EXPECT_NE(m.find("s of wall time"), std::string::npos) << section << ": " << m;
    EXPECT_NE(m.find("too slow to finish"), std::string::npos) << section << ": " << m;
    EXPECT_NE(m.find(section + ".max_wall_s_per_sim_s"), std::string::npos) << m;
  }
}

TEST(ProgressBudget, AStiffMultibodyRunEndsNamingTheTireAndStrutStiffnesses) {
  // Both couplings, a budget below what the tight accuracy asks for: the message names the multibody suspects.
  Case c;
  const std::string ac = test::readText(test::referenceAircraftFile());
  for (const std::string coupling : {"monolithic", "multirate"}) {
    const Scenario sc = loadScenarioFile(
        c.scenario(ac, "runway:\n  segments:\n    - {from_m: 0, condition: dry}\nend: {time_max_s: 1}\nmodel: multibody\n"
                       "multibody: {coupling: " + coupling + ", accuracy: 1e-10, max_steps_per_sim_s: 2000}\n"),
        {});
    const std::string m = messageOf([&] { (void)runScenario(sc); });
    EXPECT_NE(m.find("steps per simulated second"), std::string::npos) << coupling << ": " << m;
    EXPECT_NE(m.find("multibody.max_steps_per_sim_s = 2000"), std::string::npos) << m;
    EXPECT_NE(m.find("tire.stiffness_Npm"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace lgsim
