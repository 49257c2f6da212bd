// Strict reading of YAML input files: every key is known, every value is checked, and every error
// names the file, the line and the key (README: "Bad input"). Used for aircraft and scenario files.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

/// Where a node came from: a file, plus the key paths that `--set` overrode (they have no line).
struct YamlSource {
  std::string file;
  std::set<std::string> overridden_paths;
  std::string set_prefix;  ///< what the user wrote before an overridden path ("aircraft." for the aircraft file)
};

/// A strict view of one YAML mapping. Reading a key marks it as known; finish() rejects the rest.
class YamlMap {
 public:
  YamlMap(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] double number(const std::string& key, double lo, double hi);  // required
  [[nodiscard]] double number(const std::string& key, double fallback, double lo, double hi);
  [[nodiscard]] std::optional<double> optionalNumber(const std::string& key, double lo, double hi);
  /// A physical quantity whose key is in another unit than its SI field (`pressure_max_MPa` for
  /// pressure_max_Pa): the number times `to_si`. Only finiteness is checked here: the parameter struct's
  /// validate() checks the range, and errorFromField() restates it in the key's unit.
  [[nodiscard]] double quantity(const std::string& key, double to_si);  // required
  [[nodiscard]] double quantity(const std::string& key, double fallback_si, double to_si);
  [[nodiscard]] int integer(const std::string& key, int fallback, int lo, int hi);
  [[nodiscard]] bool boolean(const std::string& key, bool fallback);
  [[nodiscard]] std::string string(const std::string& key);  // required
  [[nodiscard]] std::string string(const std::string& key, const std::string& fallback);
  /// A string from a fixed set of choices.
  [[nodiscard]] std::string choice(const std::string& key, const std::string& fallback,
                                   const std::vector<std::string>& choices);
  /// A nested mapping (required unless `optional`, then an empty map when absent).
  [[nodiscard]] YamlMap map(const std::string& key, bool optional = false);
  /// A list of mappings.
  [[nodiscard]] std::vector<YamlMap> listOfMaps(const std::string& key);
  /// The raw node of a key (marked as known), for callers that parse it themselves.
  [[nodiscard]] YAML::Node raw(const std::string& key);
  /// Marks a key as known without reading it (it is read elsewhere).
  void accept(const std::string& key);
  /// The keys read or accepted so far (present in the mapping or not).
  [[nodiscard]] const std::set<std::string>& knownKeys() const { return read_; }

  /// Throws InputError for the first key that was never read.
  void finish() const;

  /// An InputError located at `key` of this map (or at the map itself if key is empty).
  [[nodiscard]] InputError error(const std::string& key, const std::string& message) const;
  /// A FieldRangeError from a struct's validate() located at the key with the field's stem (the key is the stem,
  /// or the stem and a unit), its range stated in that key's unit.
  [[nodiscard]] InputError errorFromField(const FieldRangeError& e) const;
  /// Runs p.validate() and turns a FieldRangeError into errorFromField().
  template <class Params>
  void validate(const Params& p) const {
    try {
      p.validate();
    } catch (const FieldRangeError& e) {
      throw errorFromField(e);
    }
  }

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& file() const { return source_->file; }
  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] const std::shared_ptr<const YamlSource>& source() const { return source_; }

 private:
  [[nodiscard]] std::string keyPath(const std::string& key) const;
  [[nodiscard]] YAML::Node get(const std::string& key) const;
  [[nodiscard]] std::string location(const std::string& key) const;

  YAML::Node node_;
  std::shared_ptr<const YamlSource> source_;
  std::string path_;
  mutable std::set<std::string> read_;
  std::map<std::string, double> to_si_;  // key -> factor to the field's SI unit, for quantity() keys
};

/// Loads a YAML file. Throws InputError naming the file (and line) when it is missing or malformed,
/// or when its top level is not a mapping.
[[nodiscard]] YAML::Node loadYamlFile(const std::string& file);

/// Applies one `--set key.path=value` override, e.g. `runway.segments[0].condition=wet` or
/// `controller.pressure_MPa=4`. The value is parsed as YAML (so `{from_m: 0, condition: ice}` works).
/// A list element is `key[0]` or `key.0`. Returns the normalised key path. Throws InputError for a malformed
/// assignment or a bad index. `shown_prefix` is what the user wrote before `assignment` ("aircraft." for an
/// aircraft-file key set through the scenario), for the messages.
std::string applyOverride(YAML::Node& root, const std::string& assignment, const std::string& shown_prefix = "");

}  // namespace lgsim
