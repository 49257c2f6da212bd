// Reading an aircraft file (models/aircraft/*.yaml) into AircraftParams, strictly: every key known, every
// value checked by the parameter struct it lands in, every error naming the file, the line and the key.
#pragma once

#include <string>
#include <vector>

#include "models/aircraft.hpp"

namespace lgsim {

/// Loads an aircraft file. Throws InputError naming file, line and key.
[[nodiscard]] AircraftParams loadAircraftFile(const std::string& file);

/// Loads an aircraft file with overrides (key.path=value, the aircraft file's own paths: `gear.main.tire.damping_Nspm=9000`)
/// applied before it is checked, so that an overridden value is validated like one written in the file; an error at
/// an overridden key names the file and `--set <shown_prefix><path>` ("aircraft." when the scenario passes them on).
[[nodiscard]] AircraftParams loadAircraftFile(const std::string& file, const std::vector<std::string>& overrides,
                                              const std::string& shown_prefix);

/// Every top-level key of an aircraft file, in the order loadAircraftFile reads them (which checks that it reads no
/// other): for the scenario reader's hint when one of them is written at a scenario's top level.
[[nodiscard]] const std::vector<std::string>& aircraftFileTopLevelKeys();

/// The repository's reference aircraft, models/aircraft/fighter_chute.yaml (spec section 1).
[[nodiscard]] AircraftParams referenceAircraft();

}  // namespace lgsim
