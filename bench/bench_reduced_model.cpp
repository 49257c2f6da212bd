// Cost of the reduced model: one evaluation of its right-hand side, and one whole landing roll.
// Run: build/bench/bench_reduced_model --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "models/reduced_model.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/io/scenario_file.hpp"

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
