// Reading a scenario's `controller:` section into a ControllerConfig: the shared keys (type, sample_time_s,
// slip_ref) and the type's own keys (README "Writing a scenario", controller keys by type). ADRC sections may
// name a gains file, read first and overridden by the section's own keys.
#pragma once

#include <string>
#include <vector>

#include "controller/controller_config.hpp"
#include "scenarios/io/strict_yaml.hpp"

namespace lgsim {

/// Reads and checks the section; `valve` is the aircraft's nominal valve (the range of constant_pressure). The
/// path of each file it reads (a gains file, as resolved) is appended to `files_read`.
/// Throws InputError naming the file, line and key.
[[nodiscard]] ControllerConfig readControllerSection(YamlMap section, const BrakeActuatorParams& valve,
                                                     std::vector<std::string>& files_read);

}  // namespace lgsim
