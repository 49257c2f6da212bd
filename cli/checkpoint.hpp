// The checkpoint of an interrupted `lgsim tune` or `lgsim sweep` (issue 13 item 6, README "Reliability"). It lives
// in DIR.partial beside the output folder DIR, so that nothing under DIR's own name looks like a result before the
// command has finished; the command removes it once DIR holds the complete outputs. Every file in it is written
// atomically (a temporary file, then a rename), so a checkpoint is always a whole one, even after a kill -9.
//
// `--resume DIR` reads it back. It records the options that decide the result (not --threads, which never changes
// it) and a fingerprint of each input file: the files named on the command line, and every file the scenario
// loader read for them (Scenario::input_files: aircraft files, gains files, wherever they were named). A command
// whose options or files differ is refused (InputError, exit 2), naming the first difference, since continuing it
// would give neither run's result.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lgsim::cli {

class CheckpointFolder {
 public:
  /// The checkpoint folder of output folder `out_dir`: out_dir + ".partial".
  explicit CheckpointFolder(const std::filesystem::path& out_dir);

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// Whether a checkpoint (its main file) is there.
  [[nodiscard]] bool exists() const;
  /// Writes `name` in the folder (created if needed) atomically.
  void write(const std::string& name, const std::string& text) const;
  /// The JSON of `name`; InputError (exit 2) when it is missing or not lgsim's.
  [[nodiscard]] nlohmann::json read(const std::string& name) const;
  /// Removes the folder (after the outputs have been committed).
  void remove() const;

  /// The main file: {"command": ..., "options": {...}, ...}.
  static constexpr const char* kMainFile = "checkpoint.json";

 private:
  std::filesystem::path path_;
};

/// InputError unless `recorded` (a checkpoint's options) equals `current`, key by key; the message names the first
/// key that differs and both values.
void requireSameOptions(const nlohmann::json& recorded, const nlohmann::json& current, const std::string& checkpoint);

/// The checkpoint's record of the files a command's scenarios read: [{"path", "fingerprint"}, ...] in the order of
/// `files` (absolute paths, as Scenario::input_files holds them). InputError when one cannot be read.
[[nodiscard]] nlohmann::json inputFilesRecord(const std::vector<std::string>& files);

/// InputError unless checkpoint file `checkpoint`'s main JSON `saved` records the same input files as `current`
/// (inputFilesRecord), naming the first file that was edited, or that only one of the two runs read. A checkpoint
/// without the record (written before lgsim fingerprinted these files) is refused too: whether its aircraft or
/// gains files have changed since cannot be told, and resuming on an edited one would give neither run's result.
/// Called before requireSameOptions, so that such a checkpoint gets this message rather than an option's.
void requireRecordedInputFiles(const nlohmann::json& saved, const std::string& checkpoint);
/// The comparison itself (after requireSameOptions: an option that names another file is reported as the option).
void requireSameInputFiles(const nlohmann::json& saved, const nlohmann::json& current, const std::string& checkpoint);

/// FNV-1a (64 bit) of a file's bytes, in hex: enough to tell an edited input from the one a checkpoint was made with.
/// InputError when the file cannot be read.
[[nodiscard]] std::string fileFingerprint(const std::filesystem::path& file);

/// The command line `argv` as one string (for the "to continue, run ..." line), each argument quoted for a POSIX
/// shell when it holds anything but [A-Za-z0-9._/=:,+-].
[[nodiscard]] std::string shellCommandLine(int argc, const char* const* argv);

}  // namespace lgsim::cli
