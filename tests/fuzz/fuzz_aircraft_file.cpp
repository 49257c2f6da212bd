// libFuzzer target: the aircraft-file loader on arbitrary bytes (InputError only).
#include "scenarios/io/aircraft_file.hpp"
#include "gear_dynamics/errors.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = lgsim::fuzz::writeInput("models/aircraft/fuzzed.yaml", data, size);
  try {
    (void)lgsim::loadAircraftFile(file);
  } catch (const lgsim::InputError&) {
  }
  return 0;
}
