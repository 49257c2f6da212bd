// Cost of the multibody model (spec 5): one evaluation of the equations of motion at a rolling,
// braking state (monolithic and multirate elements), one controller period of the wheel sub-model, and whole
// landing rolls with each coupling (multibody.coupling). Figures: bench/PERFORMANCE_MULTIBODY.md.
// Run: build/bench/bench_multibody --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (medians on a shared machine; bench/INTEGRATORS.md has the integrator study these feed.)
#include <benchmark/benchmark.h>

#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/wheel_spin_submodel.hpp"
#include "models/multibody/landing_system.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/io/scenario_file.hpp"

namespace {

lgsim::Scenario load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return lgsim::loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", overrides);
}

/// realize(Acceleration) after invalidating everything from Stage::Position up: what one stage of an
/// explicit integrator costs (forces, articulated-body solve, the elements' z derivatives).
void BM_MultibodyEquationsOfMotion(benchmark::State& state, bool multirate) {
  const lgsim::Scenario sc = load("paper_mixed_runway", {"model=multibody"});
  lgsim::mb::LandingSystem sys(sc.setup.aircraft, sc.setup.runway, sc.setup.chute,
                               {true, sc.setup.multibody.tire_relaxation, 0.0, multirate});
  // Rolling at 50 m/s, braking at 5 MPa with the main wheel at 10 % slip.
  SimTK::State s = sys.makeTrimmedState(50.0);
  sys.system().realize(s, SimTK::Stage::Velocity);
  const auto& main = sys.wheel(lgsim::mb::Leg::Main);
  main.setOneU(s, 0, 0.9 * main.getOneU(s, 0));
  sys.tire(lgsim::mb::Leg::Main).setRelaxedSlip(s, 0.1);
  sys.brake(lgsim::mb::Leg::Main).setPressure(s, 5e6);
  sys.brake(lgsim::mb::Leg::Main).setValveCommand(s, 5e6);
  sys.tire(lgsim::mb::Leg::Main).setHeldFriction(s, 0.8);
  sys.brake(lgsim::mb::Leg::Main).setHeldStrutTorque(s, 9000.0);
  sys.system().realize(s, SimTK::Stage::Acceleration);
  for (auto _ : state) {
    s.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);
    sys.system().realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getYDot()[0]);
  }
}
BENCHMARK_CAPTURE(BM_MultibodyEquationsOfMotion, monolithic, false);
BENCHMARK_CAPTURE(BM_MultibodyEquationsOfMotion, multirate, true);

/// One controller period (1 ms) of the main wheel's sub-model at the default two RK4 steps, braking on dry.
void BM_WheelSubmodelPeriod(benchmark::State& state) {
  lgsim::WheelSubmodelParams p;
  p.spin_inertia_kgm2 = 7.2;
  p.bearing_damping_Nms = 2.0;
  lgsim::WheelSubmodelInputs in{50.0, -7.0, 9e4, 100.0, 0.0, 0.0, 0.45, 5e6};
  lgsim::WheelSubmodelState x{0.9 * 50.0 / 0.45, 0.1, 5e6};
  const lgsim::PacejkaCoefficients dry{10.0, 1.9, 0.8};
  auto mu = [&dry](double slip, double) { return dry.mu(slip); };
  for (auto _ : state) {
    lgsim::WheelSubmodelIntegrals acc;
    lgsim::WheelSubmodelState y = x;
    lgsim::advanceWheelSubmodel(p, in, mu, y, acc, 0.0, 0.0005, 2);
    benchmark::DoNotOptimize(y.omega_radps);
    benchmark::DoNotOptimize(acc.mu_load_Ns);
  }
}
BENCHMARK(BM_WheelSubmodelPeriod);

void BM_MultibodyLandingRoll(benchmark::State& state, const char* scenario, const char* controller, const char* coupling) {
  const lgsim::Scenario sc = load(scenario, {"model=multibody", std::string("controller.type=") + controller,
                                             std::string("multibody.coupling=") + coupling});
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
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, mixed_oracle_monolithic, "paper_mixed_runway", "oracle", "monolithic")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, mixed_adrc_monolithic, "paper_mixed_runway", "adrc", "monolithic")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, dry_oracle_monolithic, "dry", "oracle", "monolithic")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, mixed_oracle_multirate, "paper_mixed_runway", "oracle", "multirate")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, mixed_adrc_multirate, "paper_mixed_runway", "adrc", "multirate")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MultibodyLandingRoll, dry_oracle_multirate, "dry", "oracle", "multirate")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
