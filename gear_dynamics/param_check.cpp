#include "gear_dynamics/param_check.hpp"

#include <cmath>
#include <sstream>

namespace lgsim {

namespace {
std::string rangeMessage(const std::string& name, double value, double lo, double hi, bool lo_open, bool hi_open,
                         const std::string& reason) {
  std::ostringstream msg;
  msg << name << " = " << value << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi
      << (hi_open ? ")" : "]");
  if (!reason.empty()) msg << ": " << reason;
  return msg.str();
}
std::string joined(const std::string& stem, const std::string& unit) { return unit.empty() ? stem : stem + "_" + unit; }
}  // namespace

FieldRangeError::FieldRangeError(std::string stem, std::string unit, double value, double lo, double hi, bool lo_open,
                                 bool hi_open, std::string reason)
    : std::invalid_argument(rangeMessage(joined(stem, unit), value, lo, hi, lo_open, hi_open, reason)),
      stem_(std::move(stem)), unit_(std::move(unit)), value_(value), lo_(lo), hi_(hi), lo_open_(lo_open),
      hi_open_(hi_open), reason_(std::move(reason)) {}

std::string FieldRangeError::describe(double scale, const std::string& name) const {
  return rangeMessage(name, value_ / scale, lo_ / scale, hi_ / scale, lo_open_, hi_open_, reason_);
}

void requireInRange(const std::string& stem, const std::string& unit, double value, double lo, double hi, bool lo_open,
                    bool hi_open, const std::string& reason) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && (hi_open ? value < hi : value <= hi);
  if (!ok) throw FieldRangeError(stem, unit, value, lo, hi, lo_open, hi_open, reason);
}

}  // namespace lgsim
