#include "scenarios/io/strict_yaml.hpp"

#include "gear_dynamics/param_check.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lgsim {

YamlMap::YamlMap(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) throw error("", "expected a mapping of keys to values");
  // yaml-cpp keeps both entries of a repeated key; reading would silently take the first.
  if (node_ && node_.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!seen.insert(k).second) {
        std::ostringstream s;
        s << source_->file << ":" << (kv.first.Mark().line + 1) << ": key '" << keyPath(k) << "': duplicate key";
        throw InputError(s.str());
      }
    }
  }
}

std::string YamlMap::keyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

YAML::Node YamlMap::get(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return kv.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

bool YamlMap::has(const std::string& key) const {
  const YAML::Node n = get(key);
  // A key written with no value (`key:` or `key: ~`, or `--set key=`) is a mistake, not a request for the
  // default: the default is what an absent key gets.
  if (n.IsDefined() && n.IsNull()) throw error(key, "has an empty value (remove the key to take its default)");
  return n.IsDefined();
}

std::string YamlMap::location(const std::string& key) const {
  const std::string kp = keyPath(key);
  for (const auto& p : source_->overridden_paths) {
    if (kp == p || kp.rfind(p + ".", 0) == 0 || kp.rfind(p + "[", 0) == 0) return source_->file + " (--set " + source_->set_prefix + p + ")";
  }
  int line = -1;
  if (node_ && node_.IsMap() && !key.empty()) {
    for (const auto& kv : node_) {
      if (kv.first.Scalar() == key) line = kv.first.Mark().line;
    }
  }
  if (line < 0 && node_) line = node_.Mark().line;
  if (line < 0) {
    // A node that an override created (no line in the file): name the override below it.
    for (const auto& p : source_->overridden_paths) {
      if (p.rfind(kp + ".", 0) == 0 || p.rfind(kp + "[", 0) == 0) return source_->file + " (--set " + source_->set_prefix + p + ")";
    }
  }
  std::ostringstream s;
  s << source_->file;
  if (line >= 0) s << ":" << (line + 1);
  return s.str();
}

InputError YamlMap::error(const std::string& key, const std::string& message) const {
  const std::string kp = keyPath(key);
  return InputError(location(key) + ": " + (kp.empty() ? std::string() : "key '" + kp + "': ") + message);
}

InputError YamlMap::errorFromField(const FieldRangeError& e) const {
  // The key the field came from: the field's stem alone, or followed by '_' and the key's unit.
  if (node_ && node_.IsMap()) {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (k == e.stem() || k.rfind(e.stem() + "_", 0) == 0) {
        const auto scale = to_si_.find(k);
        return error(k, e.describe(scale == to_si_.end() ? 1.0 : scale->second, k));
      }
    }
  }
  return error("", e.what());
}

void YamlMap::accept(const std::string& key) { read_.insert(key); }

YAML::Node YamlMap::raw(const std::string& key) {
  read_.insert(key);
  return get(key);
}

namespace {
double scalarToDouble(const YamlMap& m, const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) throw m.error(key, "expected a number");
  try {
    std::size_t used = 0;
    const std::string s = n.Scalar();
    const double v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw m.error(key, "expected a number, got '" + n.Scalar() + "'");
  }
}
}  // namespace

double YamlMap::number(const std::string& key, double lo, double hi) {
  read_.insert(key);
  if (!has(key)) throw error(key, "is required");
  const double v = scalarToDouble(*this, key, get(key));
  try {
    requireInRange(key, "", v, lo, hi);
  } catch (const FieldRangeError& e) {
    throw error(key, e.what());
  }
  return v;
}

double YamlMap::number(const std::string& key, double fallback, double lo, double hi) {
  read_.insert(key);
  if (!has(key)) return fallback;
  return number(key, lo, hi);
}

std::optional<double> YamlMap::optionalNumber(const std::string& key, double lo, double hi) {
  read_.insert(key);
  if (!has(key)) return std::nullopt;
  return number(key, lo, hi);
}

double YamlMap::quantity(const std::string& key, double to_si) {
  const double v = number(key, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  to_si_[key] = to_si;
  return v * to_si;
}

double YamlMap::quantity(const std::string& key, double fallback_si, double to_si) {
  read_.insert(key);
  if (!has(key)) return fallback_si;
  return quantity(key, to_si);
}

int YamlMap::integer(const std::string& key, int fallback, int lo, int hi) {
  read_.insert(key);
  if (!has(key)) return fallback;
  const double v = number(key, lo, hi);
  if (v != std::floor(v)) throw error(key, "expected a whole number");
  return static_cast<int>(v);
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  read_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = get(key);
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  throw error(key, "expected true or false");
}

std::string YamlMap::string(const std::string& key) {
  read_.insert(key);
  if (!has(key)) throw error(key, "is required");
  const YAML::Node n = get(key);
  if (!n.IsScalar()) throw error(key, "expected a string");
  return n.Scalar();
}

std::string YamlMap::string(const std::string& key, const std::string& fallback) {
  read_.insert(key);
  if (!has(key)) return fallback;
  return string(key);
}

std::string YamlMap::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) {
  const std::string s = string(key, fallback);
  for (const auto& c : choices) {
    if (c == s) return s;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
  throw error(key, "'" + s + "' is not one of " + list);
}

YamlMap YamlMap::map(const std::string& key, bool optional) {
  read_.insert(key);
  if (!has(key)) {
    if (!optional) throw error(key, "is required");
    return YamlMap(YAML::Node(YAML::NodeType::Map), source_, keyPath(key));
  }
  const YAML::Node n = get(key);
  if (!n.IsMap()) throw error(key, "expected a mapping of keys to values");
  return YamlMap(n, source_, keyPath(key));
}

std::vector<YamlMap> YamlMap::listOfMaps(const std::string& key) {
  read_.insert(key);
  if (!has(key)) throw error(key, "is required");
  const YAML::Node n = get(key);
  if (!n.IsSequence()) throw error(key, "expected a list");
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = keyPath(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw YamlMap(YAML::Node(YAML::NodeType::Map), source_, p).error("", "expected a mapping");
    out.emplace_back(n[i], source_, p);
  }
  return out;
}

void YamlMap::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!read_.count(k)) throw error(k, "unknown key");
  }
}

YAML::Node loadYamlFile(const std::string& file) {
  std::error_code status;  // a path the system refuses (too long, say) is reported by the open below, not thrown
  if (std::filesystem::exists(file, status) && !std::filesystem::is_regular_file(file, status))
    throw InputError(file + ": not a file");
  std::ifstream raw(file, std::ios::binary);
  if (!raw) throw InputError(file + ": cannot open file");
  std::ostringstream bytes;
  bytes << raw.rdbuf();
  const std::string text = bytes.str();
  // A NUL byte means a binary file, not YAML (and yaml-cpp 0.7 can loop forever on one: found by fuzzing).
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
    throw InputError(file + ":" + std::to_string(line) + ": a NUL byte: this is not a text (YAML) file");
  }
  // A second document ('---' or '...' after content): the file holds one. Found by scanning lines, because
  // yaml-cpp 0.7's LoadAll can loop forever on some malformed inputs (found by fuzzing); Load reads the first.
  {
    std::istringstream lines(text);
    bool content = false;
    int n = 0;
    for (std::string line; std::getline(lines, line);) {
      ++n;
      const bool marker = (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                          (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
      if (marker && content) {
        throw InputError(file + ":" + std::to_string(n) + ": a second YAML document ('" + line.substr(0, 3) +
                         "'): a file holds one");
      }
      const auto first = line.find_first_not_of(" \t\r");
      if (!marker && first != std::string::npos && line[first] != '#' && line[first] != '%') content = true;
    }
  }
  std::istringstream in(text);
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    std::ostringstream s;
    s << file << ":" << (e.mark.line + 1) << ": malformed YAML: " << e.msg;
    throw InputError(s.str());
  }
  if (!root.IsMap()) throw InputError(file + ":1: expected a mapping of keys to values at the top level");
  return root;
}

namespace {
struct PathPart {
  std::string key;
  int index = -1;  // >= 0: a list index after the key
};

std::vector<PathPart> parsePath(const std::string& path, const std::string& assignment) {
  std::vector<PathPart> parts;
  std::size_t i = 0;
  auto bad = [&]() { return InputError("--set " + assignment + ": malformed key path (use a.b[0].c=value or a.b.0.c=value)"); };
  while (i < path.size()) {
    PathPart part;
    while (i < path.size() && path[i] != '.' && path[i] != '[') part.key += path[i++];
    if (part.key.empty()) throw bad();
    parts.push_back(part);
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad();
      const std::string idx = path.substr(i + 1, close - i - 1);
      if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos) throw bad();
      if (idx.size() > 6) throw InputError("--set " + assignment + ": index [" + idx + "] is past the end of the list");
      parts.push_back(PathPart{"", std::stoi(idx)});
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.') throw bad();
      ++i;
      if (i == path.size()) throw bad();
    }
  }
  return parts;
}
}  // namespace

std::string applyOverride(YAML::Node& root, const std::string& assignment, const std::string& shown_prefix) {
  const std::string shown = shown_prefix + assignment;  // as the user wrote it
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set " + shown + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + shown + ": malformed value: " + e.msg);
  }
  auto parts = parsePath(path, shown);
  // Walk with node copies: yaml-cpp nodes are handles, so assigning through them edits the tree.
  YAML::Node cur = root;
  // The key path walked so far, as the user wrote it, for the messages.
  std::string above = shown_prefix.empty() ? std::string() : shown_prefix.substr(0, shown_prefix.size() - 1);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    PathPart& p = parts[k];
    // `segments.0.from_m` addresses a list element as `segments[0].from_m` does.
    if (p.index < 0 && cur.IsSequence()) {
      if (p.key.empty() || p.key.find_first_not_of("0123456789") != std::string::npos)
        throw InputError("--set " + shown + ": '" + above + "' is a list: address its elements as " + above +
                         "[0]." + p.key + " (or " + above + ".0." + p.key + ")");
      if (p.key.size() > 6) throw InputError("--set " + shown + ": index [" + p.key + "] is past the end of the list");
      p.index = std::stoi(p.key);
      p.key.clear();
    }
    const bool last = (k + 1 == parts.size());
    if (p.index >= 0) {
      if (!cur.IsSequence()) {
        throw InputError("--set " + shown + ": '" + above + "' is not a list, so it has no element [" +
                         std::to_string(p.index) + "]");
      }
      if (p.index > static_cast<int>(cur.size()))
        throw InputError("--set " + shown + ": index [" + std::to_string(p.index) + "] is past the end of the list '" +
                         above + "' (" + std::to_string(cur.size()) + " elements; [" + std::to_string(cur.size()) +
                         "] appends one)");
      if (p.index == static_cast<int>(cur.size())) cur.push_back(YAML::Node(YAML::NodeType::Map));
      // Appended piece by piece: g++ 12 falsely flags `"[" + std::string&&` with -Wrestrict (GCC PR 105329).
      above += '[';
      above += std::to_string(p.index);
      above += ']';
      if (last) {
        cur[p.index] = value;
      } else {
        cur.reset(cur[p.index]);
      }
    } else {
      if (cur.IsDefined() && !cur.IsNull() && !cur.IsMap()) {
        const std::string was = cur.IsScalar() ? " (" + cur.Scalar() + ")" : "";
        throw InputError("--set " + shown + ": '" + above + "' holds a value" + was +
                         ", not a mapping of keys, so it has no key '" + p.key + "'");
      }
      above += (above.empty() ? "" : ".") + p.key;
      if (last) {
        cur[p.key] = value;
      } else {
        YAML::Node next = cur[p.key];
        if (!next.IsDefined() || next.IsNull()) {
          const PathPart& below = parts[k + 1];
          const bool list_next = below.index >= 0 || below.key.find_first_not_of("0123456789") == std::string::npos;
          cur[p.key] = YAML::Node(list_next ? YAML::NodeType::Sequence : YAML::NodeType::Map);
          next = cur[p.key];
        }
        cur.reset(next);
      }
    }
  }
  std::string normal;
  for (const auto& p : parts) {  // piece by piece, as `above` above
    if (p.index >= 0) {
      normal += '[';
      normal += std::to_string(p.index);
      normal += ']';
    } else {
      if (!normal.empty()) normal += '.';
      normal += p.key;
    }
  }
  return normal;
}

}  // namespace lgsim
