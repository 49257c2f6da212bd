// Cost of the multibody model (spec 5): one evaluation of the equations of motion at a rolling,
// braking state, and one whole landing roll on the mixed runway.
// Run: build/bench/bench_multibody --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (medians on a shared machine; bench/INTEGRATORS.md has the integrator study these feed.)
#include <benchmark/benchmark.h>

#include "models/multibody/landing_system.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/io/scenario_file.hpp"

namespace {

lgsim::Scenario load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return lgsim::loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", overrides);
}

/// realize(Acceleration) after invalidating everything from Stage::Position up: what one stage of an
/// explicit integrator costs (forces, articulated-body solve, the elements' z derivatives).
void BM_MultibodyEquationsOfMotion(benchmark::State& state) {
  const lgsim::Scenario sc = load("paper_mixed_runway", {"model=multibody"});
  lgsim::mb::LandingSystem sys(sc.setup.aircraft, sc.setup.runway, sc.setup.chute, {true, sc.setup.multibody.tire_relaxation});
  // Rolling at 50 m/s, braking at 5 MPa with the main wheel at 10 % slip.
  SimTK::State s = sys.makeTrimmedState(50.0);
  sys.system().realize(s, SimTK::Stage::Velocity);
  const auto& main = sys.wheel(lgsim::mb::Leg::Main);
  main.setOneU(s, 0, 0.9 * main.getOneU(s, 0));
  sys.tire(lgsim::mb::Leg::Main).setRelaxedSlip(s, 0.1);
  sys.brake(lgsim::mb::Leg::Main).setPressure(s, 5e6);
  sys.brake(lgsim::mb::Leg::Main).setValveCommand(s, 5e6);
  sys.system().realize(s, SimTK::Stage::Acceleration);
  for (auto _ : state) {
    s.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);
    sys.system().realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getYDot()[0]);
  }
}
BENCHMARK(BM_MultibodyEquationsOfMotion);

void BM_MultibodyLandingRoll(benchmark::State& state, const char* scenario, const char* controller) {
  const lgsim::Scenario sc = load(scenario, {"model=multibody", std::string("controller.type=") + controller});
  double simulated = 0.0, steps = 0.0;
  for (auto _ : state) {
    const lgsim::RunResult r = lgsim::runScenario(sc);
    simulated += r.record.t_end_s;
    steps += double(r.record.steps);
    benchmark::DoNotOptimize(r.metrics.stop_distance_m);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, mixed_oracle, "paper_mixed_runway", "oracle")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, mixed_adrc, "paper_mixed_runway", "adrc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, dry_oracle, "dry", "oracle")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
