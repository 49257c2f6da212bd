// PSO tuning of the ADRC on the reduced model (spec 7): the tuner lowers the fitness below the untuned
// defaults, and a tuning run is reproducible from its seed whatever the number of threads.
#include <gtest/gtest.h>

#include <array>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "controller/tuning/pso.hpp"
#include "scenarios/io/adrc_gains_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/tuning_objective.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

/// The standard landing on `runway` braked by the ADRC `p` at 1 kHz (the tuner replaces its five gains).
Scenario adrcLanding(Runway runway, const std::string& name, AdrcParams p = AdrcParams{}) {
  p.h0_s = 0.001;  // h0 = h (spec 10)
  return test::with(test::landing(std::move(runway), "reduced", name), test::controller(p, 0.001));
}

TEST(Tuning, ShortImprovedSwarmLowersItaeBelowTheTableThreeStart) {
  // The paper's set-up: printed compensation, Table 3 bounds, ITAE. The untuned start is the centre of
  // Table 3's box; a short swarm must find gains with a lower ITAE on the wet runway.
  AdrcParams base;
  base.compensation = AdrcCompensation::Printed;
  const TuningObjective objective({adrcLanding(test::uniformRunway("wet"), "wet", base)}, {});
  const PsoBounds bounds = adrcTuningBounds("table3");
  std::vector<double> centre;
  for (const auto& d : bounds.dimensions) centre.push_back(0.5 * (d.lower + d.upper));
  const double untuned = objective(centre);

  PsoSettings s;
  s.particles = 8;
  s.iterations = 4;
  s.seed = 7;
  s.threads = 2;
  const PsoResult r = runPso([&](const std::vector<double>& g) { return objective(g); }, bounds, s);
  EXPECT_EQ(r.failed_evaluations, 0u) << r.first_failure;
  EXPECT_LT(r.best_fitness, untuned);
  // The result is a real evaluation of its gains, not a stale number.
  EXPECT_DOUBLE_EQ(objective(r.best_position), r.best_fitness);
}

TEST(Tuning, SameSeedSameResultWithOneAndTwoThreads) {
  TuningObjectiveSettings log_scale;
  log_scale.log_scale = true;
  const TuningObjective objective({adrcLanding(test::iceToDryRunway(), "ice_to_dry")}, log_scale);
  PsoSettings s;
  s.particles = 4;
  s.iterations = 2;
  s.seed = 3;
  const auto fn = [&](const std::vector<double>& g) { return objective(g); };
  s.threads = 1;
  const PsoResult one = runPso(fn, adrcTuningBounds("wide"), s);
  s.threads = 2;
  const PsoResult two = runPso(fn, adrcTuningBounds("wide"), s);
  EXPECT_TRUE(one.sameOutcome(two));
}

TEST(Tuning, ShippedDefaultGainsAreThoseOfTheDocumentedTuningRun) {
  // controller/gains/adrc_default.yaml is the output of the README's tuning run; the code's defaults
  // must be its gains, so that what the README says was tuned is what runs.
  AdrcParams zero;
  zero.k1 = zero.k2 = zero.beta01 = zero.beta02 = zero.beta03 = 1.0;
  const AdrcParams file =
      loadAdrcGainsFile(std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml", zero);
  const AdrcParams defaults;
  for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(file.gains()[i], defaults.gains()[i]) << i;
  EXPECT_EQ(file.compensation, defaults.compensation);
}

TEST(Tuning, InvalidGainsAreAnErrorNotANumber) {
  const TuningObjective objective({adrcLanding(test::uniformRunway("dry"), "dry")}, {});
  EXPECT_ANY_THROW((void)objective({-1.0, 1.0, 100.0, 100.0, 100.0}));
}

TEST(Tuning, ObjectiveGivesExactlyTheItaeOfLgsimRunWithNoisyNoseWheelSensorsAndItsOwnSampleTime) {
  // What is tuned is what runs: the objective builds each scenario's own brake system (its sensors, its sample
  // time, its ADRC but for the five gains) with the one assembler that `lgsim run` uses. A scenario far from the
  // defaults (nose-wheel reference speed, noise, quantisation, latency; h = 2 ms) makes a difference visible.
  const test::TempDir dir("lgsim_tuning");
  const std::string file = dir.write(
      "noisy_mixed.yaml",
      test::scenarioYaml("noisy_mixed",
                         "model: reduced\n"
                         "runway:\n"
                         "  segments:\n"
                         "    - {from_m: 0, condition: dry}\n"
                         "    - {from_m: 300, condition: wet}\n"
                         "    - {from_m: 450, condition: ice}\n"
                         "controller: {type: adrc, sample_time_s: 0.002}\n"
                         "sensors: {ideal: false, ground_speed: nose_wheel, wheel_speed_noise_radps: 0.2,\n"
                         "          wheel_speed_quantum_radps: 0.05, latency_s: 0.002, seed: 7}\n"
                         "end: {speed_mps: 7, time_max_s: 120}\n"));
  const Scenario sc = loadScenarioFile(file);
  ASSERT_FALSE(sc.brakes.sensors.ideal);
  TuningObjectiveSettings settings;
  settings.fitness = TuningFitness::Itae;
  settings.log_scale = false;
  const TuningObjective objective({sc}, settings);
  // The ADRC's TD filter factor is the scenario's sample time (h0 = h, spec 10), not the 1 ms default.
  EXPECT_EQ(objective.base().h0_s, 0.002);
  const std::array<double, 5> defaults = AdrcParams{}.gains();
  const std::vector<double> position(defaults.begin(), defaults.end());
  const AdrcParams tuned = objective.paramsFor(position);
  EXPECT_EQ(tuned.h0_s, 0.002);
  const std::vector<TuningCaseResult> cases = objective.evaluate(position);
  ASSERT_EQ(cases.size(), 1u);
  ASSERT_TRUE(cases[0].stopped);  // so the ITAE fitness carries no time-limit penalty
  const double fitness = objective(position);
  EXPECT_EQ(fitness, cases[0].fitness);

  // The same scenario and gains through the CLI. summary.json is written by nlohmann::json, which prints a double
  // in the shortest form that reads back to the same double, so the comparison is exact.
  const std::string gains = (dir / "gains.yaml").string();
  writeAdrcGainsFile(gains, tuned, "test_tuning: the objective's position");
  // The default gains have at most 10 significant digits, which the gains file keeps (writeAdrcGainsFile prints
  // 10 significant digits, so a position with more would not survive the file).
  ASSERT_EQ(loadAdrcGainsFile(gains, AdrcParams{}).gains(), tuned.gains()) << "the gains file keeps every digit";
  const test::CliOutcome o = test::runLgsim("run " + file + " --gains " + gains + " --out " + (dir / "out").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json summary = nlohmann::json::parse(test::readText(dir / "out" / "summary.json"));
  ASSERT_TRUE(summary.at("stopped").get<bool>());
  EXPECT_EQ(summary.at("itae").get<double>(), fitness);

  // With the sensors made ideal the objective gives another fitness: a tuner that dropped the scenario's
  // sensors (the old bug) would fail the equality above.
  Scenario ideal = sc;
  ideal.brakes.sensors = SensorSettings{};
  ASSERT_TRUE(ideal.brakes.sensors.ideal);
  const double ideal_fitness = TuningObjective({ideal}, settings)(position);
  EXPECT_NE(ideal_fitness, fitness);
  std::cout << "ITAE with the scenario's sensors " << fitness << ", with ideal sensors " << ideal_fitness << "\n";
}

TEST(Tuning, AScenarioWithoutAnAdrcCannotBeTuned) {
  EXPECT_THROW(TuningObjective({test::landing(test::uniformRunway("dry"))}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace lgsim
