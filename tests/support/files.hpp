// Files for the tests whose subject is input and output (the loaders, the CLI): a temporary folder removed at
// the end of the test, scenario-file text on the reference aircraft, and running the lgsim executable.
// Physics tests build their set-ups in code (setups.hpp) and need none of this.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace lgsim::test {

/// A fresh folder under the system's temporary folder, named after the running test and the process,
/// removed when it goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "lgsim") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = tag + "_" + std::to_string(::getpid());
    if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised test names
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// Writes `text` to `name` in the folder; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream f(p);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + p.string());
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The reference aircraft file (data, not a scenario), by absolute path.
inline std::string referenceAircraftFile() {
  return std::string(LGSIM_SOURCE_DIR) + "/models/aircraft/fighter_chute.yaml";
}

/// The text of a scenario file named `name` on the reference aircraft, from 72 m/s on the ground, followed by
/// `sections` (at least `runway:`; every other section keeps the loader's defaults unless given).
inline std::string scenarioYaml(const std::string& name, const std::string& sections) {
  return "name: " + name + "\naircraft: " + referenceAircraftFile() + "\ninitial: {speed_mps: 72}\n" + sections;
}

struct CliOutcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// Runs `lgsim ARGS` as a user would and collects what it prints.
inline CliOutcome runLgsim(const std::string& args) {
  const std::string cmd = std::string(LGSIM_EXE) + " " + args + " 2>&1";
  CliOutcome o;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + cmd);
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) o.output += buf.data();
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace lgsim::test
