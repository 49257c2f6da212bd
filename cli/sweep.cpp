#include "cli/sweep.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/checkpoint.hpp"
#include "cli/interrupt.hpp"
#include "cli/process_group.hpp"
#include "cli/progress.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/io/input_file_path.hpp"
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
    "probabilities. Reproducible by --seed with any --threads and any number of mpirun processes.\n"
    "Checkpoints: the rows done are saved in DIR.partial/ after each batch of samples; on SIGINT or SIGTERM the sweep\n"
    "stops after the current batch (exit 130 or 143) and prints the command that continues it (--resume DIR, same\n"
    "options). Under mpirun rank 0 saves the checkpoint and a sweep resumes with any number of processes; to stop\n"
    "one, signal the lgsim processes, not mpirun (which kills them a second after passing the signal on).";

/// The checkpoint file of batch b (from 0).
std::string batchFileName(std::size_t b) {
  std::ostringstream s;
  s << "batch-" << std::setw(6) << std::setfill('0') << b << ".json";
  return s.str();
}

/// A rank's share of a batch spread over the processes: batch[rank], batch[rank + K], ... (the cost of a sample
/// varies; interleaving evens it out).
std::vector<std::size_t> shareOf(const std::vector<std::size_t>& batch, const ProcessGroup& group) {
  std::vector<std::size_t> share;
  for (std::size_t k = static_cast<std::size_t>(group.rank()); k < batch.size(); k += static_cast<std::size_t>(group.size()))
    share.push_back(batch[k]);
  return share;
}

/// What a rank hands rank 0 after a batch: its share's outcomes by sample index, and the stop request it has had
/// (the signal, or 0), so that a signal to any one rank stops the whole sweep.
std::string batchReply(const std::vector<std::size_t>& share, const std::vector<SweepOutcome>& outcomes) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t k = 0; k < share.size(); ++k) rows.push_back({{"i", share[k]}, {"o", outcomes[k].toJson()}});
  return nlohmann::json{{"stop_signal", stopRequested()}, {"rows", rows}}.dump();
}

/// The ranks other than 0 under mpirun: evaluate their share of each batch rank 0 broadcasts, until it sends none
/// (the sweep has finished, or stopped on a signal once rank 0 has written the checkpoint and said so). Rank 0's
/// exit code is the launch's: these ranks end with 0, so that mpirun never ends rank 0 before it has finished.
void serveSweepBatches(const ProcessGroup& group, const SweepPlan& plan, const SweepLoader& loader, int threads) {
  for (;;) {
    std::string message;
    group.broadcast(message);
    const nlohmann::json m = nlohmann::json::parse(message);
    if (!m.contains("batch")) return;
    // From the first batch on, a signal waits for rank 0's checkpoint. Not before: when rank 0 refuses the
    // command (a checkpoint of other options, say), mpirun's SIGTERM ends this rank as usual, without a "stop
    // requested" line.
    installStopRequestHandlers();
    const std::vector<std::size_t> share = shareOf(m.at("batch").get<std::vector<std::size_t>>(), group);
    (void)group.gather(batchReply(share, evaluateSweep(plan, share, loader, threads)));
  }
}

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
  c->add_option("--out", o.out_dir, "output folder (required, unless --resume names it)");
  c->add_option("--resume", o.resume_dir,
                "continue the interrupted sweep whose --out was DIR from DIR.partial/ (give its options again)");
  c->add_flag("--progress", o.progress, "show the progress line also when stderr is not a terminal");
  return c;
}

int runSweepCommand(const SweepOptions& given_options) {
  SweepOptions o = given_options;
  if (o.out_dir.empty() && o.resume_dir.empty()) throw InputError("lgsim sweep: --out DIR is required");
  if (!o.out_dir.empty() && !o.resume_dir.empty() &&
      absoluteNormalPath(o.out_dir) != absoluteNormalPath(o.resume_dir))
    throw InputError("--resume " + o.resume_dir + ": a sweep continues into its own output folder, not --out " + o.out_dir);
  if (o.out_dir.empty()) o.out_dir = o.resume_dir;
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
  // ends of its support (each value of a list). The files these loads read are every file a sample can read (only
  // a list's values can name one, and each is loaded here): the checkpoint fingerprints them.
  std::vector<std::string> input_files;
  const auto check = [&](const std::vector<std::string>& extra, const std::string& what) {
    std::vector<std::string> overrides = o.overrides;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    try {
      for (const std::string& f : loadScenarioFile(o.scenario, overrides).input_files) addInputFile(input_files, f);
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

  // Checkpoints: DIR.partial/checkpoint.json records the options and how many batch files hold rows; each
  // batch-N.json holds one batch's outcomes by sample index, written once, so a checkpoint costs the batch, not the
  // sweep. Rank 0 gathers every batch's rows as it goes, so it alone writes and reads the checkpoint; since an
  // outcome depends on the seed and the sample index only, a sweep resumes with any number of processes.
  const CheckpointFolder checkpoint(o.out_dir);
  const nlohmann::json recorded_options = {
      {"scenario", {{"path", absoluteNormalPath(o.scenario).string()}, {"fingerprint", fileFingerprint(o.scenario)}}},
      {"vary", o.vary},
      {"set", o.overrides},
      {"robustness", o.robustness},
      {"samples", o.samples},
      {"seed", o.seed}};
  const nlohmann::json recorded_files = inputFilesRecord(input_files);
  const int threads = group.threadsPerProcess(o.threads);
  // Under mpirun a signal may reach any rank (mpirun passes SIGINT and SIGTERM on to all of them): each records it
  // and goes on serving, and the sweep stops after the batch in which any rank had one, once rank 0 has saved it.
  if (!group.isRoot()) {
    serveSweepBatches(group, plan, loader, threads);
    return 0;
  }

  std::vector<std::optional<SweepOutcome>> done(plan.samples.size());
  std::size_t batches_written = 0;
  double elapsed_before = 0.0;
  if (!o.resume_dir.empty()) {
    const nlohmann::json j = checkpoint.read(CheckpointFolder::kMainFile);
    const std::string file = (checkpoint.path() / CheckpointFolder::kMainFile).string();
    if (j.value("command", "") != "sweep") throw InputError(file + ": not the checkpoint of an lgsim sweep");
    requireRecordedInputFiles(j, file);
    requireSameOptions(j.at("options"), recorded_options, file);
    requireSameInputFiles(j, recorded_files, file);
    try {
      batches_written = j.at("batches").get<std::size_t>();
      elapsed_before = j.at("elapsed_s").get<double>();
      for (std::size_t b = 0; b < batches_written; ++b) {
        // Held by name: a range-for over read(...).at("rows") would iterate a destroyed temporary.
        const nlohmann::json batch = checkpoint.read(batchFileName(b));
        for (const auto& item : batch.at("rows")) {
          done.at(item.at("i").get<std::size_t>()) = SweepOutcome::fromJson(item.at("o"));
        }
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file + ": not a sweep checkpoint (" + e.what() + ")");
    } catch (const std::out_of_range& e) {
      throw InputError(file + ": not a sweep checkpoint (" + e.what() + ")");
    }
  } else if (checkpoint.exists()) {
    throw InputError(checkpoint.path().string() + " holds the checkpoint of an interrupted sweep: continue it with --resume " +
                     o.out_dir + " (same options), or delete that folder to start afresh");
  }

  OutputFolder folder(o.out_dir);  // checked now; replaced whole when the sweep has finished
  installStopRequestHandlers();

  // The samples left, in sample order.
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.samples.size(); ++i)
    if (!done[i]) todo.push_back(i);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto elapsed = [&] { return elapsed_before + std::chrono::duration<double>(Clock::now() - start).count(); };
  const bool show = ProgressLine::wanted(o.progress);
  std::size_t done_count = plan.samples.size() - todo.size();
  ProgressLine line("sample", plan.samples.size(), show);
  const std::string progress_detail = group.size() > 1 ? "(" + std::to_string(group.size()) + " processes)" : "";

  // Batches of samples, a checkpoint after each: 32 per thread of the launch (enough to keep every thread busy
  // however the samples' costs vary), at most about 1000 of them. Under mpirun each rank evaluates its share of a
  // batch and rank 0 gathers the rows before it writes the checkpoint.
  const std::size_t batch_size = std::max<std::size_t>(
      32 * static_cast<std::size_t>(std::max(1, threads)) * static_cast<std::size_t>(group.size()), plan.samples.size() / 1000);
  const auto releaseOtherRanks = [&] {
    std::string message = nlohmann::json{{"finished", true}}.dump();
    group.broadcast(message);
  };
  for (std::size_t first = 0; first < todo.size(); first += batch_size) {
    const std::vector<std::size_t> batch(todo.begin() + static_cast<std::ptrdiff_t>(first),
                                         todo.begin() + static_cast<std::ptrdiff_t>(std::min(todo.size(), first + batch_size)));
    std::string message = nlohmann::json{{"batch", batch}}.dump();
    group.broadcast(message);
    const std::vector<std::size_t> share = shareOf(batch, group);
    const auto progress = [&](std::size_t done_in_share, std::size_t) {
      // Rank 0 sees its own share only; the other ranks' equal shares go at about its pace.
      line.update(done_count + done_in_share * batch.size() / share.size(), elapsed(), progress_detail);
    };
    const std::vector<std::string> replies =
        group.gather(batchReply(share, evaluateSweep(plan, share, loader, threads, progress)));
    int stop_signal = 0;
    for (const auto& reply : replies) {
      const nlohmann::json r = nlohmann::json::parse(reply);
      if (stop_signal == 0) stop_signal = r.at("stop_signal").get<int>();
      for (const auto& item : r.at("rows")) done.at(item.at("i").get<std::size_t>()) = SweepOutcome::fromJson(item.at("o"));
    }
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t i : batch) {
      if (!done[i]) throw std::runtime_error("lgsim sweep: sample " + std::to_string(i) + " was not evaluated");
      rows.push_back({{"i", i}, {"o", done[i]->toJson()}});
    }
    done_count += batch.size();
    const bool last = first + batch_size >= todo.size();
    if (last) break;  // the last batch's rows go straight into the outputs
    // The batch's rows first, then the main file that counts them: a checkpoint is always a whole one.
    checkpoint.write(batchFileName(batches_written), nlohmann::json{{"rows", rows}}.dump() + "\n");
    ++batches_written;
    checkpoint.write(CheckpointFolder::kMainFile,
                     nlohmann::json{{"command", "sweep"}, {"version", 1}, {"options", recorded_options},
                                    {"input_files", recorded_files}, {"batches", batches_written}, {"elapsed_s", elapsed()}}
                             .dump(2) +
                         "\n");
    if (stop_signal == 0) stop_signal = stopRequested();  // one that came while rank 0 wrote
    if (stop_signal != 0) {
      if (show) std::cerr << "\n";
      std::cerr << "lgsim sweep: stopped by " << signalName(stop_signal) << " after " << done_count << " of "
                << plan.samples.size() << " samples; checkpoint in " << checkpoint.path().string() << "\n  to continue: "
                << (o.command_line.empty() ? std::string("lgsim sweep ... (the same options)") : o.command_line)
                << (o.resume_dir.empty() ? " --resume " + o.out_dir : std::string()) << std::endl;
      releaseOtherRanks();
      return exitCodeForSignal(stop_signal);
    }
  }
  releaseOtherRanks();
  std::vector<SweepOutcome> outcomes;
  for (const auto& outcome : done) outcomes.push_back(*outcome);
  const double wall = elapsed();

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
  writeFileAtomically(folder.staging() / "samples.csv", sweepSamplesCsv(plan, outcomes));
  writeFileAtomically(folder.staging() / "statistics.json", sweepStatisticsJson(stats, about).dump(2) + "\n");
  folder.commit();
  checkpoint.remove();  // the results are complete: nothing left to continue

  std::cout << "sweep of " << o.scenario << ": " << plan.samples.size() << " samples in " << std::fixed
            << std::setprecision(1) << wall << " s" << std::defaultfloat << "\n"
            << sweepStatisticsTable(stats) << "  results: " << (folder.target() / "samples.csv").string() << ", "
            << (folder.target() / "statistics.json").string() << "\n";
  return 0;
}

}  // namespace lgsim::cli
