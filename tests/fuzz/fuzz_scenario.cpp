// libFuzzer target: the scenario reader (YAML).
#include "dqsd/io/scenario_file.hpp"
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = dqsd::fuzz::write_input(data, size, ".yaml");
  dqsd::fuzz::expect_only_input_errors([&] { dqsd::io::read_scenario(path); });
  return 0;
}
