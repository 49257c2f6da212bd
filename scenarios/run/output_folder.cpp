#include "scenarios/run/output_folder.hpp"

#include <unistd.h>

#include <set>
#include <string>
#include <system_error>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The files an lgsim command writes into an output folder (and nothing else may be there to replace it):
/// its data files, the renderer's figures (*.png, *.svg) and report.html, and in a compare folder the runs'
/// sub-folders "<scenario>__<controller>" and a loads --vary folder's "point_<k>", holding only such files.
bool isOwnOutput(const fs::directory_entry& entry, int depth = 0) {
  static const std::set<std::string> names = {"timeseries.csv", "summary.json", "plots.png",       "compare.csv",
                                              "compare.md",     "best_gains.yaml", "convergence.csv",
                                              "algorithm_comparison.csv", "report.html", "drawing.json",
                                              "samples.csv", "statistics.json", "validation.csv",
                                              "validation.md", "validation_3d.csv", "loads.csv", "loads_summary.json",
                                              "loads_vary.csv", "loads_vary.md", "best_controller.yaml",
                                              "robustness.csv", "robustness.json", "robustness.md"};
  const std::string name = entry.path().filename().string();
  std::error_code ec;
  if (entry.is_directory(ec)) {
    const bool run_folder = name.find("__") != std::string::npos || name.rfind("point_", 0) == 0;
    if (depth > 0 || !run_folder || name.front() == '.') return false;
    for (const auto& e : fs::directory_iterator(entry.path(), ec))
      if (!isOwnOutput(e, depth + 1)) return false;
    return true;
  }
  if (!entry.is_regular_file(ec)) return false;
  return names.count(name) > 0 || endsWith(name, ".tmp") || endsWith(name, ".png") || endsWith(name, ".svg");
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
      if (!isOwnOutput(entry))
        throw InputError(target_.string() + ": the output folder holds '" + entry.path().filename().string() +
                         "', which lgsim did not write; choose another --out (lgsim replaces its output folder whole)");
    }
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw InputError(target_.string() + ": cannot create the output folder (" + ec.message() + ")");
  // Built by appending: g++ 12 falsely flags `"." + std::string&&` with -Wrestrict (GCC PR 105329).
  std::string staging_name = ".";
  staging_name += target_.filename().string();
  staging_name += ".partial-";
  staging_name += std::to_string(::getpid());
  staging_ = parent / staging_name;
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

std::string fileSafeName(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

std::string compareRunFolderName(const std::string& scenario, const std::string& controller) {
  return fileSafeName(scenario) + "__" + fileSafeName(controller);
}

}  // namespace lgsim
