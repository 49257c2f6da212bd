// The tolerances file of `lgsim validate` (scenarios/validation/tolerances.yaml; README "Validating the multibody
// model"): one section per comparison (ValidationComparison::key), each with its tolerance and the physical reason
// that allows it. Read strictly like every input file: a missing or unknown key, or a value out of range, is an
// InputError naming the file, the line and the key.
#pragma once

#include <string>

#include "scenarios/run/validation.hpp"

namespace lgsim {

/// Section KEY: `relative_tolerance` (a fraction, in [0, 10]) for a relative comparison, `tolerance_<unit>` (or
/// `tolerance` for a quantity without unit, in [0, 1e6]) for an absolute one; `reason` (required, not empty).
[[nodiscard]] ValidationTolerances loadValidationTolerances(const std::string& file);

/// The shipped file (LGSIM_SOURCE_DIR/scenarios/validation/tolerances.yaml).
[[nodiscard]] std::string shippedValidationTolerancesFile();

}  // namespace lgsim
