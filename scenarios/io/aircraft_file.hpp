// Reading an aircraft file (models/aircraft/*.yaml) into AircraftParams, strictly: every key known, every
// value checked by the parameter struct it lands in, every error naming the file, the line and the key.
#pragma once

#include <string>

#include "models/aircraft.hpp"

namespace lgsim {

/// Loads an aircraft file. Throws InputError naming file, line and key.
[[nodiscard]] AircraftParams loadAircraftFile(const std::string& file);

/// The repository's reference aircraft, models/aircraft/fighter_chute.yaml (spec section 1).
[[nodiscard]] AircraftParams referenceAircraft();

}  // namespace lgsim
