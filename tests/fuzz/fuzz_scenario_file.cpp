// libFuzzer target: the scenario loader on arbitrary bytes. Bad input must be an InputError (exit 2 in the CLI);
// any other exception, a crash, a hang or a sanitizer report is a bug.
#include "scenarios/io/scenario_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = lgsim::fuzz::writeInput("scenarios/fuzzed.yaml", data, size);
  try {
    (void)lgsim::loadScenarioFile(file);
  } catch (const lgsim::InputError&) {
  }
  return 0;
}
