// PSO tuning of the ADRC on the reduced model (spec 7): the tuner lowers the fitness below the untuned
// defaults, and a tuning run is reproducible from its seed whatever the number of threads.
#include <gtest/gtest.h>

#include "controller/adrc_gains_file.hpp"
#include "controller/tuning/pso.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/tuning_objective.hpp"

namespace lgsim {
namespace {

Scenario load(const std::string& name) {
  return loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

TEST(Tuning, ShortImprovedSwarmLowersItaeBelowTheTableThreeStart) {
  // The paper's set-up: printed compensation, Table 3 bounds, ITAE. The untuned start is the centre of
  // Table 3's box; a short swarm must find gains with a lower ITAE on the wet runway.
  AdrcParams base;
  base.compensation = AdrcCompensation::Printed;
  const TuningObjective objective({load("wet")}, base, {});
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
  const TuningObjective objective({load("ice_to_dry")}, AdrcParams{}, log_scale);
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
  const TuningObjective objective({load("dry")}, AdrcParams{}, {});
  EXPECT_ANY_THROW((void)objective({-1.0, 1.0, 100.0, 100.0, 100.0}));
}

}  // namespace
}  // namespace lgsim
