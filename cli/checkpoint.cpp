#include "cli/checkpoint.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "gear_dynamics/errors.hpp"
#include "scenarios/run/run_output.hpp"

namespace lgsim::cli {

namespace fs = std::filesystem;

CheckpointFolder::CheckpointFolder(const fs::path& out_dir) {
  fs::path dir = out_dir;
  if (!dir.has_filename()) dir = dir.parent_path();
  path_ = dir.parent_path() / (dir.filename().string() + ".partial");
}

bool CheckpointFolder::exists() const {
  std::error_code ec;
  return fs::is_regular_file(path_ / kMainFile, ec);
}

void CheckpointFolder::write(const std::string& name, const std::string& text) const {
  std::error_code ec;
  fs::create_directories(path_, ec);
  if (ec) throw std::runtime_error(path_.string() + ": cannot create the checkpoint folder (" + ec.message() + ")");
  writeFileAtomically(path_ / name, text);
}

nlohmann::json CheckpointFolder::read(const std::string& name) const {
  const fs::path file = path_ / name;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": no checkpoint here (was the run interrupted with this --out?)");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object()) throw std::runtime_error("not an object");
    return j;
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not an lgsim checkpoint (" + e.what() + ")");
  }
}

void CheckpointFolder::remove() const {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void requireSameOptions(const nlohmann::json& recorded, const nlohmann::json& current, const std::string& checkpoint) {
  for (auto it = current.begin(); it != current.end(); ++it) {
    const auto r = recorded.find(it.key());
    if (r == recorded.end() || *r != it.value()) {
      throw InputError("--resume: " + checkpoint + " was made with " + it.key() + " = " +
                       (r == recorded.end() ? std::string("(nothing)") : r->dump()) + ", this command has " +
                       it.value().dump() + "; give the interrupted run's options (or delete the checkpoint folder to start afresh)");
    }
  }
  for (auto it = recorded.begin(); it != recorded.end(); ++it) {
    if (!current.contains(it.key()))
      throw InputError("--resume: " + checkpoint + " records " + it.key() + ", which this command does not have");
  }
}

std::string fileFingerprint(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open file");
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize k = 0; k < in.gcount(); ++k) {
      h ^= static_cast<unsigned char>(buf[k]);
      h *= 1099511628211ull;  // FNV prime
    }
  }
  std::ostringstream s;
  s << std::hex << h;
  return s.str();
}

nlohmann::json inputFilesRecord(const std::vector<std::string>& files) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& f : files) out.push_back({{"path", f}, {"fingerprint", fileFingerprint(f)}});
  return out;
}

void requireRecordedInputFiles(const nlohmann::json& saved, const std::string& checkpoint) {
  if (!saved.contains("input_files"))
    throw InputError("--resume: " + checkpoint + " predates the fingerprints of the files a scenario reads (its "
                     "aircraft file, gains files): whether they have changed since cannot be told, so it is not "
                     "resumed; delete the checkpoint folder to start afresh");
}

void requireSameInputFiles(const nlohmann::json& saved, const nlohmann::json& current, const std::string& checkpoint) {
  requireRecordedInputFiles(saved, checkpoint);
  const nlohmann::json& recorded = saved.at("input_files");
  const auto find = [](const nlohmann::json& list, const std::string& path) -> const nlohmann::json* {
    for (const auto& f : list)
      if (f.at("path").get<std::string>() == path) return &f;
    return nullptr;
  };
  try {
    for (const auto& f : current) {
      const std::string path = f.at("path").get<std::string>();
      const nlohmann::json* r = find(recorded, path);
      if (r == nullptr)
        throw InputError("--resume: this command reads " + path + ", which the run of " + checkpoint +
                         " did not; give the interrupted run's options and files (or delete the checkpoint folder to "
                         "start afresh)");
      if (r->at("fingerprint") != f.at("fingerprint"))
        throw InputError("--resume: " + path + " has been edited since " + checkpoint +
                         " was made (its run read it); restore it (or delete the checkpoint folder to start afresh)");
    }
    for (const auto& r : recorded) {
      const std::string path = r.at("path").get<std::string>();
      if (find(current, path) == nullptr)
        throw InputError("--resume: the run of " + checkpoint + " read " + path +
                         ", which this command does not; give the interrupted run's options and files (or delete the "
                         "checkpoint folder to start afresh)");
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(checkpoint + ": not an lgsim checkpoint (input_files: " + e.what() + ")");
  }
}

std::string shellCommandLine(int argc, const char* const* argv) {
  std::string out;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    bool plain = !a.empty();
    for (char c : a) {
      const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      std::string("._/=:,+-").find(c) != std::string::npos;
      plain = plain && ok;
    }
    if (!out.empty()) out += ' ';
    if (plain) {
      out += a;
    } else {
      out += '\'';
      for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out += '\'';
    }
  }
  return out;
}

}  // namespace lgsim::cli
