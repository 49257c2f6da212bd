#include "cli/validate.hpp"

#include "cli/progress.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

#include "controller/controller_config.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/io/validation_tolerances_file.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/run/validation.hpp"
#include "scenarios/run/validation_3d.hpp"

namespace lgsim::cli {
namespace {

const char* const kValidateHelp = R"(
Runs each scenario on the reduced model (with the relaxation-length tire, the multibody model's tire law) and on
the multibody model with the same controller, and compares stop distance, stop time, the speed history, the mean
and peak main and nose loads and the slip history within the tolerances of the tolerances file, each with its
physical reason. Beside each comparison: the reduced model re-run with the multibody run's measured loaded radius
and braking attitude, and whether that closes the gap. constant_pressure runs at 1.5 MPa unless --set
controller.pressure_MPa says otherwise (below the ice friction torque: no lock on any runway).
Default scenarios: the shipped dry, wet, ice, paper_mixed_runway and ice_to_dry. A touchdown file is not compared with
the reduced model (it starts on the ground); the 3D check below takes it.
The 3D model (spec 12): each symmetric scenario (default: those five, paper_mixed_runway_time, touchdown_dry and
touchdown_mixed) also runs on the planar multibody model and on multibody3d with the same controller: stop distance
within 0.5 %, mean main load (each wheel), nose load and a touchdown's spin-up drag within 1 % (the spec's
tolerances: on a symmetric runway the equations agree).
Outputs: DIR/validation.csv, DIR/validation.md (README "Validating the multibody model"), DIR/validation_3d.csv.
Exit codes: 0 every comparison passes; 3 a comparison fails (validation.md marks it FAIL); 1 a run failed;
2 bad input (one line naming the file, the line and the key).)";

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

/// The 3D check's default set: every shipped symmetric scenario, ground and touchdown starts (split_mu and
/// split_mu_wet are not symmetric).
std::vector<std::string> default3dScenarios() {
  std::vector<std::string> files;
  for (const char* s : {"dry", "wet", "ice", "paper_mixed_runway", "paper_mixed_runway_time", "ice_to_dry",
                        "touchdown_dry", "touchdown_mixed"})
    files.push_back(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + s + ".yaml");
  return files;
}

std::vector<std::string> defaultScenarios() {
  std::vector<std::string> files;
  for (const char* s : {"dry", "wet", "ice", "paper_mixed_runway", "ice_to_dry"})
    files.push_back(std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + s + ".yaml");
  return files;
}

}  // namespace

CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& o) {
  CLI::App* c = app.add_subcommand("validate", "compare the multibody model with the reduced model, and the 3D model with the planar one (pass/fail)");
  c->footer(kValidateHelp);
  c->add_option("scenarios", o.scenarios, "scenario files (default: the shipped braking set)");
  c->add_option("--controller", o.controllers, "comma-separated controller types, each run on both models")
      ->capture_default_str();
  c->add_option("--tolerances", o.tolerances, "tolerances file (default: scenarios/validation/tolerances.yaml)");
  c->add_option("--set", o.overrides, "override a key of every run: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  c->add_option("--out", o.out_dir, "output folder for validation.csv and validation.md")->capture_default_str();
  c->add_flag("--progress", o.progress, "show the progress line also when stderr is not a terminal");
  c->add_flag("--skip-3d", o.skip_3d, "leave out the check of the 3D model against the planar multibody model");
  return c;
}

int runValidateCommand(const ValidateOptions& o) {
  const ValidationTolerances tolerances =
      loadValidationTolerances(o.tolerances.empty() ? shippedValidationTolerancesFile() : o.tolerances);
  const std::vector<std::string> controllers = splitList(o.controllers);
  if (controllers.empty()) throw InputError("--controller: give at least one controller type");
  const auto& known = controllerTypes();
  for (const auto& c : controllers)
    if (std::find(known.begin(), known.end(), c) == known.end())
      throw InputError("--controller: unknown controller type '" + c + "'");
  const bool pressure_set = std::any_of(o.overrides.begin(), o.overrides.end(), [](const std::string& s) {
    return s.rfind("controller.pressure_MPa=", 0) == 0;
  });
  const std::vector<std::string> files = o.scenarios.empty() ? defaultScenarios() : o.scenarios;

  // Load (and so check) every run before anything runs.
  struct Job {
    std::string controller;
    Scenario reduced, multibody;
  };
  std::vector<Job> jobs;
  std::set<std::string> touchdown_files;
  for (const auto& file : files) {
    for (const auto& c : controllers) {
      std::vector<std::string> base = {"reduced_model.tire_relaxation=true", "controller.type=" + c};
      if (c == "constant_pressure" && !pressure_set) base.push_back("controller.pressure_MPa=1.5");
      base.insert(base.end(), o.overrides.begin(), o.overrides.end());
      std::vector<std::string> red = base, mb = base;
      red.push_back("model=reduced");
      mb.push_back("model=multibody");
      Scenario multibody = loadScenarioFile(file, mb);
      // The reduced model starts on the ground, so a touchdown has no reduced run to compare with; the 3D check
      // below still takes it.
      if (multibody.setup.initial.touchdown) {
        touchdown_files.insert(file);
        continue;
      }
      jobs.push_back({c, loadScenarioFile(file, red), std::move(multibody)});
    }
  }
  // The 3D model against the planar multibody model (spec 12) on the symmetric scenarios among the files.
  struct Job3d {
    std::string controller;
    Scenario planar, three_d;
  };
  std::vector<Job3d> jobs3d;
  for (const auto& file : o.skip_3d ? std::vector<std::string>{} : o.scenarios.empty() ? default3dScenarios() : o.scenarios) {
    for (const auto& c : controllers) {
      std::vector<std::string> base = {"controller.type=" + c};
      if (c == "constant_pressure" && !pressure_set) base.push_back("controller.pressure_MPa=1.5");
      base.insert(base.end(), o.overrides.begin(), o.overrides.end());
      std::vector<std::string> planar = base, three_d = base;
      planar.push_back("model=multibody");
      three_d.push_back("model=multibody3d");
      Scenario p = loadScenarioFile(file, planar);
      if (!isSymmetricScenario(p)) continue;
      jobs3d.push_back({c, std::move(p), loadScenarioFile(file, three_d)});
    }
  }
  if (jobs.empty() && jobs3d.empty())
    throw InputError("nothing to compare: the reduced model has no touchdown start, and the 3D check "
                     "takes only symmetric scenarios" + std::string(o.skip_3d ? " (and --skip-3d leaves it out)" : ""));
  for (const std::string& file : touchdown_files)
    std::cout << file << ": a touchdown start, not compared with the reduced model (it starts on the ground)"
              << (o.skip_3d ? "" : "; the 3D check takes it") << "\n";
  OutputFolder folder(o.out_dir);
  std::vector<ValidationCase> cases;
  int run_failures = 0, failing = 0;
  // Each case's verdict is a result: it goes to stdout as it comes; the progress line (stderr) sits below it.
  ProgressLine line("case", jobs.size(), ProgressLine::wanted(o.progress));
  line.update(0);
  for (const Job& j : jobs) {
    cases.push_back(validateCase(j.controller, j.reduced, j.multibody, tolerances));
    const ValidationCase& c = cases.back();
    line.clear();
    if (!c.error.empty()) {
      std::cerr << "lgsim: run failed: " << c.scenario << " with " << c.controller << ": " << c.error << "\n";
      ++run_failures;
    }
    std::string fails;
    for (const ValidationRow& r : c.rows)
      if (!r.pass) fails += (fails.empty() ? "" : ", ") + r.comparison;
    if (!c.passed()) ++failing;
    std::cout << std::left << std::setw(22) << c.scenario << std::setw(19) << c.controller
              << (c.error.empty() ? (fails.empty() ? "pass" : "FAIL: " + fails) : "run failed") << std::endl;
    line.update(cases.size());
  }
  std::vector<Validation3dCase> cases3d;
  for (const Job3d& j : jobs3d) {
    cases3d.push_back(validate3dCase(j.controller, j.planar, j.three_d));
    const Validation3dCase& c = cases3d.back();
    if (!c.error.empty()) {
      std::cerr << "lgsim: run failed: " << c.scenario << " with " << c.controller << " (3D): " << c.error << "\n";
      ++run_failures;
    }
    std::string fails;
    for (const Validation3dRow& r : c.rows)
      if (!r.pass) fails += (fails.empty() ? "" : ", ") + r.comparison;
    if (!c.passed()) ++failing;
    std::cout << "3D " << std::left << std::setw(19) << c.scenario << std::setw(19) << c.controller
              << (c.error.empty() ? (fails.empty() ? "pass" : "FAIL: " + fails) : "run failed") << "\n";
  }
  writeFileAtomically(folder.staging() / "validation_3d.csv", validation3dCsv(cases3d));
  writeFileAtomically(folder.staging() / "validation.csv", validationCsv(cases));
  writeFileAtomically(folder.staging() / "validation.md", validationMarkdown(cases));
  folder.commit();
  std::cout << "results: " << (folder.target() / "validation.csv").string() << ", "
            << (folder.target() / "validation.md").string() << ", " << (folder.target() / "validation_3d.csv").string()
            << "\n";
  if (run_failures > 0) return 1;
  if (failing > 0) {
    std::cerr << "lgsim validate: " << failing << " of " << cases.size() + cases3d.size()
              << " cases have a failing comparison (see validation.md); exit code 3\n";
    return kExitValidationFailed;
  }
  return 0;
}

}  // namespace lgsim::cli
