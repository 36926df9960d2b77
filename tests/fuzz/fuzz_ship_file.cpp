// libFuzzer target: the ship-file reader (YAML).
#include "dqsd/io/ship_file.hpp"
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = dqsd::fuzz::write_input(data, size, ".ship.yaml");
  dqsd::fuzz::expect_only_input_errors([&] { dqsd::io::read_ship_file(path); });
  return 0;
}
