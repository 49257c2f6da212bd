// `lgsim loads SCENARIO [--vary KEY=v1,v2,...] [--set ...] --out DIR` (issue 11): the nose and main gear loads of
// the multibody model against Eqs. 2-3 at each instant's deceleration and against 14 CFR 25.493(e)
// (scenarios/run/loads.hpp). With --vary: one study per point (the product of every --vary's values), a table.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lgsim::cli {

struct LoadsOptions {
  std::string scenario;
  std::vector<std::string> vary;       ///< KEY=v1,v2,...
  std::vector<std::string> overrides;  ///< --set, applied to every point before its values
  std::string out_dir;
  bool progress = false;               ///< --progress: with --vary, the progress line also when stderr is not a terminal
};

CLI::App* addLoadsCommand(CLI::App& app, LoadsOptions& options);
int runLoadsCommand(const LoadsOptions& options);

}  // namespace lgsim::cli
