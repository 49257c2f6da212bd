// libFuzzer target: `--set key.path=value` on a valid scenario. The input is one or more assignments, one per
// line; each is applied as a --set override and the scenario is loaded (InputError only).
#include <sstream>
#include <vector>

#include "scenarios/io/scenario_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string scenario = [] {
    const std::string text =
        "name: fuzz\naircraft: ../models/aircraft/fighter_chute.yaml\nmodel: reduced\ninitial: {speed_mps: 72}\n"
        "runway:\n  segments:\n    - {from_m: 0, condition: dry}\n    - {from_m: 300, condition: wet}\n"
        "controller: {type: adrc, sample_time_s: 0.001}\nend: {speed_mps: 7, time_max_s: 120}\n";
    return lgsim::fuzz::writeInput("scenarios/base.yaml", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  }();
  std::vector<std::string> overrides;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line) && overrides.size() < 8;) overrides.push_back(line);
  try {
    (void)lgsim::loadScenarioFile(scenario, overrides);
  } catch (const lgsim::InputError&) {
  }
  return 0;
}
