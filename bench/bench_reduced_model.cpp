// Cost of the reduced model: one evaluation of its right-hand side, one model run (what the summary's real-time
// factor times) and one whole landing roll as `lgsim run` and the tuner do it (model run + metrics).
// Run: build/bench/bench_reduced_model --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Figures and method: bench/PERFORMANCE_REDUCED.md.
#include <benchmark/benchmark.h>

#include "controller/brake_system.hpp"
#include "models/reduced_model.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/runner.hpp"

namespace {

lgsim::Scenario load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return lgsim::loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", overrides);
}

void BM_ReducedModelRightHandSide(benchmark::State& state) {
  const lgsim::Scenario sc = load("paper_mixed_runway");
  lgsim::ReducedState s;
  s.x_m = 100.0;
  s.v_mps = 50.0;
  s.omega_radps = 0.9 * 50.0 / 0.35;
  s.pressure_Pa = 5e6;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lgsim::evaluateReducedModel(sc.setup.aircraft, sc.setup.runway, false, true, 1.0, s, 6e6));
    s.v_mps += 1e-12;  // a new state each time
  }
}
BENCHMARK(BM_ReducedModelRightHandSide);

/// The model's run alone (brake system assembled outside the timing is not possible per iteration: it is cheap).
void BM_ReducedModelRun(benchmark::State& state, const char* controller, const char* integrator) {
  const lgsim::Scenario sc = load("paper_mixed_runway", {std::string("controller.type=") + controller,
                                                        std::string("reduced_model.integrator=") + integrator});
  const lgsim::ReducedModel model;
  double simulated = 0.0;
  long steps = 0;
  for (auto _ : state) {
    lgsim::AntiSkidBrakeSystem brakes = lgsim::assembleBrakeSystem(sc.brakes);
    const lgsim::RunRecord rec = model.run(sc.setup, brakes);
    simulated += rec.t_end_s;
    steps = rec.steps;
    benchmark::DoNotOptimize(rec.x_end_m);
  }
  state.counters["sim_s_per_cpu_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK_CAPTURE(BM_ReducedModelRun, adrc_default, "adrc", "bs3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReducedModelRun, oracle_default, "oracle", "bs3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReducedModelRun, pbm_default, "pbm", "bs3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReducedModelRun, adrc_dopri5, "adrc", "dopri5")->Unit(benchmark::kMillisecond);

void BM_ReducedModelLandingRoll(benchmark::State& state, const char* controller) {
  const lgsim::Scenario sc = load("paper_mixed_runway", {std::string("controller.type=") + controller});
  double simulated = 0.0;
  for (auto _ : state) {
    const lgsim::RunResult r = lgsim::runScenario(sc);
    simulated += r.record.t_end_s;
    benchmark::DoNotOptimize(r.metrics.stop_distance_m);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_ReducedModelLandingRoll, oracle, "oracle")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReducedModelLandingRoll, adrc, "adrc")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
