// `lgsim validate [SCENARIO...] [--controller C,...] [--tolerances FILE] [--set ...] --out DIR` (issue 11): each
// scenario on both models with the same controller, compared within the tolerances file's tolerances
// (scenarios/run/validation.hpp); DIR/validation.csv and DIR/validation.md. Exit 0 when every comparison passes,
// 3 when one fails, 1 when a run failed, 2 for bad input.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lgsim::cli {

struct ValidateOptions {
  std::vector<std::string> scenarios;  ///< empty: the shipped braking set (defaultValidationScenarios)
  std::string controllers = "oracle,constant_pressure";
  std::string tolerances;              ///< empty: the shipped scenarios/validation/tolerances.yaml
  std::vector<std::string> overrides;  ///< --set, applied to every run after validate's own
  std::string out_dir = "results/validate";
  bool progress = false;               ///< --progress: the progress line also when stderr is not a terminal
  bool skip_3d = false;                ///< --skip-3d: no 3D check (the planar model against multibody3d)
};

/// Exit code of a validation with a failing comparison.
inline constexpr int kExitValidationFailed = 3;

CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& options);
int runValidateCommand(const ValidateOptions& options);

}  // namespace lgsim::cli
