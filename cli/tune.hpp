// `lgsim tune`: PSO tuning of the ADRC gains (spec 7, the paper's section 4.2).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lgsim::cli {

struct TuneOptions {
  std::string scenario;
  std::vector<std::string> more_scenarios;
  std::string algorithm = "improved";
  int particles = 50;
  int iterations = 50;
  unsigned long long seed = 1;
  int threads = 0;
  std::string model;  // empty: each scenario's own
  std::vector<std::string> overrides;  // --set, applied to every scenario
  bool both_tire_laws = false;
  std::vector<std::string> valve_variants;  // "delay_s:lag_s": each scenario also with this plant valve         // each reduced-model scenario with instantaneous and relaxed slip
  std::string fitness = "itae";
  std::string combine = "sum";
  std::string bounds = "table3";
  std::string compensation;  // empty: printed for table3 bounds, canonical for wide
  double skid_penalty = 0.0;
  double lock_penalty = 0.0;
  double recovery_penalty = 0.0;
  std::string base_gains;
  std::string out_dir;
  bool compare_algorithms = false;
  int seeds = 10;
  bool seeds_given = false;  // --seeds on the command line (it only applies with --compare-algorithms)
  bool plot = false;  // --plot: convergence figures and DIR/report.html
  // Issue 10: which controller is tuned, and the robustness term over fixed perturbed plants of spec 11.
  std::string controller = "adrc";  // adrc | pbm | pid | linear_adrc (scenarios/run/tunable_controller.hpp)
  bool bounds_given = false;        // --bounds on the command line (only the ADRC has table3)
  std::size_t robust_samples = 0;   // K: each candidate also on robustness samples 0..K-1
  unsigned long long robust_seed = 1;
  std::string robust_combine = "mean";  // mean | worst over the K plants, added to the nominal fitness
};

/// Adds the subcommand to the app; returns it.
CLI::App* addTuneCommand(CLI::App& app, TuneOptions& options);

/// Runs it. Throws InputError for bad input.
int runTuneCommand(const TuneOptions& options);

}  // namespace lgsim::cli
