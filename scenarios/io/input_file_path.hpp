// How lgsim names a file so that two names of it compare equal: absolute (a checkpoint is resumed from another
// working folder too) and lexically normal (`a/../b.yaml` is `b.yaml`). Scenario::input_files holds the files a
// scenario read so, each once; the checkpoints of `lgsim tune` and `lgsim sweep` record them so, and compare
// --out with --resume so.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace lgsim {

/// `path` made absolute from the working folder, then lexically normal. Symbolic links are not followed: the file
/// need not exist yet, and a link keeps the name it was given.
[[nodiscard]] inline std::filesystem::path absoluteNormalPath(const std::filesystem::path& path) {
  return std::filesystem::absolute(path).lexically_normal();
}

/// Appends `file`, named by absoluteNormalPath, to `files` unless it is there already, so that the list holds each
/// file once in the order first read.
inline void addInputFile(std::vector<std::string>& files, const std::filesystem::path& file) {
  const std::string name = absoluteNormalPath(file).string();
  if (std::find(files.begin(), files.end(), name) == files.end()) files.push_back(name);
}

}  // namespace lgsim
