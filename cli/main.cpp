// lgsim: the command line. Subcommands:
//   lgsim run SCENARIO [--out DIR] [--set key.path=value ...]
//   lgsim tune SCENARIO --out DIR [...]   (PSO tuning of the ADRC; lgsim tune --help)
//   lgsim sweep SCENARIO --vary key=dist ... --samples N --out DIR   (Monte Carlo; lgsim sweep --help)
//   lgsim robustness [SCENARIO] --controller-file C.yaml ... --samples N --out DIR   (spec 11; --help)
//   lgsim plot DIR            (the figures, PNG and SVG, and DIR/report.html of any output folder)
//   lgsim compare SCENARIO... [--controllers adrc,pbm,...] [--model reduced|multibody] [--out DIR] [--set ...]
//   lgsim validate [SCENARIO...] [--controller C,...] [--tolerances FILE] --out DIR   (multibody vs reduced)
//   lgsim loads SCENARIO [--vary key=v1,v2,...] --out DIR   (gear loads against Eqs. 2-3 and 14 CFR 25.493)
//   lgsim stability GAINS [--scenario S]   (linearised closed-loop eigenvalues; exit 3 when unstable)
// Exit codes: 0 success, 2 bad input (one line naming file, line and key), 1 failure during a run; validate and
// stability: 3 when a comparison fails or the loop is unstable; tune and sweep stopped by SIGINT or SIGTERM after
// saving their checkpoint: 130 and 143 (128 + the signal).
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/checkpoint.hpp"
#include "cli/compare.hpp"
#include "cli/loads.hpp"
#include "cli/validate.hpp"
#include "models/landing_model.hpp"
#include "cli/process_group.hpp"
#include "cli/robustness.hpp"
#include "cli/stability.hpp"
#include "cli/sweep.hpp"
#include "cli/tune.hpp"
#include "render/figures.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "gear_dynamics/errors.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitRunFailure = 1;

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  std::vector<std::string> overrides;
  std::string gains_file;
  std::string controller_file;
  bool plot = false;
  bool visualize = false;
};

// Whether Simbody's visualizer can open a window: an X display to draw on and the visualizer program that
// Debian's libsimbody ships.
bool visualizerAvailable(std::string& why) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    why = "no display ($DISPLAY is not set)";
    return false;
  }
  return true;
}

int commandRun(const RunOptions& o) {
  std::vector<std::string> overrides = o.overrides;
  if (!o.gains_file.empty()) {
    // --gains F: the ADRC with the gains of F (e.g. a tuning run's best_gains.yaml).
    if (!std::filesystem::exists(o.gains_file)) throw lgsim::InputError(o.gains_file + ": cannot open file");
    overrides.insert(overrides.begin(), "controller.gains_file=" + std::filesystem::absolute(o.gains_file).string());
    overrides.insert(overrides.begin(), "controller.type=adrc");
  }
  if (!o.controller_file.empty()) {
    // --controller-file F: the controller of F (lgsim tune's best_controller.yaml, or any gains file), before --set.
    const std::vector<std::string> c = lgsim::controllerFileOverrides(o.controller_file);
    overrides.insert(overrides.begin(), c.begin(), c.end());
  }
  lgsim::Scenario sc = lgsim::loadScenarioFile(o.scenario, overrides);
  if (o.visualize) {
    std::string why;
    if (sc.model != "multibody")
      std::cout << "visualize: only the multibody model has a 3D view (this scenario runs the " << sc.model
                << " model); running without it\n";
    else if (!visualizerAvailable(why))
      std::cout << "visualize: " << why << "; running without the 3D view\n";
    else
      sc.setup.multibody.visualize = true;
  }
  const std::filesystem::path out =
      o.out_dir.empty() ? std::filesystem::path("results") / sc.name : std::filesystem::path(o.out_dir);
  lgsim::OutputFolder folder(out);  // checked before the run; replaced whole only when the run succeeds
  // The time series streams into the staging folder as the model runs (memory flat in simulated time).
  const lgsim::RunResult r = lgsim::runScenarioInto(sc, folder.staging());
  if (o.plot) lgsim::renderFolder(folder.staging());
  folder.commit();
  std::cout << lgsim::summaryTable(r.summary);
  std::cout << "  results                     " << (out / "timeseries.csv").string() << ", "
            << (out / "summary.json").string() << "\n";
  if (o.plot) std::cout << "  report                      " << (out / "report.html").string() << "\n";
  return 0;
}

/// Prints the message (once: on rank 0 under mpirun, where every rank meets the same bad input) and ends every
/// process of an mpirun launch with the code.
int failed(int code, const std::string& message) {
  const lgsim::cli::ProcessGroup* group = lgsim::cli::ProcessGroup::ifStarted();
  if (group == nullptr || group->isRoot()) std::cerr << message << "\n" << std::flush;
  if (group != nullptr) group->abortAll(code);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lgsim: multibody landing-gear and anti-skid braking simulator"};
  app.set_version_flag("--version", std::string("lgsim ") + LGSIM_VERSION);
  app.option_defaults()->always_capture_default(true);  // --help shows every default
  app.require_subcommand(1);

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "simulate one landing scenario");
  run_cmd->add_option("scenario", run.scenario, "scenario file (scenarios/*.yaml)")->required();
  run_cmd->add_option("--out", run.out_dir, "output folder (default results/<scenario name>)");
  run_cmd->add_option("--set", run.overrides, "override a scenario key: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  run_cmd->add_option("--gains", run.gains_file, "run the ADRC with this gains file (lgsim tune's best_gains.yaml)");
  run_cmd->add_option("--controller-file", run.controller_file,
                      "run this controller file (type: pbm, ...; lgsim tune's best_controller.yaml) before --set");
  run_cmd->add_flag("--plot", run.plot, "also draw the figures (PNG, SVG) and DIR/report.html");
  run_cmd->add_flag("--visualize", run.visualize,
                    "show the multibody model in Simbody's visualizer while it runs (needs a display)");

  lgsim::cli::TuneOptions tune;
  tune.command_line = lgsim::cli::shellCommandLine(argc, argv);
  CLI::App* tune_cmd = lgsim::cli::addTuneCommand(app, tune);

  lgsim::cli::SweepOptions sweep;
  sweep.command_line = tune.command_line;
  CLI::App* sweep_cmd = lgsim::cli::addSweepCommand(app, sweep);

  lgsim::cli::RobustnessOptions robustness;
  CLI::App* robustness_cmd = lgsim::cli::addRobustnessCommand(app, robustness);
  lgsim::cli::StabilityOptions stability;
  CLI::App* stability_cmd = lgsim::cli::addStabilityCommand(app, stability);

  std::string plot_dir;
  CLI::App* plot_cmd =
      app.add_subcommand("plot", "draw the figures (PNG, SVG) and DIR/report.html of a run, compare or tune folder");
  plot_cmd->add_option("dir", plot_dir, "an output folder of lgsim run, compare or tune")->required();
  std::string plot_tables;
  plot_cmd->add_option("--tables", plot_tables, "also write the plotted tables of a run's figures here (tests)");

  lgsim::cli::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand("compare", "run each controller on each scenario; one table");
  compare_cmd->add_option("scenarios", compare.scenarios, "scenario files")->required();
  compare_cmd->add_option("--controllers", compare.controllers, "comma-separated controller types")
      ->capture_default_str();
  compare_cmd->add_option("--controller-file", compare.controller_files,
                          "one more controller, from a controller file (lgsim tune's best_controller.yaml, "
                          "controller/gains/*.yaml), named after the file (repeatable)");
  compare_cmd->add_option("--model", compare.model, "override each scenario's model")
      ->check(CLI::IsMember(lgsim::modelNames()));
  compare_cmd->add_option("--out", compare.out_dir, "output folder for compare.csv and compare.md")
      ->capture_default_str();
  compare_cmd->add_option("--set", compare.overrides, "override a key of every scenario: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  compare_cmd->add_flag("--plot", compare.plot, "also draw the overlay figures and DIR/report.html");
  compare_cmd->add_flag("--progress", compare.progress, "show the progress line also when stderr is not a terminal");

  lgsim::cli::ValidateOptions validate;
  CLI::App* validate_cmd = lgsim::cli::addValidateCommand(app, validate);
  lgsim::cli::LoadsOptions loads;
  CLI::App* loads_cmd = lgsim::cli::addLoadsCommand(app, loads);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "lgsim: error: " << e.what() << " (see lgsim --help)\n";
    return kExitBadInput;
  }

  try {
    if (*run_cmd) return commandRun(run);
    if (*tune_cmd) return lgsim::cli::runTuneCommand(tune);
    if (*sweep_cmd) return lgsim::cli::runSweepCommand(sweep);
    if (*robustness_cmd) return lgsim::cli::runRobustnessCommand(robustness);
    if (*stability_cmd) return lgsim::cli::runStabilityCommand(stability);
    if (*plot_cmd) {
      lgsim::FigureOptions fo;
      fo.table_dir = plot_tables;
      if (!plot_tables.empty() && !std::filesystem::is_directory(plot_tables))
        throw lgsim::InputError("--tables " + plot_tables + ": no such folder");
      const std::filesystem::path report = lgsim::renderFolder(plot_dir, fo);
      std::cout << "figures: " << plot_dir << "/*.png, *.svg\nreport: " << report.string() << "\n";
      return 0;
    }
    if (*compare_cmd) return lgsim::cli::commandCompare(compare);
    if (*validate_cmd) return lgsim::cli::runValidateCommand(validate);
    if (*loads_cmd) return lgsim::cli::runLoadsCommand(loads);
  } catch (const lgsim::InputError& e) {
    return failed(kExitBadInput, std::string("lgsim: error: ") + e.what());
  } catch (const lgsim::SimulationError& e) {
    return failed(kExitRunFailure, std::string("lgsim: run failed: ") + e.what());
  } catch (const std::exception& e) {
    return failed(kExitRunFailure, std::string("lgsim: run failed: ") + e.what());
  }
  return 0;
}
