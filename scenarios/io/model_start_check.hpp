// The load-time check that the scenario's model has a state to start from (LandingModel::checkStart): the one step
// of loading a scenario file that runs a model (the multibody trim), kept apart so that the input parsers can be
// built and fuzzed without Simbody (tests/fuzz/CMakeLists.txt links tests/fuzz/no_model_start_check.cpp instead).
#pragma once

#include "scenarios/scenario.hpp"

namespace lgsim {

/// Throws InputError (with the model's message) when `sc`'s model cannot start `sc.setup`.
void checkModelStart(const Scenario& sc);

}  // namespace lgsim
