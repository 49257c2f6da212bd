// The three kinds of failure every layer may raise; the bottom layer owns them so that no layer has to
// include a higher one to report a problem. The CLI maps them to exit codes (README "Exit codes").
#pragma once

#include <stdexcept>
#include <string>

namespace lgsim {

/// Bad input (a malformed file, an unknown key, a value out of range, an impossible scenario): the CLI
/// prints what() on one line, which names the file, the line and the key, and exits with code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Numerical trouble during a run (NaN, integrator failure, a broken invariant): exit code 1.
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& message) : std::runtime_error(message) {}
};

/// A parameter out of its range in a parameter struct's validate(). Carries the field's stem (its name
/// without the unit: "pressure_max" for pressure_max_Pa) and its unit ("Pa") separately: a file loader finds
/// the key with the same stem (`pressure_max_MPa`) and can restate the range in that key's unit.
class FieldRangeError : public std::invalid_argument {
 public:
  /// `reason`, if given, says why the range is what it is (the physics a value outside it would break); it is
  /// appended to every message.
  FieldRangeError(std::string stem, std::string unit, double value, double lo, double hi, bool lo_open, bool hi_open,
                  std::string reason = "");
  [[nodiscard]] const std::string& stem() const { return stem_; }
  [[nodiscard]] const std::string& unit() const { return unit_; }
  /// The field's name: stem, or stem_unit.
  [[nodiscard]] std::string field() const { return unit_.empty() ? stem_ : stem_ + "_" + unit_; }
  [[nodiscard]] double value() const { return value_; }
  /// "value is out of range [lo, hi)" with every number divided by `scale` (1 for the field's own unit).
  [[nodiscard]] std::string describe(double scale, const std::string& name) const;

 private:
  std::string stem_, unit_;
  double value_, lo_, hi_;
  bool lo_open_, hi_open_;
  std::string reason_;
};

}  // namespace lgsim
