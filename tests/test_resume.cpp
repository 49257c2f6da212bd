// No lost work (issue 13 item 6): `lgsim tune` and `lgsim sweep` save a checkpoint after each iteration or batch,
// stop cleanly on SIGINT or SIGTERM (exit 130 or 143, the checkpoint on disk, no output folder that looks complete)
// and `--resume DIR` continues to exactly the result of the uninterrupted run: the same best_gains.yaml,
// convergence.csv and summary.json (wall times aside) for the tuner, the same samples.csv and statistics.json for
// the sweep. The interrupted process is the real executable receiving a real signal once its first checkpoint is
// on disk; a checkpoint that missed part of the state (the swarm's velocities or personal bests, the random
// stream, a batch of rows) would give other bytes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/outputs.hpp"

namespace lgsim {
namespace {

namespace fs = std::filesystem;
using test::readText;
using test::withoutKeys;
using test::withoutLastColumn;
using test::runLgsim;
using test::scenarioYaml;
using test::TempDir;

struct Interrupted {
  int exit_code = -1;  // -1: ended by the signal itself (no handler), -2: ended before the checkpoint appeared
  std::string output;
};

/// Starts `lgsim ARGS`, waits until `checkpoint` exists, sends `signal` and waits for the process to end.
Interrupted interruptOnceCheckpointed(const std::string& args, const fs::path& checkpoint, int signal,
                                      const fs::path& log) {
  const std::string cmd = "exec " + std::string(LGSIM_EXE) + " " + args + " >" + log.string() + " 2>&1";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  Interrupted r;
  int status = 0;
  bool ended = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ended = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!ended) {
    ::kill(pid, signal);
    ::waitpid(pid, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  } else {
    r.exit_code = -2;
  }
  r.output = readText(log);
  return r;
}

/// `lgsim ARGS` run whole into DIR/a, then again into DIR/b and stopped by SIGINT at its first checkpoint
/// (DIR/b.partial/checkpoint.json): the pair every resume test compares.
struct WholeThenInterrupted {
  test::CliOutcome whole;
  fs::path b, checkpoint;
  Interrupted stopped;
};
WholeThenInterrupted runWholeThenInterrupted(const TempDir& dir, const std::string& args, const std::string& log) {
  WholeThenInterrupted r;
  r.whole = runLgsim(args + " --out " + (dir / "a").string());
  r.b = dir / "b";
  r.checkpoint = dir / "b.partial" / "checkpoint.json";
  r.stopped = interruptOnceCheckpointed(args + " --out " + r.b.string(), r.checkpoint, SIGINT, dir / log);
  return r;
}

/// The refinement tuning of the refinement tests: wet runway, the default ADRC gains +- 0.1 decades.
std::string refinementTuneArgs(const TempDir& dir, const std::string& name) {
  const std::string file = dir.write(
      "tune.yaml", scenarioYaml(name, "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                      "controller: {type: adrc}\n"));
  return "tune " + file + " --particles 4 --iterations 8 --seed 3 --model reduced --one-tire-law --threads 1 "
         "--refine-around " + std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml --refine-span 0.1";
}

TEST(Resume, AnInterruptedTuneResumesToTheUninterruptedResult) {
  TempDir dir("resume_tune");
  const std::string file =
      dir.write("tune.yaml", scenarioYaml("resume_tune", "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                                         "controller: {type: adrc}\n"));
  const std::string args = "tune " + file + " --particles 4 --iterations 8 --seed 3 --model reduced";
  const auto whole = runLgsim(args + " --threads 1 --out " + (dir / "a").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  const fs::path b = dir / "b";
  const fs::path checkpoint = dir / "b.partial" / "checkpoint.json";
  const Interrupted stopped =
      interruptOnceCheckpointed(args + " --threads 1 --out " + b.string(), checkpoint, SIGINT, dir / "b.log");
  ASSERT_EQ(stopped.exit_code, 130) << stopped.output;
  EXPECT_NE(stopped.output.find("--resume " + b.string()), std::string::npos) << stopped.output;
  EXPECT_TRUE(fs::exists(checkpoint));
  EXPECT_FALSE(fs::exists(b)) << "an interrupted run left something that looks like a result";
  for (const auto& e : fs::directory_iterator(dir.path()))  // the staging folder went away with the run
    EXPECT_EQ(e.path().filename().string().find(".b.partial-"), std::string::npos) << e.path();

  // Options that differ from the checkpoint's are bad input, naming the option; a fresh run into the folder of
  // an interrupted one is refused (it would throw the checkpoint away).
  const auto other_seed = runLgsim(args + " --seed 4 --resume " + b.string());
  EXPECT_EQ(other_seed.exit_code, 2) << other_seed.output;
  EXPECT_NE(other_seed.output.find("seed"), std::string::npos) << other_seed.output;
  const auto fresh = runLgsim(args + " --out " + b.string());
  EXPECT_EQ(fresh.exit_code, 2) << fresh.output;
  EXPECT_NE(fresh.output.find("--resume"), std::string::npos) << fresh.output;

  // Resumed on two threads (the thread count never changes the result).
  const auto resumed = runLgsim(args + " --threads 2 --resume " + b.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_FALSE(fs::exists(dir / "b.partial")) << "the checkpoint outlived the complete result";
  EXPECT_EQ(readText(dir / "a" / "best_gains.yaml"), readText(b / "best_gains.yaml"));
  const std::string conv = readText(dir / "a" / "convergence.csv");
  EXPECT_EQ(std::count(conv.begin(), conv.end(), '\n'), 9) << conv;  // header and eight iterations
  EXPECT_EQ(withoutLastColumn(conv), withoutLastColumn(readText(b / "convergence.csv")));
  const std::vector<std::string> keys = {"wall_time_s", "threads"};
  EXPECT_EQ(withoutKeys(readText(dir / "a" / "summary.json"), keys), withoutKeys(readText(b / "summary.json"), keys));
}

// A refinement's start (particle 0's first evaluation, the summary's refine_start_fitness) is evaluated once, at the
// first iteration: an interrupted refinement's checkpoint carries it, and the resumed run reports the uninterrupted
// run's figure from there.
TEST(Resume, AnInterruptedRefinementKeepsItsStartInTheCheckpoint) {
  TempDir dir("resume_refine");
  const std::string args = refinementTuneArgs(dir, "resume_refine");
  const auto [whole, b, checkpoint, stopped] = runWholeThenInterrupted(dir, args, "b.log");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const nlohmann::json a = nlohmann::json::parse(readText(dir / "a" / "summary.json"));
  const double start = a.at("refine_start_fitness").get<double>();
  ASSERT_EQ(stopped.exit_code, 130) << stopped.output;
  const nlohmann::json saved = nlohmann::json::parse(readText(checkpoint)).at("state").at("seeded_evaluations");
  ASSERT_EQ(saved.size(), 1u) << saved;
  EXPECT_EQ(saved[0].at("fitness").get<double>(), start);
  EXPECT_FALSE(saved[0].at("failed").get<bool>());

  const auto resumed = runLgsim(args + " --resume " + b.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const std::vector<std::string> keys = {"wall_time_s", "threads"};
  EXPECT_EQ(withoutKeys(readText(dir / "a" / "summary.json"), keys), withoutKeys(readText(b / "summary.json"), keys));
}

// A checkpoint written before the seeded evaluations recorded their failure's kind (failure_kind, failure_message)
// still resumes, to the uninterrupted run's summary: the start is then evaluated again for refine_start_fitness, as
// for a checkpoint that predates the seeded evaluations.
TEST(Resume, ARefinementCheckpointWithoutTheFailureKindResumesToTheUninterruptedResult) {
  TempDir dir("resume_refine_kindless");
  const std::string args = refinementTuneArgs(dir, "resume_refine_kindless");
  const auto [whole, b, checkpoint, stopped] = runWholeThenInterrupted(dir, args, "b.log");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  ASSERT_EQ(stopped.exit_code, 130) << stopped.output;
  nlohmann::json saved = nlohmann::json::parse(readText(checkpoint));
  nlohmann::json& seeded = saved.at("state").at("seeded_evaluations");
  ASSERT_EQ(seeded.size(), 1u) << seeded;
  ASSERT_TRUE(seeded[0].contains("failure_kind")) << seeded;
  seeded[0].erase("failure_kind");
  seeded[0].erase("failure_message");
  { std::ofstream(checkpoint) << saved.dump(2) << "\n"; }

  const auto resumed = runLgsim(args + " --resume " + b.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const std::vector<std::string> keys = {"wall_time_s", "threads"};
  EXPECT_EQ(withoutKeys(readText(dir / "a" / "summary.json"), keys), withoutKeys(readText(b / "summary.json"), keys));
}

// The checkpoint fingerprints the input files: an edited file is not resumed as if it were the one the run started
// with (its start and box would differ). That holds for the refined controller file and for the gains file it names
// (read under the controller file's keys); the same files, restored byte for byte, resume.
TEST(Resume, AnEditedRefinedFileOrTheGainsFileItNamesIsNotResumed) {
  TempDir dir("resume_edited");
  const std::string file =
      dir.write("tune.yaml", scenarioYaml("resume_edited", "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                                           "controller: {type: adrc}\n"));
  const std::string gains_text = "k1: 1470\nk2: 33\nbeta01: 402\nbeta02: 4.99e4\nbeta03: 3.21e5\n";
  const std::string refined_text = "type: adrc\ngains_file: nested_gains.yaml\nk2: 35\n";
  const std::string gains = dir.write("nested_gains.yaml", gains_text);
  const std::string refined = dir.write("refined.yaml", refined_text);
  const std::string args = "tune " + file + " --particles 4 --iterations 8 --seed 3 --model reduced --one-tire-law "
                           "--threads 1 --refine-around " + refined + " --refine-span 0.1";
  const fs::path b = dir / "b";
  const fs::path checkpoint = dir / "b.partial" / "checkpoint.json";
  const Interrupted stopped = interruptOnceCheckpointed(args + " --out " + b.string(), checkpoint, SIGINT, dir / "b.log");
  ASSERT_EQ(stopped.exit_code, 130) << stopped.output;

  // The nested gains file edited (another k1): refused, naming it (the scenarios read it: Scenario::input_files).
  dir.write("nested_gains.yaml", "k1: 1500\nk2: 33\nbeta01: 402\nbeta02: 4.99e4\nbeta03: 3.21e5\n");
  const auto nested_edited = runLgsim(args + " --resume " + b.string());
  EXPECT_EQ(nested_edited.exit_code, 2) << nested_edited.output;
  EXPECT_NE(nested_edited.output.find(fs::path(gains).lexically_normal().string() + " has been edited"), std::string::npos)
      << nested_edited.output;
  EXPECT_TRUE(fs::exists(checkpoint)) << "a refused resume lost the checkpoint";
  EXPECT_FALSE(fs::exists(b));
  dir.write("nested_gains.yaml", gains_text);

  // The refined file itself edited: refused as well.
  dir.write("refined.yaml", "type: adrc\ngains_file: nested_gains.yaml\nk2: 36\n");
  const auto refined_edited = runLgsim(args + " --resume " + b.string());
  EXPECT_EQ(refined_edited.exit_code, 2) << refined_edited.output;
  EXPECT_NE(refined_edited.output.find("refine_around"), std::string::npos) << refined_edited.output;
  dir.write("refined.yaml", refined_text);

  const auto resumed = runLgsim(args + " --resume " + b.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_TRUE(fs::exists(b / "summary.json"));
}

/// A scenario in `dir` that names its own aircraft file and gains file (copies of the shipped ones, by relative
/// path): the files a checkpoint must fingerprint beyond the scenario file itself.
struct NestedFiles {
  std::string scenario, aircraft, gains, aircraft_text, gains_text;
};
NestedFiles writeNestedFiles(const TempDir& dir, const std::string& name) {
  NestedFiles f;
  f.aircraft_text = readText(test::referenceAircraftFile());
  f.gains_text = readText(std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml");
  f.aircraft = dir.write("aircraft.yaml", f.aircraft_text);
  f.gains = dir.write("gains.yaml", f.gains_text);
  f.scenario = dir.write("nested.yaml", "name: " + name + "\naircraft: aircraft.yaml\ninitial: {speed_mps: 72}\n"
                                        "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                        "controller: {type: adrc, gains_file: gains.yaml}\n");
  return f;
}

/// `text` with its first `from` replaced by `to` (the test's edit of an input file; the text must hold it).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("no '" + from + "' to edit");
  return text.replace(at, from.size(), to);
}

/// With the checkpoint of `resume` (a command ending in --resume DIR) on disk: an edited aircraft file, an edited
/// gains file and a checkpoint without the files' record are each refused (exit 2, naming the file or saying why,
/// the checkpoint kept); the files restored byte for byte, it resumes (exit 0).
void expectEditedNestedFilesRefused(const TempDir& dir, const NestedFiles& f, const std::string& resume,
                                    const fs::path& checkpoint) {
  const nlohmann::json saved = nlohmann::json::parse(readText(checkpoint));
  ASSERT_TRUE(saved.contains("input_files")) << saved.dump();
  std::vector<std::string> recorded;
  for (const auto& e : saved.at("input_files")) recorded.push_back(e.at("path").get<std::string>());
  EXPECT_NE(std::find(recorded.begin(), recorded.end(), f.aircraft), recorded.end()) << saved.at("input_files");
  EXPECT_NE(std::find(recorded.begin(), recorded.end(), f.gains), recorded.end()) << saved.at("input_files");

  // The aircraft's mass edited: refused, naming the aircraft file.
  dir.write("aircraft.yaml", replaced(f.aircraft_text, "mass_kg: 15000", "mass_kg: 15100"));
  const auto aircraft_edited = runLgsim(resume);
  EXPECT_EQ(aircraft_edited.exit_code, 2) << aircraft_edited.output;
  EXPECT_NE(aircraft_edited.output.find(f.aircraft + " has been edited"), std::string::npos) << aircraft_edited.output;
  dir.write("aircraft.yaml", f.aircraft_text);

  // The scenario's gains file edited (another k1): refused, naming it.
  dir.write("gains.yaml", replaced(f.gains_text, "k1: 1470.44033", "k1: 1500"));
  const auto gains_edited = runLgsim(resume);
  EXPECT_EQ(gains_edited.exit_code, 2) << gains_edited.output;
  EXPECT_NE(gains_edited.output.find(f.gains + " has been edited"), std::string::npos) << gains_edited.output;
  dir.write("gains.yaml", f.gains_text);

  // A checkpoint from before the record: whether its files changed cannot be told, so it is refused, saying so.
  const std::string text = readText(checkpoint);
  nlohmann::json old = saved;
  old.erase("input_files");
  { std::ofstream(checkpoint) << old.dump() << "\n"; }
  const auto predates = runLgsim(resume);
  EXPECT_EQ(predates.exit_code, 2) << predates.output;
  EXPECT_NE(predates.output.find("predates the fingerprints"), std::string::npos) << predates.output;
  { std::ofstream(checkpoint) << text; }

  EXPECT_TRUE(fs::exists(checkpoint)) << "a refused resume lost the checkpoint";
  const auto resumed = runLgsim(resume);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
}

// The tune and sweep checkpoints fingerprint every file the scenarios read, not only the files on the command line:
// the scenario's aircraft file and its own gains file, edited, are not resumed as if unchanged (a sweep's samples
// each load the scenario, and so its files, again).
TEST(Resume, ATuneOrSweepWhoseScenarioAircraftOrGainsFileWasEditedIsNotResumed) {
  struct Case {
    std::string args, result_file;
  };
  for (const std::string name : {"tune", "sweep"}) {
    TempDir dir("resume_nested_" + name);
    const NestedFiles f = writeNestedFiles(dir, "resume_nested_" + name);
    // Tune: 8 iterations, a checkpoint after each; sweep: 96 samples in batches of 32 (one thread), two left.
    const Case c = name == "tune"
                       ? Case{"tune " + f.scenario + " --particles 4 --iterations 8 --seed 3 --model reduced "
                                                           "--one-tire-law --threads 1", "summary.json"}
                       : Case{"sweep " + f.scenario + " --vary 'initial.speed_mps=uniform(50,80)' --samples 96 "
                                                            "--seed 2 --threads 1", "samples.csv"};
    const fs::path b = dir / "b";
    const fs::path checkpoint = dir / "b.partial" / "checkpoint.json";
    const Interrupted stopped = interruptOnceCheckpointed(c.args + " --out " + b.string(), checkpoint, SIGINT, dir / "b.log");
    EXPECT_EQ(stopped.exit_code, 130) << name << ": " << stopped.output;
    if (stopped.exit_code != 130) continue;  // the other command still runs
    expectEditedNestedFilesRefused(dir, f, c.args + " --resume " + b.string(), checkpoint);
    EXPECT_TRUE(fs::exists(b / c.result_file)) << name;
  }
}

// A gains file given on the command line (--set controller.gains_file=F) rather than in the scenario is one of the
// files the run read: edited after the checkpoint, tune and sweep refuse to resume (exit 2, naming F, the checkpoint
// kept); restored byte for byte, they resume.
TEST(Resume, AGainsFileSetOnTheCommandLineThatWasEditedIsNotResumed) {
  TempDir dir("resume_set_gains");
  const std::string file =
      dir.write("plain.yaml", scenarioYaml("resume_set_gains", "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                                               "controller: {type: adrc}\n"));
  const std::string gains_text = readText(std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml");
  const std::string gains = dir.write("set_gains.yaml", gains_text);
  const std::string set = " --set controller.gains_file=" + gains;
  // Tune: 8 iterations, a checkpoint after each; sweep: 96 samples in batches of 32 (one thread), two left.
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"tune", "tune " + file + set + " --particles 4 --iterations 8 --seed 3 --model reduced --one-tire-law --threads 1"},
      {"sweep", "sweep " + file + set + " --vary 'initial.speed_mps=uniform(50,80)' --samples 96 --seed 2 --threads 1"}};
  for (const auto& [name, args] : commands) {
    const fs::path out = dir / name;
    const fs::path checkpoint = dir / (name + ".partial") / "checkpoint.json";
    const Interrupted stopped =
        interruptOnceCheckpointed(args + " --out " + out.string(), checkpoint, SIGINT, dir / (name + ".log"));
    ASSERT_EQ(stopped.exit_code, 130) << name << ": " << stopped.output;

    dir.write("set_gains.yaml", replaced(gains_text, "k1: 1470.44033", "k1: 1500"));
    const auto edited = runLgsim(args + " --resume " + out.string());
    EXPECT_EQ(edited.exit_code, 2) << name << ": " << edited.output;
    EXPECT_NE(edited.output.find(fs::path(gains).lexically_normal().string() + " has been edited"), std::string::npos)
        << name << ": " << edited.output;
    EXPECT_TRUE(fs::exists(checkpoint)) << name << ": a refused resume lost the checkpoint";
    EXPECT_FALSE(fs::exists(out)) << name;

    dir.write("set_gains.yaml", gains_text);
    const auto resumed = runLgsim(args + " --resume " + out.string());
    EXPECT_EQ(resumed.exit_code, 0) << name << ": " << resumed.output;
  }
}

// --compare-algorithms (both algorithms over several seeds, run after run): the checkpoint holds the finished runs'
// curves and the running swarm; interrupted in its first run and again later, it resumes to the same comparison.
TEST(Resume, AnInterruptedAlgorithmComparisonResumesToTheUninterruptedResult) {
  TempDir dir("resume_compare");
  const std::string file =
      dir.write("tune.yaml", scenarioYaml("resume_compare", "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                                            "controller: {type: adrc}\n"));
  const std::string args =
      "tune " + file + " --compare-algorithms --seeds 2 --particles 3 --iterations 4 --model reduced --one-tire-law "
      "--threads 1";
  const auto [whole, b, checkpoint, first] = runWholeThenInterrupted(dir, args, "b1.log");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  ASSERT_EQ(first.exit_code, 130) << first.output;
  EXPECT_NE(first.output.find("--resume " + b.string()), std::string::npos) << first.output;
  EXPECT_FALSE(fs::exists(b)) << "an interrupted run left something that looks like a result";
  // A plain tuning of the same scenario is not this run: refused, naming the option.
  const std::string plain = "tune " + file + " --particles 3 --iterations 4 --model reduced --one-tire-law --threads 1";
  const auto other_mode = runLgsim(plain + " --resume " + b.string());
  EXPECT_EQ(other_mode.exit_code, 2) << other_mode.output;
  EXPECT_NE(other_mode.output.find("compare_algorithms"), std::string::npos) << other_mode.output;

  // Interrupted again once it has moved on (a later checkpoint), then resumed to the end.
  const std::string before = readText(checkpoint);
  const std::string resume = args + " --resume " + b.string();
  Interrupted second;
  {
    // The resumed run's first checkpoint replaces the file; wait for different contents, then interrupt.
    const std::string cmd = "exec " + std::string(LGSIM_EXE) + " " + resume + " >" + (dir / "b2.log").string() + " 2>&1";
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    bool ended = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (std::chrono::steady_clock::now() < deadline) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        ended = true;
        break;
      }
      if (fs::exists(checkpoint) && readText(checkpoint) != before) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!ended) {
      ::kill(pid, SIGINT);
      ::waitpid(pid, &status, 0);
    }
    second.exit_code = ended ? -2 : (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    second.output = readText(dir / "b2.log");
  }
  ASSERT_EQ(second.exit_code, 130) << second.output;
  const auto resumed = runLgsim(resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_FALSE(fs::exists(dir / "b.partial")) << "the checkpoint outlived the complete result";
  const std::string csv = readText(dir / "a" / "algorithm_comparison.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;  // header and four iterations
  EXPECT_EQ(csv, readText(b / "algorithm_comparison.csv"));
  EXPECT_EQ(readText(dir / "a" / "summary.json"), readText(b / "summary.json"));
}

TEST(Resume, AnInterruptedSweepResumesToTheUninterruptedResult) {
  TempDir dir("resume_sweep");
  const std::string file =
      dir.write("sweep.yaml", scenarioYaml("resume_sweep", "runway: {segments: [{from_m: 0, condition: wet}]}\n"
                                                           "controller: {type: adrc}\n"));
  // 256 samples in batches of 32 (one thread): eight batches, so that two interruptions find work left.
  const std::string args = "sweep " + file + " --vary 'initial.speed_mps=uniform(50,80)' --vary "
                           "'brakes.valve_lag_s=uniform(0.01,0.03)' --samples 256 --seed 2 --threads 1";
  const auto whole = runLgsim(args + " --out " + (dir / "a").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  const fs::path b = dir / "b";
  const fs::path main_file = dir / "b.partial" / "checkpoint.json";
  const Interrupted first = interruptOnceCheckpointed(args + " --out " + b.string(), main_file, SIGINT, dir / "b1.log");
  ASSERT_EQ(first.exit_code, 130) << first.output;
  EXPECT_NE(first.output.find("--resume " + b.string()), std::string::npos) << first.output;
  EXPECT_FALSE(fs::exists(b));
  // The resumed sweep interrupted again, by SIGTERM once its own first batch is saved, then resumed to the end.
  std::size_t saved = 0;
  for (const auto& e : fs::directory_iterator(dir / "b.partial"))
    saved += e.path().filename().string().rfind("batch-", 0) == 0 ? 1 : 0;
  ASSERT_GE(saved, 1u);
  ASSERT_LE(saved, 6u) << "too little left to interrupt twice";
  char name[32];
  std::snprintf(name, sizeof name, "batch-%06zu.json", saved);
  const fs::path second_batch = dir / "b.partial" / name;
  const Interrupted second =
      interruptOnceCheckpointed(args + " --resume " + b.string(), second_batch, SIGTERM, dir / "b2.log");
  ASSERT_EQ(second.exit_code, 143) << second.output;
  EXPECT_FALSE(fs::exists(b));

  const auto other_samples = runLgsim(args + " --samples 300 --resume " + b.string());
  EXPECT_EQ(other_samples.exit_code, 2) << other_samples.output;
  EXPECT_NE(other_samples.output.find("samples"), std::string::npos) << other_samples.output;

  const auto resumed = runLgsim(args + " --resume " + b.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_FALSE(fs::exists(dir / "b.partial"));
  const std::string csv = readText(dir / "a" / "samples.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 257);  // header and every sample
  EXPECT_EQ(csv, readText(b / "samples.csv"));
  const std::vector<std::string> keys = {"wall_time_s"};
  EXPECT_EQ(withoutKeys(readText(dir / "a" / "statistics.json"), keys),
            withoutKeys(readText(b / "statistics.json"), keys));
}

}  // namespace
}  // namespace lgsim
