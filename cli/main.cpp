// lgsim: the command line. Subcommands:
//   lgsim run SCENARIO [--out DIR] [--set key.path=value ...]
//   lgsim compare SCENARIO... [--controllers adrc,pbm,...] [--model reduced|multibody] [--out DIR] [--set ...]
// Exit codes: 0 success, 2 bad input (one line naming file, line and key), 1 failure during a run.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/compare.hpp"
#include "models/landing_model.hpp"
#include "scenarios/run_output.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/strict_yaml.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitRunFailure = 1;

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  std::vector<std::string> overrides;
};

int commandRun(const RunOptions& o) {
  const lgsim::Scenario sc = lgsim::loadScenarioFile(o.scenario, o.overrides);
  const std::filesystem::path out =
      o.out_dir.empty() ? std::filesystem::path("results") / sc.name : std::filesystem::path(o.out_dir);
  const lgsim::RunResult r = lgsim::runScenario(sc);
  lgsim::writeRunOutputs(r, out);
  std::cout << lgsim::summaryTable(r.summary);
  std::cout << "  results                     " << (out / "timeseries.csv").string() << ", "
            << (out / "summary.json").string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lgsim: multibody landing-gear and anti-skid braking simulator"};
  app.require_subcommand(1);

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "simulate one landing scenario");
  run_cmd->add_option("scenario", run.scenario, "scenario file (scenarios/*.yaml)")->required();
  run_cmd->add_option("--out", run.out_dir, "output folder (default results/<scenario name>)");
  run_cmd->add_option("--set", run.overrides, "override a scenario key: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);

  lgsim::cli::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand("compare", "run each controller on each scenario; one table");
  compare_cmd->add_option("scenarios", compare.scenarios, "scenario files")->required();
  compare_cmd->add_option("--controllers", compare.controllers, "comma-separated controller types")
      ->capture_default_str();
  compare_cmd->add_option("--model", compare.model, "override each scenario's model")
      ->check(CLI::IsMember(lgsim::modelNames()));
  compare_cmd->add_option("--out", compare.out_dir, "output folder for compare.csv and compare.md")
      ->capture_default_str();
  compare_cmd->add_option("--set", compare.overrides, "override a key of every scenario: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*run_cmd) return commandRun(run);
    if (*compare_cmd) return lgsim::cli::commandCompare(compare);
  } catch (const lgsim::InputError& e) {
    std::cerr << "lgsim: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const lgsim::SimulationError& e) {
    std::cerr << "lgsim: run failed: " << e.what() << "\n";
    return kExitRunFailure;
  } catch (const std::exception& e) {
    std::cerr << "lgsim: run failed: " << e.what() << "\n";
    return kExitRunFailure;
  }
  return 0;
}
