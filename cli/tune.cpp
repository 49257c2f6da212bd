#include "cli/tune.hpp"

#include "cli/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <span>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/checkpoint.hpp"
#include "cli/interrupt.hpp"
#include "cli/process_group.hpp"
#include "cli/pso_checkpoint_json.hpp"
#include "cli/robustness.hpp"
#include "controller/tuning/thread_pool.hpp"
#include "scenarios/io/adrc_gains_file.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/input_file_path.hpp"
#include "controller/tuning/pso.hpp"
#include "controller/tuning/pso_comparison.hpp"
#include "render/figures.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "gear_dynamics/errors.hpp"
#include "models/landing_model.hpp"
#include "scenarios/run/tunable_controller.hpp"
#include "scenarios/run/tuning_objective.hpp"

namespace lgsim::cli {

namespace {

/// The options a preset sets (and the command line can override).
const std::vector<std::string> kPresetOptions = {"--particles", "--iterations", "--fitness", "--combine", "--bounds",
                                                 "--skid-penalty", "--lock-penalty", "--recovery-penalty",
                                                 "--both-tire-laws", "--stability-penalty"};

/// `--preset default`'s low-speed overrides: tuning down to 4 m/s, where the relaxation-length tire's lag sigma/v
/// is largest, keeps the gains stable to the end of the roll (README "The shipped ADRC defaults").
const std::vector<std::string> kDefaultPresetOverrides = {"anti_skid.off_speed_mps=4", "end.speed_mps=4"};

const char* kTuneHelp =
    "Presets (an option given on the command line overrides its preset's value):\n"
    "  default  the set-up of the shipped gains (controller/gains/adrc_default.yaml): --bounds wide (canonical\n"
    "           compensation) --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10\n"
    "           --both-tire-laws --particles 30 --iterations 30, every scenario with --set anti_skid.off_speed_mps=4\n"
    "           --set end.speed_mps=4 (before the command's own --set)\n"
    "  paper    the paper's literal set-up (Table 3, Eq. 28): --bounds table3 (printed compensation) --fitness itae\n"
    "           --combine sum, no penalties, one tire law, --particles 50 --iterations 50, the scenarios as written\n"
    "           (its best controllers brake timidly: efficiency about 0.5 on dry)\n"
    "Checkpoints: after each iteration the swarm is saved in DIR.partial/ (with --compare-algorithms also the runs\n"
    "finished); on SIGINT or SIGTERM the run stops after the current iteration (exit 130 or 143) and prints the\n"
    "command that continues it (--resume DIR, same options). Under mpirun rank 0 saves it; a run resumes with any\n"
    "number of processes.";

}  // namespace

CLI::App* addTuneCommand(CLI::App& app, TuneOptions& o) {
  CLI::App* c = app.add_subcommand("tune", "tune a controller's gains by particle swarm (the ADRC's k1, k2, beta01, beta02, beta03 by default; --controller)");
  c->footer(kTuneHelp);
  c->add_option("scenario", o.scenario, "scenario file of the landing roll to tune on")->required();
  c->add_option("--scenarios", o.more_scenarios, "more scenarios for a robust fitness")->take_all();
  c->add_option("--preset", o.preset, "default (the shipped gains' set-up) | paper (Table 3, printed, ITAE; see below)")
      ->check(CLI::IsMember({"default", "paper"}));
  c->add_option("--algorithm", o.algorithm, "improved (the paper's) | standard")
      ->check(CLI::IsMember({"improved", "standard"}));
  c->add_flag("--plot", o.plot, "also draw the convergence figures (PNG, SVG) and DIR/report.html");
  c->add_flag("--progress", o.progress, "show the progress line also when stderr is not a terminal");
  c->add_option("--particles", o.particles, "swarm size (paper preset: 50)")->check(CLI::Range(2, 10000));
  c->add_option("--iterations", o.iterations, "iterations, each one evaluation of the swarm (paper preset: 50)")
      ->check(CLI::Range(1, 10000));
  c->add_option("--seed", o.seed, "random seed >= 0 (the result depends on it only, not on --threads)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--threads", o.threads, "threads evaluating particles (0: all cores)")->check(CLI::Range(0, 1024));
  c->add_option("--model", o.model, "reduced | multibody (default: the scenario's)")
      ->check(CLI::IsMember({"reduced", "multibody"}));
  c->add_option("--set", o.overrides, "override a key of every scenario: key.path=value (repeatable; after the preset's)")
      ->take_all()
      ->allow_extra_args(false);
  c->add_flag("--both-tire-laws,!--one-tire-law", o.both_tire_laws,
              "evaluate each reduced-model scenario with instantaneous slip and with the relaxation-length tire "
              "(robustness to the tire transient, which the multibody model has; the default); --one-tire-law: the scenario's "
              "only (paper preset)");
  c->add_option("--valve-variant", o.valve_variants,
                "DELAY_S:LAG_S, e.g. 0.007:0.020: each scenario also with a plant valve that differs from the "
                "controller's model (repeatable)")
      ->take_all();
  c->add_option("--fitness", o.fitness,
                "itae (Eq. 28, the paper's; paper preset) | iae | inefficiency (1 - braking efficiency)")
      ->check(CLI::IsMember({"itae", "iae", "inefficiency"}));
  c->add_option("--combine", o.combine, "sum | worst over the scenarios")->check(CLI::IsMember({"sum", "worst"}));
  c->add_option("--bounds", o.bounds,
                "wide (log10 of the gains over several decades) | table3 (the paper's Table 3, linear; paper preset)")
      ->check(CLI::IsMember({"table3", "wide"}))
      ->each([&o](const std::string&) { o.bounds_given = true; });
  c->add_option("--controller", o.controller,
                "adrc | pbm | pid | linear_adrc | adrc_torque: the tuned vector and its log10 box (README, tuning the baselines)")
      ->check(CLI::IsMember(tunableControllerNames()));
  c->add_option("--robust-samples", o.robust_samples,
                "K: each candidate also on robustness samples 0..K-1 of spec 11 (the same for every candidate)")
      ->check(CLI::Range(0, 100000));
  c->add_option("--robust-seed", o.robust_seed, "seed of the robustness samples")->check(CLI::NonNegativeNumber);
  c->add_option("--robust-combine", o.robust_combine, "mean | worst over the K plants, added to the nominal fitness")
      ->check(CLI::IsMember({"mean", "worst"}));
  c->add_option("--compensation", o.compensation,
                "printed (u = u0 - z3/b0) | canonical (u = (u0 - z3)/b0); default: canonical with wide bounds, "
                "printed with table3")
      ->check(CLI::IsMember({"printed", "canonical"}));
  c->add_option("--skid-penalty", o.skid_penalty, "fitness added per deep skid (paper preset: 0)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--lock-penalty", o.lock_penalty, "fitness added for a wheel lock (paper preset: 0)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--recovery-penalty", o.recovery_penalty,
                "fitness added per second of recovery after a high-to-low switch beyond 0.3 s (paper preset: 0)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--stability-penalty", o.stability_penalty,
                "adrc, adrc_torque: fitness added, times (1 + 100 x excess), when the candidate's linearised loop "
                "(lgsim stability's grid) has |z|max above 1 - margin; 0: off (both presets)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--stability-margin", o.stability_margin, "required margin 1 - |z|max of the linearised loop")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  c->add_flag("--stability-valve-corners", o.stability_valve_corners,
              "the stability term's |z|max also over spec 11's valve box (lgsim stability --valve-corners)");
  c->add_option("--base-gains", o.base_gains, "gains file whose other ADRC parameters are kept");
  c->add_option("--refine-around", o.refine_around,
                "controller file (an ADRC gains file or a baseline's best_controller.yaml) to refine: the box is its "
                "tuned values +- --refine-span decades, one particle starts there, its other parameters are kept");
  c->add_option("--refine-span", o.refine_span, "half-width of the --refine-around box [decades]")
      ->check(CLI::Range(0.01, 2.0))
      ->capture_default_str()
      ->each([&o](const std::string&) { o.refine_span_given = true; });
  c->add_option("--out", o.out_dir, "output folder (required, unless --resume names it)");
  c->add_option("--resume", o.resume_dir,
                "continue the interrupted run whose --out was DIR from DIR.partial/ (give its options again)");
  c->add_flag("--compare-algorithms", o.compare_algorithms, "run both algorithms over --seeds seeds (Figure 8)");
  c->add_option("--seeds", o.seeds, "seeds for --compare-algorithms (1..seeds)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str()
      ->each([&o](const std::string&) { o.seeds_given = true; });
  c->parse_complete_callback([c, &o] {
    for (const std::string& name : kPresetOptions)
      if (c->count(name) > 0) o.given.push_back(name);
  });
  return c;
}

void applyTunePreset(TuneOptions& o) {
  const auto given = [&o](const std::string& name) {
    return std::find(o.given.begin(), o.given.end(), name) != o.given.end();
  };
  if (o.preset == "default") {
    o.preset_overrides = kDefaultPresetOverrides;
    return;
  }
  if (o.preset != "paper") throw InputError("--preset " + o.preset + ": expected default or paper");
  o.preset_overrides.clear();
  if (!given("--particles")) o.particles = 50;
  if (!given("--iterations")) o.iterations = 50;
  if (!given("--fitness")) o.fitness = "itae";
  if (!given("--combine")) o.combine = "sum";
  if (!given("--bounds")) o.bounds = "table3";
  if (!given("--skid-penalty")) o.skid_penalty = 0.0;
  if (!given("--lock-penalty")) o.lock_penalty = 0.0;
  if (!given("--recovery-penalty")) o.recovery_penalty = 0.0;
  if (!given("--both-tire-laws")) o.both_tire_laws = false;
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
  const std::string type = tunableControllerType(o.controller);
  std::vector<std::string> overrides = {"controller.type=" + type};
  overrides.insert(overrides.end(), o.preset_overrides.begin(), o.preset_overrides.end());
  if (!o.base_gains.empty()) {
    if (!std::filesystem::is_regular_file(o.base_gains)) throw InputError(o.base_gains + ": cannot open file");
    overrides.push_back("controller.gains_file=" + std::filesystem::absolute(o.base_gains).string());
  }
  // The compensation form the bounds are meant for, unless the user says otherwise (--compensation wins).
  if (o.compensation.empty() && type == "adrc") overrides.push_back("controller.compensation=" + default_compensation);
  if (!o.refine_around.empty()) {
    // The refined controller is the base: its tuned values centre the box, its other parameters (its compensation
    // form too, hence after the default's) are kept.
    std::vector<std::string> file = controllerFileOverrides(o.refine_around);
    if (file.front() != "controller.type=" + type)
      throw InputError("--refine-around " + o.refine_around + ": holds " + file.front().substr(16) +
                       ", but --controller " + o.controller + " tunes " + type);
    overrides.insert(overrides.end(), file.begin() + 1, file.end());
  }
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
  // The robustness term (issue 10): K fixed perturbed plants, last (TuningObjectiveSettings::robust_cases).
  for (auto& sc : robustTuningScenarios(o.scenario, overrides, o.robust_samples, o.robust_seed)) out.push_back(std::move(sc));
  // The fitness is one channel's metrics (TuningObjective runs a one-channel brake system): a model that brakes
  // several channels apart (the 3D model's two) is not tuned. Refused here, before the swarm starts, rather than at
  // the first evaluation.
  for (const Scenario& sc : out)
    if (makeLandingModel(sc.model)->brakeChannels() > 1)
      throw InputError("lgsim tune: " + sc.name + ": model multibody3d is not tunable (the fitness is one brake "
                       "channel's; the 3D model brakes two): tune on the planar models (--model multibody or reduced; "
                       "a split-mu runway needs multibody3d) and run the gains on multibody3d with lgsim run");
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
        out.at(e.at("i").get<std::size_t>()) = psoEvaluationFromJson(e);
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
    for (std::size_t i : mine) {
      nlohmann::json e = psoEvaluationToJson(out[i]);
      e["i"] = i;
      j.push_back(e);
    }
    return j.dump();
  }

  const ProcessGroup& group_;
  TuningBatchEvaluator local_;  // this rank's share, case by case on its threads
  bool stopped_ = false;
};

/// What decides a tuning's result, as a checkpoint records it (everything but --threads, --plot and --out). The
/// input files by absolute path and fingerprint, so that an edited scenario is not resumed as if it were the same.
nlohmann::json checkpointOptions(const TuneOptions& o, const std::string& compensation) {
  nlohmann::json files = nlohmann::json::array();
  std::vector<std::string> all = {o.scenario};
  all.insert(all.end(), o.more_scenarios.begin(), o.more_scenarios.end());
  for (const auto& f : all)
    files.push_back({{"path", absoluteNormalPath(f).string()}, {"fingerprint", fileFingerprint(f)}});
  std::vector<std::string> set = o.preset_overrides;
  set.insert(set.end(), o.overrides.begin(), o.overrides.end());
  // The files the scenarios name (aircraft, gains: a --base-gains file, the one a refined file names) are not
  // options: the checkpoint records them beside these (tunedInputFiles).
  return {{"scenarios", files},
          {"algorithm", o.algorithm},
          {"particles", o.particles},
          {"iterations", o.iterations},
          {"seed", o.seed},
          {"model", o.model},
          {"set", set},
          {"both_tire_laws", o.both_tire_laws},
          {"valve_variants", o.valve_variants},
          {"fitness", o.fitness},
          {"combine", o.combine},
          {"bounds", o.bounds},
          {"compensation", compensation},
          {"skid_penalty", o.skid_penalty},
          {"lock_penalty", o.lock_penalty},
          {"recovery_penalty", o.recovery_penalty},
          {"stability_penalty", o.stability_penalty},
          {"stability_margin", o.stability_margin},
          {"stability_valve_corners", o.stability_valve_corners},
          {"base_gains", o.base_gains.empty() ? std::string() : fileFingerprint(o.base_gains)},
          {"refine_around", o.refine_around.empty() ? std::string() : fileFingerprint(o.refine_around)},
          {"refine_span", o.refine_around.empty() ? 0.0 : o.refine_span},
          {"controller", o.controller},
          {"robust_samples", o.robust_samples},
          {"robust_seed", o.robust_seed},
          {"robust_combine", o.robust_combine},
          {"compare_algorithms", o.compare_algorithms},
          {"seeds", o.compare_algorithms ? o.seeds : 0}};
}

/// Every file the tuned scenarios read, each once, in order (the robustness set's and the tire-law copies' are the
/// scenario's own): what the checkpoint fingerprints beside the options.
std::vector<std::string> tunedInputFiles(const std::vector<Scenario>& scenarios) {
  std::vector<std::string> out;
  for (const Scenario& sc : scenarios)
    for (const std::string& f : sc.input_files) addInputFile(out, f);
  return out;
}

/// The runs of `--compare-algorithms` a checkpoint holds: the global-best curve of each finished run (all that the
/// comparison's statistics read), standard over seeds 1..S first, then improved.
nlohmann::json finishedRunsToJson(const std::vector<PsoResult>& runs) {
  nlohmann::json out = nlohmann::json::array();
  for (const PsoResult& r : runs) {
    nlohmann::json curve = nlohmann::json::array();
    for (const PsoIterationRecord& h : r.history) curve.push_back(h.global_best);
    out.push_back(curve);
  }
  return out;
}

std::vector<PsoResult> finishedRunsFromJson(const nlohmann::json& j, int iterations, const std::string& file) {
  std::vector<PsoResult> runs;
  try {
    for (const auto& curve : j) {
      PsoResult r;
      for (const auto& g : curve) {
        PsoIterationRecord h;
        h.iteration = static_cast<int>(r.history.size());
        h.global_best = g.get<double>();
        r.history.push_back(h);
      }
      if (r.history.size() != static_cast<std::size_t>(iterations)) throw std::invalid_argument("a run's length");
      runs.push_back(std::move(r));
    }
  } catch (const std::exception& e) {
    throw InputError(file + ": not the checkpoint of an lgsim tune --compare-algorithms run (" + e.what() + ")");
  }
  return runs;
}

}  // namespace

int runTuneCommand(const TuneOptions& given_options) {
  TuneOptions o = given_options;
  applyTunePreset(o);
  if (o.out_dir.empty() && o.resume_dir.empty()) throw InputError("lgsim tune: --out DIR is required");
  if (!o.out_dir.empty() && !o.resume_dir.empty() &&
      absoluteNormalPath(o.out_dir) != absoluteNormalPath(o.resume_dir))
    throw InputError("--resume " + o.resume_dir + ": a run continues into its own output folder, not --out " + o.out_dir);
  if (o.out_dir.empty()) o.out_dir = o.resume_dir;
  // An option that does nothing in this mode is a mistake, not something to ignore.
  if (o.seeds_given && !o.compare_algorithms) throw InputError("--seeds: only applies with --compare-algorithms");
  const std::string type = tunableControllerType(o.controller);
  for (const auto& kv : o.overrides) {
    if (kv.rfind("controller.type=", 0) == 0 && kv != "controller.type=" + type)
      throw InputError("--set " + kv + ": lgsim tune tunes --controller " + o.controller + "; the controller type is " + type);
  }
  if (type != "adrc") {
    // Only the ADRC has the paper's Table 3 box and a compensation form; a baseline is tuned in its log10 box.
    if (o.bounds_given && o.bounds != "wide") throw InputError("--bounds " + o.bounds + ": only for --controller adrc");
    if (!o.compensation.empty()) throw InputError("--compensation: only for --controller adrc");
    if (!o.base_gains.empty()) throw InputError("--base-gains: only for --controller adrc (use --set controller.KEY=...)");
    if (type != "adrc_torque" && std::find(o.given.begin(), o.given.end(), "--stability-penalty") != o.given.end())
      throw InputError("--stability-penalty: only for --controller adrc or adrc_torque (the linearisations are theirs)");
  }
  if (!o.refine_around.empty()) {
    if (!o.base_gains.empty()) throw InputError("--refine-around: the refined file is the base; drop --base-gains");
    if (type == "adrc" && o.bounds != "wide") throw InputError("--refine-around: only with --bounds wide (a log10 box)");
    if (!o.compensation.empty()) throw InputError("--compensation: with --refine-around the refined file's form is kept");
    if (o.compare_algorithms) throw InputError("--refine-around: not with --compare-algorithms (every run would start at the same point)");
  } else if (o.refine_span_given) {
    throw InputError("--refine-span: only applies with --refine-around");
  }
  std::string compensation = type != "adrc"          ? std::string()  // only the ADRC has a compensation form
                             : !o.compensation.empty() ? o.compensation
                                                       : (o.bounds == "table3" ? "printed" : "canonical");
  const std::vector<Scenario> scenarios = loadScenarios(o, compensation);
  if (type == "adrc" && !o.refine_around.empty())  // the refined file's own form
    compensation = toString(std::get<AdrcParams>(scenarios.front().brakes.controller.params).compensation);

  for (const auto& [name, value] : {std::pair<const char*, double>{"--skid-penalty", o.skid_penalty},
                                    {"--lock-penalty", o.lock_penalty}, {"--recovery-penalty", o.recovery_penalty},
                                    {"--stability-penalty", o.stability_penalty}}) {
    if (!std::isfinite(value) || value < 0.0) throw InputError(std::string(name) + ": must be a finite number >= 0");
  }
  TuningObjectiveSettings ts;
  ts.fitness = o.fitness == "itae" ? TuningFitness::Itae : o.fitness == "iae" ? TuningFitness::Iae : TuningFitness::Inefficiency;
  ts.combine = o.combine == "sum" ? TuningCombine::Sum : TuningCombine::Worst;
  ts.deep_skid_penalty = o.skid_penalty;
  ts.lock_penalty = o.lock_penalty;
  ts.recovery_penalty_per_s = o.recovery_penalty;
  const bool linearised = type == "adrc" || type == "adrc_torque";
  if (o.stability_valve_corners && (!linearised || !(o.stability_penalty > 0.0)))
    throw InputError("--stability-valve-corners: needs --stability-penalty P > 0 and --controller adrc or adrc_torque");
  ts.stability_penalty = linearised ? o.stability_penalty : 0.0;
  ts.stability_margin = o.stability_margin;
  ts.stability_valve_corners = o.stability_valve_corners;
  ts.log_scale = o.bounds == "wide" || type != "adrc";
  ts.robust_cases = o.robust_samples;
  ts.robust_combine = o.robust_combine == "worst" ? TuningRobustCombine::Worst : TuningRobustCombine::Mean;
  const TuningObjective objective(scenarios, ts);
  PsoBounds bounds = type == "adrc" ? adrcTuningBounds(o.bounds) : tunableLogBounds(type);
  std::vector<double> refine_centre;  // log10 of the refined file's tuned values
  if (!o.refine_around.empty()) {
    // A narrow box around a good controller (e.g. tuned on the reduced model, refined on the multibody one):
    // +- span decades per parameter, a move of at most span/2 (a quarter of the box), the centre the first particle.
    // The box is not cut to the --bounds/--controller box: a refinement searches around its file, wherever it lies.
    const std::vector<double> values = tunableValues(scenarios.front().brakes.controller.params);
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (!(values[j] > 0.0 && std::isfinite(values[j])))
        throw InputError("--refine-around " + o.refine_around + ": " + tunableParameters(type)[j].key + " = " +
                         std::to_string(values[j]) + " is not > 0 (the refinement searches its log10)");
      refine_centre.push_back(std::log10(values[j]));
    }
    for (std::size_t j = 0; j < bounds.size(); ++j)
      bounds.dimensions[j] = {bounds[j].name, refine_centre[j] - o.refine_span, refine_centre[j] + o.refine_span,
                              o.refine_span / 2.0};
  }

  PsoSettings ps;
  (void)findPsoAlgorithm(o.algorithm, ps.algorithm);
  ps.particles = o.particles;
  ps.iterations = o.iterations;
  ps.seed = o.seed;
  ps.threads = o.threads;
  if (!refine_centre.empty()) ps.seeded_positions = {refine_centre};
  const PsoObjective fn = [&objective](const std::vector<double>& g) { return objective(g); };

  // Under mpirun: every rank has loaded the same scenarios; rank 0 runs the swarm, the others evaluate.
  const ProcessGroup& group = ProcessGroup::get();
  // Checkpoints: rank 0 holds the whole swarm (the other ranks only evaluate the positions it broadcasts), so it
  // alone writes them, and a run resumes from one with any number of processes (the result never depends on it).
  const bool checkpointing = group.isRoot();
  const CheckpointFolder checkpoint(o.out_dir);
  const nlohmann::json recorded_options = checkpointOptions(o, compensation);
  const nlohmann::json recorded_files = inputFilesRecord(tunedInputFiles(scenarios));
  std::optional<PsoCheckpoint> resume_from;
  std::vector<PsoResult> finished_runs;  // --compare-algorithms: the runs a checkpoint holds
  if (!o.resume_dir.empty() && group.isRoot()) {
    const nlohmann::json j = checkpoint.read(CheckpointFolder::kMainFile);
    const std::string file = (checkpoint.path() / CheckpointFolder::kMainFile).string();
    if (j.value("command", "") != "tune") throw InputError(file + ": not the checkpoint of an lgsim tune run");
    requireRecordedInputFiles(j, file);
    requireSameOptions(j.at("options"), recorded_options, file);
    requireSameInputFiles(j, recorded_files, file);
    if (o.compare_algorithms) {
      finished_runs = finishedRunsFromJson(j.at("finished_runs"), o.iterations, file);
      if (!j.at("state").is_null()) resume_from = psoCheckpointFromJson(j.at("state"), file);
    } else {
      resume_from = psoCheckpointFromJson(j.at("state"), file);
    }
  } else if (checkpointing && checkpoint.exists()) {
    throw InputError(checkpoint.path().string() + " holds the checkpoint of an interrupted run: continue it with --resume " +
                     o.out_dir + " (same options), or delete that folder to start afresh");
  }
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
      // A signal reaches every rank of an mpirun launch: these ones go on serving until rank 0 has written its
      // checkpoint and releases them.
      installStopRequestHandlers();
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

  const auto stopped = [&](int signal, const std::string& where) {
    if (::isatty(STDERR_FILENO)) std::cerr << "\n";
    std::cerr << "lgsim tune: stopped by " << signalName(signal) << " after " << where << "; checkpoint in "
              << checkpoint.path().string() << "\n  to continue: "
              << (o.command_line.empty() ? std::string("lgsim tune ... (the same options)") : o.command_line)
              << (given_options.resume_dir.empty() ? " --resume " + o.out_dir : std::string()) << "\n";
    return exitCodeForSignal(signal);
  };
  if (checkpointing) installStopRequestHandlers();

  if (o.compare_algorithms) {
    // Both algorithms over seeds 1..S, one run after the other (standard first), each evaluated like a tuning run.
    // The checkpoint holds the finished runs' curves and the running one's swarm after each iteration.
    const std::size_t n_seeds = static_cast<std::size_t>(o.seeds), n_runs = 2 * n_seeds;
    std::cerr << "comparing standard and improved PSO over " << o.seeds << " seeds (" << o.particles << " particles, "
              << o.iterations << " iterations each)\n";
    ProgressLine line("iteration", n_runs * static_cast<std::size_t>(o.iterations), ProgressLine::wanted(o.progress));
    const auto started = std::chrono::steady_clock::now();
    const auto saveCheckpoint = [&](const std::optional<PsoCheckpoint>& running) {
      const nlohmann::json j = {{"command", "tune"}, {"version", 1}, {"options", recorded_options},
                                {"input_files", recorded_files}, {"finished_runs", finishedRunsToJson(finished_runs)},
                                {"state", running ? psoCheckpointToJson(*running) : nlohmann::json()}};
      checkpoint.write(CheckpointFolder::kMainFile, j.dump() + "\n");
    };
    while (finished_runs.size() < n_runs) {
      const std::size_t k = finished_runs.size();
      PsoSettings run_settings = ps;
      run_settings.algorithm = k < n_seeds ? PsoAlgorithm::Standard : PsoAlgorithm::Improved;
      run_settings.seed = static_cast<std::uint64_t>(k % n_seeds + 1);
      const std::string run_name = std::string(k < n_seeds ? "standard" : "improved") + " seed " +
                                   std::to_string(k % n_seeds + 1);
      PsoHooks hooks = batch_hooks;
      hooks.progress = [&](const PsoIterationRecord& h) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        line.update(k * static_cast<std::size_t>(o.iterations) + static_cast<std::size_t>(h.iteration + 1), elapsed,
                    run_name);
      };
      hooks.checkpoint = [&](const PsoCheckpoint& c) {
        saveCheckpoint(c);
        return stopRequested() == 0;
      };
      const PsoResult r = resume_from ? resumePso(fn, bounds, run_settings, *resume_from, hooks)
                                      : runPso(fn, bounds, run_settings, hooks);
      resume_from.reset();
      if (!r.completed) {
        stopOtherRanks();
        return stopped(stopRequested(), "iteration " + std::to_string(r.history.size()) + " of " + run_name);
      }
      finished_runs.push_back(r);
      if (finished_runs.size() < n_runs) {
        saveCheckpoint(std::nullopt);
        if (stopRequested() != 0) {
          stopOtherRanks();
          return stopped(stopRequested(), run_name);
        }
      }
    }
    stopOtherRanks();
    PsoAlgorithmComparison cmp;
    cmp.standard.global_best = summariseGlobalBest(std::span<const PsoResult>(finished_runs.data(), n_seeds));
    cmp.improved.global_best = summariseGlobalBest(std::span<const PsoResult>(finished_runs.data() + n_seeds, n_seeds));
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
    checkpoint.remove();  // the results are complete: nothing left to continue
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
  if (checkpointing) {
    // After each move: the whole swarm to DIR.partial (atomically); a stop request ends the run there.
    hooks.checkpoint = [&](const PsoCheckpoint& c) {
      const nlohmann::json j = {{"command", "tune"}, {"version", 1}, {"options", recorded_options},
                                {"input_files", recorded_files}, {"state", psoCheckpointToJson(c)}};
      checkpoint.write(CheckpointFolder::kMainFile, j.dump() + "\n");
      return stopRequested() == 0;
    };
  }
  const PsoResult r = resume_from ? resumePso(fn, bounds, ps, *resume_from, hooks) : runPso(fn, bounds, ps, hooks);
  stopOtherRanks();
  if (!r.completed)
    return stopped(stopRequested(), "iteration " + std::to_string(r.history.size()) + " of " + std::to_string(o.iterations));

  std::ostringstream how;
  how << "tuned by: lgsim tune " << o.scenario << " --preset " << o.preset;
  if (!o.more_scenarios.empty()) {
    how << " --scenarios";
    for (const auto& f : o.more_scenarios) how << " " << f;
  }
  how << " --algorithm " << o.algorithm << " --particles " << o.particles << " --iterations " << o.iterations
      << " --seed " << o.seed << " --fitness " << o.fitness << " --combine " << o.combine;
  if (type == "adrc") how << " --bounds " << o.bounds << " --compensation " << compensation;
  how << " --skid-penalty " << o.skid_penalty << " --lock-penalty " << o.lock_penalty;
  how << " --recovery-penalty " << o.recovery_penalty;
  if (type == "adrc" || (type == "adrc_torque" && o.stability_penalty > 0.0))
    how << " --stability-penalty " << o.stability_penalty << " --stability-margin " << o.stability_margin
        << (o.stability_valve_corners ? " --stability-valve-corners" : "");
  if (!o.model.empty()) how << " --model " << o.model;
  for (const auto& kv : o.overrides) how << " --set " << kv;
  how << (o.both_tire_laws ? " --both-tire-laws" : " --one-tire-law");
  for (const auto& v : o.valve_variants) how << " --valve-variant " << v;
  if (!o.base_gains.empty()) how << " --base-gains " << o.base_gains;
  if (!o.refine_around.empty()) how << " --refine-around " << o.refine_around << " --refine-span " << o.refine_span;
  if (type != "adrc") how << " --controller " << o.controller;
  if (o.robust_samples > 0)
    how << " --robust-samples " << o.robust_samples << " --robust-seed " << o.robust_seed << " --robust-combine "
        << o.robust_combine;
  how << " (best fitness " << r.best_fitness << ")";
  writeFileAtomically(staging / "convergence.csv", csvOfHistory(r));
  // The ADRC's result is a gains file (lgsim run --gains); a baseline's a controller file (--controller-file).
  const std::string best_file = type == "adrc" ? "best_gains.yaml" : "best_controller.yaml";
  writeControllerFile((staging / best_file).string(), objective.controllerAt(r.best_position),
                      objective.scenarios().front().brakes.controller, how.str());

  nlohmann::json j;
  j["best_fitness"] = r.best_fitness;
  const std::vector<double> g = objective.gainsAt(r.best_position);
  j["controller"] = type;
  j["best_gains"] = nlohmann::json::object();
  for (std::size_t k = 0; k < g.size(); ++k) j["best_gains"][tunableParameters(type)[k].key] = g[k];
  j["robust_samples"] = o.robust_samples;
  if (type == "adrc" || type == "adrc_torque") {
    j["stability_penalty"] = o.stability_penalty;
    j["stability_margin"] = o.stability_margin;
    j["stability_valve_corners"] = o.stability_valve_corners;
    // The best gains over `lgsim stability`'s grid (the first scenario's plant), whether or not the term was on.
    j["best_stability_radius"] = objective.stabilityRadius(r.best_position);
  }
  if (!o.refine_around.empty()) {
    // Where the refinement started: the refined file's own fitness on this objective, particle 0's first
    // evaluation as the swarm kept it (not run again), so the summary says what the refinement gained.
    j["refine_around"] = absoluteNormalPath(o.refine_around).string();
    j["refine_span_decades"] = o.refine_span;
    if (!r.seeded_evaluations.empty()) {
      const PsoEvaluation& start = r.seeded_evaluations.front();
      j["refine_start_fitness"] = start.failed ? nlohmann::json() : nlohmann::json(start.fitness);
      // A throw's own message; a NaN or an infinity has only the null fitness.
      if (start.failure_kind == PsoFailureKind::Exception) j["refine_start_failure"] = start.failure_message;
    } else {  // resumed from a checkpoint that predates PsoResult::seeded_evaluations (or their kinds): evaluated here
      try {
        const double start = objective(refine_centre);
        j["refine_start_fitness"] = std::isfinite(start) ? nlohmann::json(start) : nlohmann::json();
      } catch (const std::exception& e) {  // the swarm gave it the failure penalty; the summary says why
        j["refine_start_fitness"] = nlohmann::json();
        j["refine_start_failure"] = e.what();
      }
    }
  }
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
  if (checkpointing) checkpoint.remove();  // the results are complete: nothing left to continue

  std::cout << "best fitness " << r.best_fitness << " after " << r.evaluations << " evaluations ("
            << r.failed_evaluations << " failed) in " << std::fixed << std::setprecision(1) << r.wall_time_s << " s\n"
            << std::defaultfloat << std::setprecision(6);
  for (std::size_t k = 0; k < g.size(); ++k) std::cout << "  " << tunableParameters(type)[k].key << " " << g[k];
  std::cout << (type == "adrc" ? " (" + compensation + " compensation)" : std::string()) << "\n";
  for (const auto& c : cases)
    std::cout << "  " << c["scenario"].get<std::string>() << ": efficiency " << c["braking_efficiency"].get<double>()
              << ", deep skids " << c["deep_skids"].get<int>() << ", locked " << (c["wheel_locked"].get<bool>() ? "yes" : "no")
              << "\n";
  std::cout << "  results: " << (out / best_file).string() << ", " << (out / "convergence.csv").string() << ", "
            << (out / "summary.json").string() << "\n"
            << "  use: lgsim run SCENARIO " << (type == "adrc" ? "--gains " : "--controller-file ")
            << (out / best_file).string() << "\n";
  if (o.plot) std::cout << "  report: " << (out / "report.html").string() << "\n";
  return 0;
}

}  // namespace lgsim::cli
