#include "cli/robustness.hpp"

#include "cli/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/robustness.hpp"
#include "scenarios/run/robustness_set.hpp"
#include "scenarios/run/run_output.hpp"

namespace lgsim::cli {

namespace {

const char* kHelp =
    "Runs every controller (each --controller-file, or the scenario's controller with --set) on the same N samples\n"
    "of spec 11's robustness set (seeded: sample i depends on --seed and i only): plant valve delay 3-10 ms, lag\n"
    "10-30 ms, rate limit 250-500 MPa/s; plant Kb x 0.8-1.2; wheel-speed noise 0.2 rad/s, quantum 0.05 rad/s,\n"
    "latency 0-2 ms, ground speed from the nose wheel; mass 12-15 t; CG height +-0.1 m; each runway segment's\n"
    "peak D x 0.85-1.15 with dry, wet, ice and the distance-laid mixed runway in equal shares; initial speed\n"
    "62-82 m/s. Every run first sets anti_skid.off_speed_mps=4 and end.speed_mps=5 (the command's --set wins).\n"
    "Outputs: DIR/robustness.csv (one row per controller, protection and sample, with the `lgsim run` command that\n"
    "reproduces it), DIR/robustness.json, DIR/robustness.md (P5/P50 efficiency, deep-skid, lock and protection\n"
    "probabilities, P95 peak slip).";

/// One argument for a POSIX shell: as is when it is plain, else in single quotes.
std::string shellWord(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./=:+-,") ==
                        std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

const std::vector<std::string>& robustnessBaseOverrides() {
  static const std::vector<std::string> o = {"anti_skid.off_speed_mps=4", "end.speed_mps=5"};
  return o;
}

CLI::App* addRobustnessCommand(CLI::App& app, RobustnessOptions& o) {
  CLI::App* c = app.add_subcommand("robustness", "controllers on the same Monte Carlo of the robustness set (spec 11)");
  c->footer(kHelp);
  c->add_option("scenario", o.scenario, "base scenario (its runway, speed, valve and sensors are drawn)");
  c->add_option("--controller-file", o.controller_files,
                "a controller file (type: pbm, ... ; an ADRC gains file is one too); repeatable, one case each")
      ->take_all();
  c->add_option("--set", o.overrides, "override a key of every run: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  c->add_option("--samples", o.samples, "samples per controller")->check(CLI::Range(1, 10000000));
  c->add_option("--seed", o.seed, "random seed >= 0 (the samples depend on it only)")->check(CLI::NonNegativeNumber);
  c->add_option("--model", o.model, "reduced | multibody (default: the scenario's)")
      ->check(CLI::IsMember({"reduced", "multibody"}));
  c->add_option("--protection", o.protection, "locked-wheel protection: on | off | both (two cases per controller)")
      ->check(CLI::IsMember({"on", "off", "both"}));
  c->add_option("--threads", o.threads, "threads (0: all cores)")->check(CLI::Range(0, 1024));
  c->add_option("--out", o.out_dir, "output folder")->required();
  c->add_flag("--progress", o.progress, "show the progress line also when stderr is not a terminal");
  return c;
}

int runRobustnessCommand(const RobustnessOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // What every run of a controller sets, in the order `lgsim run` applies them (controller file first).
  struct Controller {
    std::string label, file;
    std::vector<std::string> file_overrides;
  };
  std::vector<Controller> controllers;
  std::vector<std::string> common = robustnessBaseOverrides();
  if (!o.model.empty()) common.push_back("model=" + o.model);
  common.insert(common.end(), o.overrides.begin(), o.overrides.end());
  std::map<std::string, int> seen;
  for (const auto& f : o.controller_files) {
    Controller c{std::filesystem::path(f).stem().string(), f, controllerFileOverrides(f)};
    if (seen[c.label]++) c.label += "#" + std::to_string(seen[c.label]);
    controllers.push_back(std::move(c));
  }
  if (controllers.empty()) {
    const Scenario sc = loadScenarioFile(o.scenario, common);
    controllers.push_back({sc.brakes.controller.type(), "", {}});
  }
  std::vector<bool> protections;
  if (o.protection != "off") protections.push_back(true);
  if (o.protection != "on") protections.push_back(false);

  std::vector<RobustnessCase> cases;
  std::vector<std::size_t> controller_of;
  for (std::size_t k = 0; k < controllers.size(); ++k)
    for (bool p : protections) {
      cases.push_back({controllers[k].label, p});
      controller_of.push_back(k);
    }
  const auto overridesOf = [&](std::size_t c, const SweepSample& s) {
    std::vector<std::string> v = controllers[controller_of[c]].file_overrides;
    v.insert(v.end(), common.begin(), common.end());
    v.push_back(std::string("anti_skid.locked_wheel_protection=") + (cases[c].protection ? "true" : "false"));
    v.insert(v.end(), s.overrides.begin(), s.overrides.end());
    return v;
  };
  const std::vector<SweepSample> samples = drawRobustnessSamples(o.seed, o.samples);
  const RobustnessLoader loader = [&](std::size_t c, const SweepSample& s) {
    return loadScenarioFile(o.scenario, overridesOf(c, s));
  };

  // Bad input before anything runs: every case on the first samples (one of each runway layout).
  for (std::size_t c = 0; c < cases.size(); ++c)
    for (std::size_t i = 0; i < std::min<std::size_t>(samples.size(), robustnessLayoutNames().size()); ++i)
      (void)loader(c, samples[i]);
  OutputFolder folder(o.out_dir);

  // The command that reproduces each row.
  std::vector<std::string> commands;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (const auto& s : samples) {
      std::string cmd = "lgsim run " + shellWord(o.scenario);
      if (!controllers[controller_of[c]].file.empty()) cmd += " --controller-file " + shellWord(controllers[controller_of[c]].file);
      std::vector<std::string> v = overridesOf(c, s);
      for (std::size_t k = controllers[controller_of[c]].file_overrides.size(); k < v.size(); ++k)
        cmd += " --set " + shellWord(v[k]);
      commands.push_back(cmd);
    }
  }

  ProgressLine line("run", cases.size() * samples.size(), ProgressLine::wanted(o.progress));
  const auto progress = [&](std::size_t done, std::size_t) { line.update(done); };
  const std::vector<RobustnessOutcome> outcomes = evaluateRobustness(cases, samples, loader, o.threads, progress);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<RobustnessStatistics> stats;
  for (std::size_t c = 0; c < cases.size(); ++c)
    stats.push_back(computeRobustnessStatistics(
        std::vector<RobustnessOutcome>(outcomes.begin() + static_cast<long>(c * samples.size()),
                                       outcomes.begin() + static_cast<long>((c + 1) * samples.size()))));
  nlohmann::json about;
  about["scenario"] = o.scenario;
  about["controller_files"] = o.controller_files;
  about["samples"] = o.samples;
  about["seed"] = o.seed;
  about["model"] = o.model;
  about["set"] = common;
  about["wall_time_s"] = wall;
  std::ostringstream title;
  title << "Robustness set (spec 11): " << o.samples << " samples, seed " << o.seed << ", base " << o.scenario
        << (o.model.empty() ? "" : ", model " + o.model);
  const std::string md = robustnessMarkdown(cases, stats, title.str());
  writeFileAtomically(folder.staging() / "robustness.csv", robustnessCsv(cases, samples, outcomes, commands));
  writeFileAtomically(folder.staging() / "robustness.json", robustnessJson(cases, stats, about).dump(2) + "\n");
  writeFileAtomically(folder.staging() / "robustness.md", md);
  folder.commit();
  std::cout << md << "  " << outcomes.size() << " runs in " << std::fixed << std::setprecision(1) << wall << " s\n"
            << std::defaultfloat << "  results: " << (folder.target() / "robustness.csv").string() << ", "
            << (folder.target() / "robustness.md").string() << ", " << (folder.target() / "robustness.json").string()
            << "\n";
  return 0;
}

std::vector<Scenario> robustTuningScenarios(const std::string& scenario, const std::vector<std::string>& overrides,
                                            std::size_t count, std::uint64_t seed) {
  std::vector<Scenario> out;
  for (std::size_t i = 0; i < count; ++i) {
    const RobustnessDraw d = drawRobustness(seed, i);
    // The tuning's keys, then the off and end speeds of every robustness run (after the tuning's: a perturbed
    // plant with the nose-wheel reference must not end on a locked wheel on ice), then the draws.
    std::vector<std::string> v = overrides;
    v.insert(v.end(), robustnessBaseOverrides().begin(), robustnessBaseOverrides().end());
    for (const auto& kv : robustnessOverrides(d)) v.push_back(kv);
    Scenario sc = loadScenarioFile(scenario, v);
    sc.name += " (robust sample " + std::to_string(i) + ", " + d.layout + ")";
    out.push_back(std::move(sc));
  }
  return out;
}

}  // namespace lgsim::cli
