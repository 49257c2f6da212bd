// Reading a scenario file (scenarios/*.yaml) with its `--set` overrides into a Scenario, strictly: every key
// known, every value checked, every error one line naming the file, the line and the key (exit code 2).
#pragma once

#include <string>
#include <vector>

#include "gear_dynamics/errors.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

/// Loads a scenario file and applies `--set` overrides (key.path=value) before checking it.
/// Throws InputError naming the file, line and key.
[[nodiscard]] Scenario loadScenarioFile(const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace lgsim
