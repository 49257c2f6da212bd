// libFuzzer target: the ADRC gains-file loader on arbitrary bytes (InputError only).
#include "scenarios/io/adrc_gains_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = lgsim::fuzz::writeInput("controller/gains/fuzzed.yaml", data, size);
  try {
    (void)lgsim::loadAdrcGainsFile(file, lgsim::AdrcParams{});
  } catch (const lgsim::InputError&) {
  }
  return 0;
}
