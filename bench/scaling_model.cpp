// The speed-up a thread pool can reach on `lgsim sweep` and `lgsim tune`, from the work itself rather than from
// wall clocks (bench/SCALING.md): every task (a sweep sample; a tuning candidate on one scenario) runs once on
// this thread and its CPU time is measured (CLOCK_THREAD_CPUTIME_ID: what the task costs, not how long a loaded
// machine made it wait); then the pool's schedule is replayed on P workers (each free worker takes the next
// task in the pool's order) and the speed-up is the total work over the makespan. For the tuner, each iteration is
// a barrier (the swarm moves only when every candidate is evaluated), and two schedules are replayed: one task per
// candidate in particle order (lgsim before the case-by-case evaluator) and one task per (candidate, scenario),
// longest first by the previous iteration's cost (TuningBatchEvaluator).
//
//   scaling_model sweep SCENARIO SAMPLES SEED [--robustness] [P]
//   scaling_model tune PARTICLES ITERATIONS SEED [P]      (the README's tuning set-up, six landings)
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <queue>
#include <string>
#include <vector>

#include "controller/tuning/pso.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/sweep.hpp"
#include "scenarios/run/tuning_objective.hpp"

namespace {

double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Makespan of a list schedule: each of p workers, when free, takes the next cost in `order`.
double makespan(const std::vector<double>& costs_in_order, int p) {
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (int k = 0; k < p; ++k) free_at.push(0.0);
  double end = 0.0;
  for (double c : costs_in_order) {
    const double t = free_at.top() + c;
    free_at.pop();
    free_at.push(t);
    end = std::max(end, t);
  }
  return end;
}

int sweepModel(int argc, char** argv) {
  if (argc < 5) return 2;
  lgsim::SweepSettings s;
  s.samples = std::stoul(argv[3]);
  s.seed = std::stoull(argv[4]);
  int p = 2;
  for (int k = 5; k < argc; ++k) {
    if (std::string(argv[k]) == "--robustness") s.robustness = true;
    else p = std::atoi(argv[k]);
  }
  if (!s.robustness) s.vary = {{"initial.speed_mps", {lgsim::SweepDistributionKind::Uniform, 62.0, 82.0, {}}}};
  const std::string file = argv[2];
  const lgsim::SweepPlan plan = lgsim::drawSweepPlan(s);
  std::vector<double> cost;
  for (const auto& sample : plan.samples) {
    const double t0 = threadCpu();
    (void)lgsim::evaluateSweepSample(sample, [&](const lgsim::SweepSample& x) { return lgsim::loadScenarioFile(file, x.overrides); });
    cost.push_back(threadCpu() - t0);
  }
  const double total = std::accumulate(cost.begin(), cost.end(), 0.0);
  const double span = makespan(cost, p);
  std::printf("sweep: %zu samples, work %.3f s, longest sample %.3f s, makespan on %d workers %.3f s: speed-up %.3f\n",
              cost.size(), total, *std::max_element(cost.begin(), cost.end()), p, span, total / span);
  return 0;
}

int tuneModel(int argc, char** argv) {
  if (argc < 5) return 2;
  const int particles = std::atoi(argv[2]);
  const int iterations = std::atoi(argv[3]);
  const std::uint64_t seed = std::stoull(argv[4]);
  const int p = argc > 5 ? std::atoi(argv[5]) : 2;
  // The README's tuning set-up (the shipped defaults' run): three scenarios, each with both tire laws.
  const std::string dir = std::string(LGSIM_SOURCE_DIR) + "/scenarios/";
  const std::vector<std::string> overrides = {"controller.type=adrc", "controller.compensation=canonical",
                                              "anti_skid.off_speed_mps=4", "end.speed_mps=4"};
  std::vector<lgsim::Scenario> scenarios;
  for (const char* name : {"paper_mixed_runway", "ice_to_dry", "wet"}) {
    scenarios.push_back(lgsim::loadScenarioFile(dir + name + ".yaml", overrides));
    lgsim::Scenario other = scenarios.back();
    other.setup.reduced.tire_relaxation = !other.setup.reduced.tire_relaxation;
    scenarios.push_back(other);
  }
  lgsim::TuningObjectiveSettings ts;
  ts.fitness = lgsim::TuningFitness::Iae;
  ts.deep_skid_penalty = 1.0;
  ts.lock_penalty = 10.0;
  ts.recovery_penalty_per_s = 10.0;
  ts.log_scale = true;
  const lgsim::TuningObjective objective(scenarios, ts);
  const std::size_t n_cases = scenarios.size();

  double work = 0.0, span_particles = 0.0, span_cases = 0.0;
  std::vector<double> previous;  // by candidate * cases + case
  lgsim::PsoHooks hooks;
  hooks.evaluate_batch = [&](const std::vector<std::vector<double>>& positions) {
    std::vector<lgsim::PsoEvaluation> out(positions.size());
    std::vector<double> cost(positions.size() * n_cases, 0.0);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      std::vector<lgsim::TuningCaseResult> cases;
      for (std::size_t k = 0; k < n_cases && !out[i].failed; ++k) {
        const double t0 = threadCpu();
        try {
          cases.push_back(objective.evaluateCase(positions[i], k));
        } catch (const std::exception& e) {
          out[i] = lgsim::PsoEvaluation::thrown(e.what());
        }
        cost[i * n_cases + k] = threadCpu() - t0;
      }
      if (!out[i].failed) out[i].fitness = objective.combine(cases);
    }
    // A failing candidate's later cases do not run here (the case-by-case pool runs them and discards them: a
    // little extra work this model leaves out; failures are rare).
    std::vector<double> per_candidate(positions.size(), 0.0);
    for (std::size_t i = 0; i < positions.size(); ++i)
      for (std::size_t k = 0; k < n_cases; ++k) per_candidate[i] += cost[i * n_cases + k];
    const double batch_work = std::accumulate(per_candidate.begin(), per_candidate.end(), 0.0);
    work += batch_work;
    span_particles += makespan(per_candidate, p);
    std::vector<std::size_t> order(cost.size());
    std::iota(order.begin(), order.end(), 0);
    if (previous.size() == cost.size())
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return previous[a] > previous[b]; });
    std::vector<double> ordered;
    for (std::size_t j : order) ordered.push_back(cost[j]);
    span_cases += makespan(ordered, p);
    previous = cost;
    return out;
  };
  lgsim::PsoSettings ps;
  ps.particles = particles;
  ps.iterations = iterations;
  ps.seed = seed;
  (void)lgsim::runPso([&](const std::vector<double>& g) { return objective(g); }, lgsim::adrcTuningBounds("wide"), ps, hooks);
  std::printf("tune: %d particles x %d iterations x %zu landings, work %.2f s; on %d workers: one task per candidate "
              "speed-up %.3f, case by case longest first %.3f\n",
              particles, iterations, n_cases, work, p, work / span_particles, work / span_cases);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  int rc = 2;
  if (mode == "sweep") rc = sweepModel(argc, argv);
  if (mode == "tune") rc = tuneModel(argc, argv);
  if (rc == 2) std::cerr << "usage: scaling_model sweep SCENARIO SAMPLES SEED [--robustness] [P] | tune PARTICLES ITERATIONS SEED [P]\n";
  return rc;
}
