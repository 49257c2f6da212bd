// The `--vary KEY=DIST` argument of `lgsim sweep` (scenarios/run/sweep.hpp). DIST is one of
//   uniform(a,b)      uniform on [a, b]
//   normal(mean,sd)   normal
//   loguniform(a,b)   log-uniform on [a, b], 0 < a <= b
//   [v1,v2,...]       one of the values (YAML, as for --set), each equally likely
#pragma once

#include <string>

#include "scenarios/run/sweep.hpp"

namespace lgsim {

/// Parses one --vary argument. Throws InputError naming the argument when it is malformed. Whether KEY is a
/// scenario key is checked by loading the scenario with it (lgsim sweep does it before anything runs).
[[nodiscard]] SweepVariable parseSweepVariable(const std::string& text);

}  // namespace lgsim
