// `lgsim robustness`: controllers on the same Monte Carlo of spec 11's robustness set (issue 10), with the
// locked-wheel protection on, off or both; robustness.csv (one row per run, with its `lgsim run` command),
// robustness.json and robustness.md. Also the perturbed plants of `lgsim tune --robust-samples`.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/scenario.hpp"

namespace lgsim::cli {

struct RobustnessOptions {
  std::string scenario = "scenarios/paper_mixed_runway.yaml";
  std::vector<std::string> controller_files;  // one case each; none: the scenario's controller (with --set)
  std::vector<std::string> overrides;         // --set, every run
  std::size_t samples = 500;
  unsigned long long seed = 1;
  std::string model;                          // empty: the scenario's
  std::string protection = "both";            // on | off | both
  int threads = 0;
  std::string out_dir;
  bool progress = false;  // --progress: the progress line also when stderr is not a terminal
};

/// The keys every robustness run sets before the command's --set (README, "Robustness"): the anti-skid stays
/// on down to 4 m/s and the run ends at 5 m/s, so a noisy nose-wheel reference never hands the pilot's full
/// pressure back while the aircraft still rolls (a locked wheel on ice cannot stop it: bench/SCALING.md).
[[nodiscard]] const std::vector<std::string>& robustnessBaseOverrides();

CLI::App* addRobustnessCommand(CLI::App& app, RobustnessOptions& options);
int runRobustnessCommand(const RobustnessOptions& options);

/// `lgsim tune --robust-samples K`: samples 0..K-1 of the robustness set for `seed`, each loaded from `scenario`
/// with `overrides` (the tuning's own) then the sample's draws. Throws InputError for a bad value.
[[nodiscard]] std::vector<Scenario> robustTuningScenarios(const std::string& scenario,
                                                          const std::vector<std::string>& overrides, std::size_t count,
                                                          std::uint64_t seed);

}  // namespace lgsim::cli
