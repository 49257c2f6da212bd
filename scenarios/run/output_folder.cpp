#include "scenarios/run/output_folder.hpp"

#include <unistd.h>

#include <set>
#include <string>
#include <system_error>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

namespace fs = std::filesystem;

namespace {

/// The files an lgsim command writes into an output folder (and nothing else may be there to replace it).
bool isOwnOutput(const fs::path& p) {
  static const std::set<std::string> names = {"timeseries.csv", "summary.json", "plots.png",       "compare.csv",
                                              "compare.md",     "best_gains.yaml", "convergence.csv",
                                              "algorithm_comparison.csv", "samples.csv",     "statistics.json"};
  const std::string name = p.filename().string();
  return names.count(name) > 0 || (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0);
}

}  // namespace

OutputFolder::OutputFolder(fs::path target) : target_(std::move(target)) {
  if (target_.empty()) throw InputError("the output folder name is empty");
  if (!target_.has_filename()) target_ = target_.parent_path();
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec))
      throw InputError(target_.string() + ": the output folder exists and is not a folder");
    for (const auto& entry : fs::directory_iterator(target_, ec)) {
      if (!entry.is_regular_file() || !isOwnOutput(entry.path()))
        throw InputError(target_.string() + ": the output folder holds '" + entry.path().filename().string() +
                         "', which lgsim did not write; choose another --out (lgsim replaces its output folder whole)");
    }
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw InputError(target_.string() + ": cannot create the output folder (" + ec.message() + ")");
  staging_ = parent / ("." + target_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw InputError(target_.string() + ": cannot write the output folder (" + ec.message() + ")");
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::commit() {
  // Move the old folder aside, the new one in, then delete the old one: the target never holds a mix.
  const fs::path old = staging_.string() + ".old";
  std::error_code ec;
  fs::remove_all(old, ec);
  const bool had_old = fs::exists(target_);
  if (had_old) fs::rename(target_, old);
  fs::rename(staging_, target_);
  committed_ = true;
  if (had_old) fs::remove_all(old, ec);
}

}  // namespace lgsim
