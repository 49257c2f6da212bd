// Range checks for parameter structs: each validate() names the field it rejects.
#pragma once

#include <stdexcept>
#include <string>

namespace lgsim {

/// A value out of its range in a parameter struct's validate(). `field` is the field's name without
/// its unit suffix ("pressure_max" for pressure_max_Pa), so a file loader can find the key it came from
/// (`pressure_max_MPa`) and report its line.
class FieldRangeError : public std::invalid_argument {
 public:
  FieldRangeError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Throws FieldRangeError unless lo <= value <= hi (strict at a bound when it is open).
/// `field` is the field's name with its unit (e.g. "mass_kg"), shown in the message.
void requireInRange(const std::string& field, double value, double lo, double hi, bool lo_open = false,
                    bool hi_open = false);

}  // namespace lgsim
