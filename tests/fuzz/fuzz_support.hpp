// Shared by the libFuzzer targets: a private copy of the repository's data (the reference aircraft and the ADRC
// gains) in a temporary folder laid out like the repository, so that fuzzed scenario files that name
// ../models/aircraft/fighter_chute.yaml find it, and a file to write each input into.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace lgsim::fuzz {

/// A folder <tmp>/lgsim_fuzz_<pid>/ with models/aircraft/fighter_chute.yaml and controller/gains/adrc_default.yaml
/// copied from the repository, and an empty scenarios/.
inline const std::filesystem::path& sandbox() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("lgsim_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d / "models/aircraft");
    fs::create_directories(d / "controller/gains");
    fs::create_directories(d / "scenarios");
    const fs::path src(LGSIM_SOURCE_DIR);
    fs::copy_file(src / "models/aircraft/fighter_chute.yaml", d / "models/aircraft/fighter_chute.yaml",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(src / "controller/gains/adrc_default.yaml", d / "controller/gains/adrc_default.yaml",
                  fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

/// Writes the input to `relative` inside the sandbox and returns its path.
inline std::string writeInput(const std::string& relative, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = sandbox() / relative;
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace lgsim::fuzz
