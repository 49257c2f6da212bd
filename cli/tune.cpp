#include "cli/tune.hpp"

#include "cli/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/process_group.hpp"
#include "controller/tuning/thread_pool.hpp"
#include "scenarios/io/adrc_gains_file.hpp"
#include "controller/tuning/pso.hpp"
#include "controller/tuning/pso_comparison.hpp"
#include "render/figures.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/run/tuning_objective.hpp"

namespace lgsim::cli {

CLI::App* addTuneCommand(CLI::App& app, TuneOptions& o) {
  CLI::App* c = app.add_subcommand("tune", "tune the ADRC gains (k1, k2, beta01, beta02, beta03) by particle swarm");
  c->add_option("scenario", o.scenario, "scenario file of the landing roll to tune on")->required();
  c->add_option("--scenarios", o.more_scenarios, "more scenarios for a robust fitness")->take_all();
  c->add_option("--algorithm", o.algorithm, "improved (the paper's) | standard")
      ->check(CLI::IsMember({"improved", "standard"}));
  c->add_flag("--plot", o.plot, "also draw the convergence figures (PNG, SVG) and DIR/report.html");
  c->add_flag("--progress", o.progress, "show the progress line also when stderr is not a terminal");
  c->add_option("--particles", o.particles, "swarm size")->check(CLI::Range(2, 10000));
  c->add_option("--iterations", o.iterations, "iterations (swarm evaluations)")->check(CLI::Range(1, 10000));
  c->add_option("--seed", o.seed, "random seed >= 0 (the result depends on it only, not on --threads)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--threads", o.threads, "threads evaluating particles (0: all cores)")->check(CLI::Range(0, 1024));
  c->add_option("--model", o.model, "reduced | multibody (default: the scenario's)")
      ->check(CLI::IsMember({"reduced", "multibody"}));
  c->add_option("--set", o.overrides, "override a key of every scenario: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  c->add_flag("--both-tire-laws", o.both_tire_laws,
              "evaluate each reduced-model scenario with instantaneous slip and with the relaxation-length tire "
              "(robustness to the tire transient, which the multibody model has)");
  c->add_option("--valve-variant", o.valve_variants,
                "DELAY_S:LAG_S, e.g. 0.007:0.020: each scenario also with a plant valve that differs from the "
                "controller's model (repeatable)")
      ->take_all();
  c->add_option("--fitness", o.fitness, "itae (Eq. 28, the paper's) | iae | inefficiency (1 - braking efficiency)")
      ->check(CLI::IsMember({"itae", "iae", "inefficiency"}));
  c->add_option("--combine", o.combine, "sum | worst over the scenarios")->check(CLI::IsMember({"sum", "worst"}));
  c->add_option("--bounds", o.bounds, "table3 (the paper's Table 3, linear) | wide (log10 of the gains over several decades)")
      ->check(CLI::IsMember({"table3", "wide"}));
  c->add_option("--compensation", o.compensation,
                "printed (u = u0 - z3/b0, default with table3) | canonical (u = (u0 - z3)/b0, default with wide)")
      ->check(CLI::IsMember({"printed", "canonical"}));
  c->add_option("--skid-penalty", o.skid_penalty, "fitness added per deep skid")->check(CLI::NonNegativeNumber);
  c->add_option("--lock-penalty", o.lock_penalty, "fitness added for a wheel lock")->check(CLI::NonNegativeNumber);
  c->add_option("--recovery-penalty", o.recovery_penalty,
                "fitness added per second of recovery after a high-to-low switch beyond 0.3 s")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--base-gains", o.base_gains, "gains file whose other ADRC parameters are kept");
  c->add_option("--out", o.out_dir, "output folder")->required();
  c->add_flag("--compare-algorithms", o.compare_algorithms, "run both algorithms over --seeds seeds (Figure 8)");
  c->add_option("--seeds", o.seeds, "seeds for --compare-algorithms (1..seeds)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str()
      ->each([&o](const std::string&) { o.seeds_given = true; });
  return c;
}

namespace {

/// "0.007:0.020" -> (delay, lag); InputError otherwise.
std::pair<double, double> parseValveVariant(const std::string& text) {
  const std::size_t colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument(text);
    std::size_t used_a = 0, used_b = 0;
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    const double delay = std::stod(a, &used_a), lag = std::stod(b, &used_b);
    if (used_a != a.size() || used_b != b.size() || !(delay >= 0.0 && delay <= 0.1) || !(lag > 0.0 && lag <= 0.5))
      throw std::invalid_argument(text);
    return {delay, lag};
  } catch (const std::exception&) {
    throw InputError("--valve-variant " + text + ": expected DELAY_S:LAG_S with delay in [0, 0.1] s and lag in (0, 0.5] s");
  }
}

/// The scenarios to tune on, each loaded exactly as `lgsim run SCENARIO --gains FILE` would load it: its
/// controller section read as an ADRC (type adrc; the base gains file, if any, under the section's own keys),
/// so that the tuned controller is the one that later runs (same sensors, sample time, anti-skid settings).
std::vector<Scenario> loadScenarios(const TuneOptions& o, const std::string& default_compensation) {
  std::vector<std::string> files = {o.scenario};
  files.insert(files.end(), o.more_scenarios.begin(), o.more_scenarios.end());
  std::vector<std::string> overrides = {"controller.type=adrc"};
  if (!o.base_gains.empty()) {
    if (!std::filesystem::is_regular_file(o.base_gains)) throw InputError(o.base_gains + ": cannot open file");
    overrides.push_back("controller.gains_file=" + std::filesystem::absolute(o.base_gains).string());
  }
  // The compensation form the bounds are meant for, unless the user says otherwise (--compensation wins).
  if (o.compensation.empty()) overrides.push_back("controller.compensation=" + default_compensation);
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  if (!o.compensation.empty()) overrides.push_back("controller.compensation=" + o.compensation);
  if (!o.model.empty()) overrides.push_back("model=" + o.model);
  std::vector<Scenario> out;
  for (const auto& f : files) {
    out.push_back(loadScenarioFile(f, overrides));
    if (o.both_tire_laws && out.back().model == "reduced") {
      Scenario other = out.back();
      other.setup.reduced.tire_relaxation = !other.setup.reduced.tire_relaxation;
      other.name += other.setup.reduced.tire_relaxation ? " (relaxed tire)" : " (instantaneous slip)";
      out.push_back(std::move(other));
    }
  }
  // Valve variations: the plant's valve differs, the controllers keep the nominal one as their model.
  const std::size_t base_count = out.size();
  for (const auto& text : o.valve_variants) {
    const auto [delay, lag] = parseValveVariant(text);
    for (std::size_t k = 0; k < base_count; ++k) {
      Scenario v = out[k];
      v.setup.aircraft.brake.delay_s = delay;
      v.setup.aircraft.brake.lag_s = lag;
      v.name += " (valve " + text + ")";
      out.push_back(std::move(v));
    }
  }
  return out;
}

std::string csvOfHistory(const PsoResult& r) {
  std::ostringstream s;
  s << std::setprecision(10) << "iteration,best,mean,worst,global_best,failed,wall_time_s\n";
  for (const auto& h : r.history)
    s << h.iteration << "," << h.swarm_best << "," << h.swarm_mean << "," << h.swarm_worst << "," << h.global_best
      << "," << h.failed_evaluations << "," << h.wall_time_s << "\n";
  return s.str();
}


/// Spreads each iteration's particle evaluations over the processes of an mpirun launch: rank 0 (which runs the
/// swarm and draws every random number) broadcasts the positions, every rank evaluates particles rank, rank + K,
/// ... on its own threads, and rank 0 gathers the fitness values back into particle order. The other ranks sit in
/// serve() until rank 0 calls stop().
class DistributedEvaluator {
 public:
  DistributedEvaluator(const ProcessGroup& group, const TuningObjective& objective, int threads)
      : group_(group), local_(objective, static_cast<std::size_t>(threads)) {}

  /// Rank 0: the swarm's evaluation hook.
  std::vector<PsoEvaluation> evaluate(const std::vector<std::vector<double>>& positions) {
    std::string message = nlohmann::json{{"stop", false}, {"positions", positions}}.dump();
    group_.broadcast(message);
    const std::vector<std::string> parts = group_.gather(evaluateShare(positions));
    std::vector<PsoEvaluation> out(positions.size());
    for (const auto& part : parts) {
      for (const auto& e : nlohmann::json::parse(part)) {
        PsoEvaluation& x = out.at(e.at("i").get<std::size_t>());
        x.fitness = e.at("fitness").get<double>();
        x.failed = e.at("failed").get<bool>();
        x.failure = e.at("failure").get<std::string>();
      }
    }
    return out;
  }
  /// Rank 0: releases the other ranks.
  void stop() {
    if (stopped_) return;
    stopped_ = true;
    std::string message = nlohmann::json{{"stop", true}}.dump();
    group_.broadcast(message);
  }
  /// The other ranks: evaluate their share of every batch until rank 0 stops.
  void serve() {
    for (;;) {
      std::string message;
      group_.broadcast(message);
      const nlohmann::json m = nlohmann::json::parse(message);
      if (m.at("stop").get<bool>()) return;
      const auto positions = m.at("positions").get<std::vector<std::vector<double>>>();
      (void)group_.gather(evaluateShare(positions));
    }
  }

 private:
  std::string evaluateShare(const std::vector<std::vector<double>>& positions) {
    std::vector<std::size_t> mine;
    for (std::size_t i = static_cast<std::size_t>(group_.rank()); i < positions.size(); i += group_.size()) mine.push_back(i);
    std::vector<PsoEvaluation> out(positions.size());
    local_.evaluate(positions, mine, out);
    nlohmann::json j = nlohmann::json::array();
    for (std::size_t i : mine) j.push_back({{"i", i}, {"fitness", out[i].fitness}, {"failed", out[i].failed}, {"failure", out[i].failure}});
    return j.dump();
  }

  const ProcessGroup& group_;
  TuningBatchEvaluator local_;  // this rank's share, case by case on its threads
  bool stopped_ = false;
};

}  // namespace

int runTuneCommand(const TuneOptions& o) {
  // An option that does nothing in this mode is a mistake, not something to ignore.
  if (o.seeds_given && !o.compare_algorithms) throw InputError("--seeds: only applies with --compare-algorithms");
  for (const auto& kv : o.overrides) {
    if (kv.rfind("controller.type=", 0) == 0 && kv != "controller.type=adrc")
      throw InputError("--set " + kv + ": lgsim tune tunes the ADRC's gains; the controller type is adrc");
  }
  const std::string compensation = !o.compensation.empty() ? o.compensation : (o.bounds == "table3" ? "printed" : "canonical");
  const std::vector<Scenario> scenarios = loadScenarios(o, compensation);

  for (const auto& [name, value] : {std::pair<const char*, double>{"--skid-penalty", o.skid_penalty},
                                    {"--lock-penalty", o.lock_penalty}, {"--recovery-penalty", o.recovery_penalty}}) {
    if (!std::isfinite(value) || value < 0.0) throw InputError(std::string(name) + ": must be a finite number >= 0");
  }
  TuningObjectiveSettings ts;
  ts.fitness = o.fitness == "itae" ? TuningFitness::Itae : o.fitness == "iae" ? TuningFitness::Iae : TuningFitness::Inefficiency;
  ts.combine = o.combine == "sum" ? TuningCombine::Sum : TuningCombine::Worst;
  ts.deep_skid_penalty = o.skid_penalty;
  ts.lock_penalty = o.lock_penalty;
  ts.recovery_penalty_per_s = o.recovery_penalty;
  ts.log_scale = o.bounds == "wide";
  const TuningObjective objective(scenarios, ts);
  const PsoBounds bounds = adrcTuningBounds(o.bounds);

  PsoSettings ps;
  (void)findPsoAlgorithm(o.algorithm, ps.algorithm);
  ps.particles = o.particles;
  ps.iterations = o.iterations;
  ps.seed = o.seed;
  ps.threads = o.threads;
  const PsoObjective fn = [&objective](const std::vector<double>& g) { return objective(g); };

  // Under mpirun: every rank has loaded the same scenarios; rank 0 runs the swarm, the others evaluate.
  const ProcessGroup& group = ProcessGroup::get();
  std::optional<DistributedEvaluator> distributed;
  std::optional<TuningBatchEvaluator> local;
  PsoHooks batch_hooks;
  const int threads = group.threadsPerProcess(o.threads);
  if (group.size() == 1 && threads > 1) {
    // Case by case on the threads (each candidate's landings spread over them); the same result as particle by
    // particle, with less waiting at the end of each iteration.
    local.emplace(objective, static_cast<std::size_t>(threads));
    batch_hooks.evaluate_batch = [&](const std::vector<std::vector<double>>& positions) { return (*local)(positions); };
  }
  if (group.size() > 1) {
    distributed.emplace(group, objective, threads);
    if (!group.isRoot()) {
      distributed->serve();
      return 0;
    }
    batch_hooks.evaluate_batch = [&](const std::vector<std::vector<double>>& positions) {
      return distributed->evaluate(positions);
    };
  }
  const auto stopOtherRanks = [&] {
    if (distributed) distributed->stop();
  };

  OutputFolder folder(o.out_dir);  // checked now; replaced whole when the tuning has finished
  const std::filesystem::path& staging = folder.staging();
  const std::filesystem::path& out = folder.target();

  if (o.compare_algorithms) {
    std::vector<std::uint64_t> seeds;
    for (int k = 1; k <= o.seeds; ++k) seeds.push_back(static_cast<std::uint64_t>(k));
    std::cerr << "comparing standard and improved PSO over " << o.seeds << " seeds (" << o.particles << " particles, "
              << o.iterations << " iterations each)\n";
    const PsoAlgorithmComparison cmp = comparePsoAlgorithms(fn, bounds, ps, seeds, batch_hooks);
    stopOtherRanks();
    std::ostringstream csv;
    csv << std::setprecision(10)
        << "iteration,standard_mean,standard_std,standard_min,standard_max,improved_mean,improved_std,improved_min,"
           "improved_max\n";
    const auto& s = cmp.standard.global_best;
    const auto& i = cmp.improved.global_best;
    for (std::size_t k = 0; k < s.mean.size(); ++k)
      csv << k << "," << s.mean[k] << "," << s.std_dev[k] << "," << s.min[k] << "," << s.max[k] << "," << i.mean[k]
          << "," << i.std_dev[k] << "," << i.min[k] << "," << i.max[k] << "\n";
    writeFileAtomically(staging / "algorithm_comparison.csv", csv.str());
    nlohmann::json j;
    j["seeds"] = o.seeds;
    j["particles"] = o.particles;
    j["iterations"] = o.iterations;
    j["fitness"] = o.fitness;
    j["bounds"] = o.bounds;
    j["standard_final_mean"] = s.mean.back();
    j["standard_final_std"] = s.std_dev.back();
    j["improved_final_mean"] = i.mean.back();
    j["improved_final_std"] = i.std_dev.back();
    writeFileAtomically(staging / "summary.json", j.dump(2) + "\n");
    if (o.plot) renderFolder(staging);
    folder.commit();
    std::cout << "final best fitness, mean +- std over " << o.seeds << " seeds: standard " << s.mean.back() << " +- "
              << s.std_dev.back() << ", improved " << i.mean.back() << " +- " << i.std_dev.back() << "\n"
              << "  results: " << (out / "algorithm_comparison.csv").string() << ", " << (out / "summary.json").string()
              << "\n";
    if (o.plot) std::cout << "  report: " << (out / "report.html").string() << "\n";
    return 0;
  }

  PsoHooks hooks = batch_hooks;
  ProgressLine line("iteration", static_cast<std::size_t>(o.iterations), ProgressLine::wanted(o.progress));
  hooks.progress = [&](const PsoIterationRecord& h) {
    std::ostringstream best;
    best << "best " << std::setprecision(6) << h.global_best;
    line.update(static_cast<std::size_t>(h.iteration + 1), h.wall_time_s, best.str());
  };
  const PsoResult r = runPso(fn, bounds, ps, hooks);
  stopOtherRanks();

  const AdrcParams best = objective.paramsFor(r.best_position);
  std::ostringstream how;
  how << "tuned by: lgsim tune " << o.scenario;
  if (!o.more_scenarios.empty()) {
    how << " --scenarios";
    for (const auto& f : o.more_scenarios) how << " " << f;
  }
  how << " --algorithm " << o.algorithm << " --particles " << o.particles << " --iterations " << o.iterations
      << " --seed " << o.seed << " --fitness " << o.fitness << " --combine " << o.combine << " --bounds " << o.bounds
      << " --compensation " << compensation << " --skid-penalty " << o.skid_penalty << " --lock-penalty "
      << o.lock_penalty;
  if (o.recovery_penalty > 0.0) how << " --recovery-penalty " << o.recovery_penalty;
  if (!o.model.empty()) how << " --model " << o.model;
  for (const auto& kv : o.overrides) how << " --set " << kv;
  if (o.both_tire_laws) how << " --both-tire-laws";
  for (const auto& v : o.valve_variants) how << " --valve-variant " << v;
  if (!o.base_gains.empty()) how << " --base-gains " << o.base_gains;
  how << " (best fitness " << r.best_fitness << ")";
  writeFileAtomically(staging / "convergence.csv", csvOfHistory(r));
  writeAdrcGainsFile((staging / "best_gains.yaml").string(), best, how.str());

  nlohmann::json j;
  j["best_fitness"] = r.best_fitness;
  const std::vector<double> g = objective.gainsAt(r.best_position);
  j["best_gains"] = {{"k1", g[0]}, {"k2", g[1]}, {"beta01", g[2]}, {"beta02", g[3]}, {"beta03", g[4]}};
  j["best_position"] = r.best_position;
  j["log_scale"] = ts.log_scale;
  j["compensation"] = compensation;
  j["evaluations"] = r.evaluations;
  j["failed_evaluations"] = r.failed_evaluations;
  j["first_failure"] = r.first_failure;
  j["wall_time_s"] = r.wall_time_s;
  j["threads"] = batch_hooks.evaluate_batch ? static_cast<std::size_t>(threads) : r.threads_used;
  j["processes"] = group.size();
  j["seed"] = o.seed;
  j["algorithm"] = o.algorithm;
  j["fitness"] = o.fitness;
  j["combine"] = o.combine;
  j["bounds"] = o.bounds;
  j["particles"] = o.particles;
  j["iterations"] = o.iterations;
  std::vector<std::string> names;
  for (const auto& sc : scenarios) names.push_back(sc.name);
  j["scenarios"] = names;
  // What the best candidate does on each scenario.
  nlohmann::json cases = nlohmann::json::array();
  const auto details = objective.evaluate(r.best_position);
  for (std::size_t k = 0; k < details.size(); ++k)
    cases.push_back({{"scenario", names[k]}, {"fitness", details[k].fitness}, {"itae", details[k].itae},
                     {"braking_efficiency", details[k].braking_efficiency}, {"deep_skids", details[k].deep_skids},
                     {"wheel_locked", details[k].locked}, {"stopped", details[k].stopped}});
  j["best_per_scenario"] = cases;
  writeFileAtomically(staging / "summary.json", j.dump(2) + "\n");
  if (o.plot) renderFolder(staging);
  folder.commit();

  std::cout << "best fitness " << r.best_fitness << " after " << r.evaluations << " evaluations ("
            << r.failed_evaluations << " failed) in " << std::fixed << std::setprecision(1) << r.wall_time_s << " s\n"
            << std::defaultfloat << std::setprecision(6) << "  k1 " << g[0] << "  k2 " << g[1] << "  beta01 " << g[2]
            << "  beta02 " << g[3] << "  beta03 " << g[4] << " ("
            << compensation << " compensation)\n";
  for (const auto& c : cases)
    std::cout << "  " << c["scenario"].get<std::string>() << ": efficiency " << c["braking_efficiency"].get<double>()
              << ", deep skids " << c["deep_skids"].get<int>() << ", locked " << (c["wheel_locked"].get<bool>() ? "yes" : "no")
              << "\n";
  std::cout << "  results: " << (out / "best_gains.yaml").string() << ", " << (out / "convergence.csv").string() << ", "
            << (out / "summary.json").string() << "\n"
            << "  use: lgsim run SCENARIO --gains " << (out / "best_gains.yaml").string() << "\n";
  if (o.plot) std::cout << "  report: " << (out / "report.html").string() << "\n";
  return 0;
}

}  // namespace lgsim::cli
