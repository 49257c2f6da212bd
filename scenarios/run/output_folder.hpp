// A command owns its output folder: everything is written into a staging folder beside it, and only a run
// that succeeds replaces the folder, whole (README "Outputs"). A failed run leaves the previous folder as it
// was and no staging folder behind; nothing partial ever sits under the folder's name.
#pragma once

#include <filesystem>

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
