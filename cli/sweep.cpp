#include "cli/sweep.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/process_group.hpp"
#include "cli/progress.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/io/sweep_vary.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/run/sweep.hpp"

namespace lgsim::cli {

namespace {

const char* kSweepHelp =
    "Monte Carlo over scenario keys: each sample draws a value for every --vary key (and, with --robustness, the\n"
    "robustness set of docs/model.md 12.1), applies them as --set overrides on the scenario file (so every drawn\n"
    "value is checked like any input) and runs it.\n"
    "  --vary KEY=DIST, DIST one of:\n"
    "    uniform(a,b)       uniform on [a, b]                e.g. --vary initial.speed_mps=uniform(62,82)\n"
    "    normal(mean,sd)    normal                           e.g. --vary brakes.valve_lag_s=normal(0.015,0.002)\n"
    "    loguniform(a,b)    log-uniform on [a, b], 0 < a     e.g. --vary controller.k1=loguniform(500,5000)\n"
    "    [v1,v2,...]        one of the values, equally likely e.g. --vary 'runway.segments[0].condition=[dry,wet,ice]'\n"
    "  (quote the argument in a shell: brackets and parentheses are special). A key that is not a scenario key, or\n"
    "  a support that leaves the key's range, is bad input (exit 2) before anything runs; a single draw outside the\n"
    "  range (a normal's tail) is recorded as that sample's error.\n"
    "  --robustness: valve delay 3-10 ms, lag 10-30 ms, rate limit 250-500 MPa/s; plant Kb x 0.8-1.2\n"
    "  (brakes.torque_gain_scale); wheel-speed noise 0.2 rad/s, quantum 0.05 rad/s, latency 0-2 ms, ground speed from\n"
    "  the nose wheel; mass 12-15 t; CG height +-0.1 m (aircraft_overrides); every runway segment's peak D x\n"
    "  0.85-1.15 with dry, wet, ice and the distance-laid mixed runway in equal shares; initial speed 62-82 m/s.\n"
    "Outputs: DIR/samples.csv (one row per sample, in sample order), DIR/statistics.json; prints P5/P50/P95 and\n"
    "probabilities. Reproducible by --seed with any --threads and any number of mpirun processes.";

}  // namespace

CLI::App* addSweepCommand(CLI::App& app, SweepOptions& o) {
  CLI::App* c = app.add_subcommand("sweep", "Monte Carlo over scenario keys (--vary KEY=DIST, --robustness)");
  c->footer(kSweepHelp);
  c->add_option("scenario", o.scenario, "scenario file")->required();
  c->add_option("--vary", o.vary, "KEY=DIST: uniform(a,b) | normal(mean,sd) | loguniform(a,b) | [v1,v2,...] (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  c->add_flag("--robustness", o.robustness, "draw the standard robustness set (docs/model.md 12.1)");
  c->add_option("--samples", o.samples, "number of samples")->check(CLI::Range(1, 10000000));
  c->add_option("--threads", o.threads, "threads per process (0: all cores)")->check(CLI::Range(0, 1024));
  c->add_option("--seed", o.seed, "random seed >= 0 (the samples depend on it only)")->check(CLI::NonNegativeNumber);
  c->add_option("--set", o.overrides, "override a key of every sample: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  c->add_option("--out", o.out_dir, "output folder")->required();
  c->add_flag("--progress", o.progress, "show the progress line also when stderr is not a terminal");
  return c;
}

int runSweepCommand(const SweepOptions& o) {
  const ProcessGroup& group = ProcessGroup::get();
  SweepSettings settings;
  for (const auto& text : o.vary) settings.vary.push_back(parseSweepVariable(text));
  settings.robustness = o.robustness;
  settings.samples = o.samples;
  settings.seed = o.seed;
  if (settings.vary.empty() && !settings.robustness) throw InputError("lgsim sweep: nothing to sweep: give --vary or --robustness");

  const SweepPlan plan = drawSweepPlan(settings);  // every rank draws the same plan (the draws are per sample)
  const SweepLoader loader = [&](const SweepSample& s) {
    std::vector<std::string> overrides = o.overrides;
    overrides.insert(overrides.end(), s.overrides.begin(), s.overrides.end());
    return loadScenarioFile(o.scenario, overrides);
  };

  // Bad input before anything runs: the scenario with the first sample's draws, then each --vary key at the
  // ends of its support (each value of a list).
  const auto check = [&](const std::vector<std::string>& extra, const std::string& what) {
    std::vector<std::string> overrides = o.overrides;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    try {
      (void)loadScenarioFile(o.scenario, overrides);
    } catch (const InputError& e) {
      throw InputError(what + ": " + e.what());
    }
  };
  {
    // Sample 0's draws, a normal's at its mean (a single draw in its tail is that sample's error, not bad input).
    std::vector<std::string> first = plan.samples.front().overrides;
    const std::size_t offset = first.size() - settings.vary.size();
    for (std::size_t k = 0; k < settings.vary.size(); ++k)
      if (settings.vary[k].distribution.kind == SweepDistributionKind::Normal)
        first[offset + k] = settings.vary[k].key + "=" + sweepNumberText(settings.vary[k].distribution.a);
    check(first, "lgsim sweep: sample 0's draws");
  }
  for (const auto& v : settings.vary) {
    const SweepDistribution& d = v.distribution;
    std::vector<std::string> ends;
    if (d.kind == SweepDistributionKind::Choice) ends = d.values;
    else if (d.kind != SweepDistributionKind::Normal) ends = {sweepNumberText(d.a), sweepNumberText(d.b)};
    for (const auto& value : ends) check({v.key + "=" + value}, "--vary " + v.key + "=" + d.text() + " at " + value);
  }

  std::optional<OutputFolder> folder;
  if (group.isRoot()) folder.emplace(o.out_dir);  // checked now; replaced whole when the sweep has finished

  // This process's share: samples rank, rank + K, ... (the cost of a sample varies; interleaving evens it out).
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(group.rank()); i < plan.samples.size(); i += group.size()) mine.push_back(i);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  ProgressLine line("sample", mine.size(), group.isRoot() && ProgressLine::wanted(o.progress));
  const auto progress = [&](std::size_t done, std::size_t) {
    line.update(done, group.size() > 1 ? "(this process)" : "");
  };
  const std::vector<SweepOutcome> my_outcomes = evaluateSweep(plan, mine, loader, group.threadsPerProcess(o.threads), progress);

  // Gather every rank's outcomes on rank 0, in sample order.
  nlohmann::json mine_json = nlohmann::json::array();
  for (std::size_t k = 0; k < mine.size(); ++k) mine_json.push_back({{"i", mine[k]}, {"o", my_outcomes[k].toJson()}});
  const std::vector<std::string> parts = group.gather(mine_json.dump());
  if (!group.isRoot()) return 0;
  std::vector<SweepOutcome> outcomes(plan.samples.size());
  std::vector<bool> filled(plan.samples.size(), false);
  for (const auto& part : parts) {
    for (const auto& item : nlohmann::json::parse(part)) {
      const std::size_t i = item.at("i").get<std::size_t>();
      outcomes.at(i) = SweepOutcome::fromJson(item.at("o"));
      filled.at(i) = true;
    }
  }
  for (std::size_t i = 0; i < filled.size(); ++i)
    if (!filled[i]) throw std::runtime_error("lgsim sweep: sample " + std::to_string(i) + " was not evaluated");
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  const SweepStatistics stats = computeSweepStatistics(outcomes);
  nlohmann::json about;
  about["scenario"] = o.scenario;
  about["seed"] = o.seed;
  about["robustness"] = o.robustness;
  nlohmann::json vary = nlohmann::json::array();
  for (const auto& v : settings.vary) vary.push_back({{"key", v.key}, {"distribution", v.distribution.text()}});
  about["vary"] = vary;
  about["set"] = o.overrides;
  about["processes"] = group.size();
  about["wall_time_s"] = wall;
  writeFileAtomically(folder->staging() / "samples.csv", sweepSamplesCsv(plan, outcomes));
  writeFileAtomically(folder->staging() / "statistics.json", sweepStatisticsJson(stats, about).dump(2) + "\n");
  folder->commit();

  std::cout << "sweep of " << o.scenario << ": " << plan.samples.size() << " samples in " << std::fixed
            << std::setprecision(1) << wall << " s" << std::defaultfloat << "\n"
            << sweepStatisticsTable(stats) << "  results: " << (folder->target() / "samples.csv").string() << ", "
            << (folder->target() / "statistics.json").string() << "\n";
  return 0;
}

}  // namespace lgsim::cli
