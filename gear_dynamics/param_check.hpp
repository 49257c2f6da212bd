// Range checks for parameter structs. The one naming rule: a field is named stem_unit (mass_kg,
// pressure_max_Pa) or just stem when it has no unit (B, slip_ref); validate() passes stem and unit apart, so
// an error names the field's stem and a YAML loader finds the key with the same stem without a table of units.
#pragma once

#include <string>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

/// Throws FieldRangeError unless lo <= value <= hi (strict at a bound when it is open) and value is finite.
/// `reason`: why the range is what it is, for a bound with a physical reason (it ends the message).
void requireInRange(const std::string& stem, const std::string& unit, double value, double lo, double hi,
                    bool lo_open = false, bool hi_open = false, const std::string& reason = "");

}  // namespace lgsim
