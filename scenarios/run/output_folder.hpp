// A command owns its output folder: everything is written into a staging folder beside it, and only a run
// that succeeds replaces the folder, whole (README "Outputs"). A failed run leaves the previous folder as it
// was and no staging folder behind; nothing partial ever sits under the folder's name.
#pragma once

#include <filesystem>
#include <string>

namespace lgsim {

class OutputFolder {
 public:
  /// Creates the staging folder now, so that a folder that cannot be written is bad input (InputError) before
  /// anything runs. An existing `target` is replaced at commit() only if it holds nothing but lgsim's own
  /// output files (it is refused here otherwise: lgsim never deletes a folder of the user's).
  explicit OutputFolder(std::filesystem::path target);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  /// Removes the staging folder unless commit() ran.
  ~OutputFolder();

  /// Where to write.
  [[nodiscard]] const std::filesystem::path& staging() const { return staging_; }
  /// Where the results will be after commit().
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }
  /// Replaces the target folder with the staging folder.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace lgsim

namespace lgsim {

/// `s` with every character outside [A-Za-z0-9._-] replaced by '_' (and no leading '.').
[[nodiscard]] std::string fileSafeName(const std::string& s);

/// The sub-folder of one run inside a `lgsim compare` folder: "<scenario>__<controller>", every character
/// outside [A-Za-z0-9._-] replaced by '_' (a file-name-safe name on every system).
[[nodiscard]] std::string compareRunFolderName(const std::string& scenario, const std::string& controller);

}  // namespace lgsim
