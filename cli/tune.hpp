// `lgsim tune`: PSO tuning of the ADRC gains (spec 7, the paper's section 4.2).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lgsim::cli {

struct TuneOptions {
  bool progress = false;  ///< --progress: the progress line also when stderr is not a terminal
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
};

/// Adds the subcommand to the app; returns it.
CLI::App* addTuneCommand(CLI::App& app, TuneOptions& options);

/// Runs it. Throws InputError for bad input.
int runTuneCommand(const TuneOptions& options);

}  // namespace lgsim::cli
