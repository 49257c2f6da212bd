// The tuner's case-by-case batch evaluation (scenarios/run/tuning_objective.hpp: TuningBatchEvaluator), which
// `lgsim tune` uses on several threads and under mpirun: it must give exactly what the particle-by-particle
// evaluation of TuningObjective gives, failures included, so the swarm's result does not depend on it.
#include <gtest/gtest.h>

#include "controller/tuning/pso.hpp"
#include "controller/tuning/thread_pool.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/tuning_objective.hpp"

namespace lgsim {
namespace {

Scenario loadAdrc(const std::string& name) {
  return loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml",
                          {"controller.type=adrc", "controller.compensation=canonical", "end.time_max_s=40"});
}

TuningObjective twoScenarioObjective() {
  TuningObjectiveSettings s;
  s.log_scale = true;
  s.fitness = TuningFitness::Iae;
  s.deep_skid_penalty = 1.0;
  return TuningObjective({loadAdrc("ice_to_dry"), loadAdrc("wet")}, s);
}

TEST(TuningBatch, EachCandidateGetsTheFitnessAndFailureOfTheSequentialEvaluation) {
  const TuningObjective objective = twoScenarioObjective();
  const std::vector<std::vector<double>> positions = {
      {3.17, 1.52, 2.60, 4.70, 5.51},  // near the shipped defaults
      {1.0, 0.0, 1.7, 3.0, 8.0},       // a corner of the wide bounds
      {3.0, 1.5},                      // malformed: the objective throws
      {4.5, 2.5, 3.5, 6.5, 3.5}};
  ThreadPool one(1);
  std::vector<std::size_t> all = {0, 1, 2, 3};
  std::vector<PsoEvaluation> sequential(positions.size());
  evaluatePsoPositions(one, [&](const std::vector<double>& g) { return objective(g); }, positions, all, sequential);

  TuningBatchEvaluator batch(objective, 2);
  for (int round = 0; round < 2; ++round) {  // the second round runs in the longest-first order of the first
    const std::vector<PsoEvaluation> cases = batch(positions);
    ASSERT_EQ(cases.size(), positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      EXPECT_EQ(cases[i].failed, sequential[i].failed) << i;
      EXPECT_EQ(cases[i].failure, sequential[i].failure) << i;
      if (!sequential[i].failed) EXPECT_EQ(cases[i].fitness, sequential[i].fitness) << i;  // bit for bit
    }
  }
  EXPECT_TRUE(sequential[2].failed);
  EXPECT_FALSE(sequential[0].failed);
}

TEST(TuningBatch, TheSwarmWithTheBatchHookOnTwoThreadsIsTheSwarmOnOne) {
  const TuningObjective objective = twoScenarioObjective();
  PsoSettings s;
  s.particles = 4;
  s.iterations = 2;
  s.seed = 8;
  s.threads = 1;
  const auto fn = [&](const std::vector<double>& g) { return objective(g); };
  const PsoResult plain = runPso(fn, adrcTuningBounds("wide"), s);
  TuningBatchEvaluator batch(objective, 2);
  PsoHooks hooks;
  hooks.evaluate_batch = [&](const std::vector<std::vector<double>>& p) { return batch(p); };
  const PsoResult hooked = runPso(fn, adrcTuningBounds("wide"), s, hooks);
  EXPECT_TRUE(plain.sameOutcome(hooked));
  EXPECT_EQ(plain.evaluations, 8u);
}

}  // namespace
}  // namespace lgsim
