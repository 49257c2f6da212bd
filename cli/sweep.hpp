// `lgsim sweep`: a Monte Carlo over scenario keys (issue 9), on threads and, under mpirun, over processes.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lgsim::cli {

struct SweepOptions {
  bool progress = false;  ///< --progress: the progress line also when stderr is not a terminal
  std::string scenario;
  std::vector<std::string> vary;       // KEY=DIST
  std::vector<std::string> overrides;  // --set, applied to every sample before its draws
  bool robustness = false;
  std::size_t samples = 100;
  int threads = 0;
  unsigned long long seed = 1;
  std::string out_dir;
  std::string resume_dir;    // --resume DIR: continue the interrupted sweep whose --out was DIR
  std::string command_line;  // the whole command as typed (for the "to continue" line)
};

/// Adds the subcommand to the app; returns it.
CLI::App* addSweepCommand(CLI::App& app, SweepOptions& options);

/// Runs it. Throws InputError for bad input (before any sample runs).
int runSweepCommand(const SweepOptions& options);

}  // namespace lgsim::cli
