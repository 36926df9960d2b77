// libFuzzer target: the DNV maritime-schema traffic situation reader, as a scenario (.json) and
// as the situation output layout that --situation-out writes.
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/io/traffic_situation.hpp"
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = dqsd::fuzz::write_input(data, size, ".json");
  dqsd::fuzz::expect_only_input_errors([&] { dqsd::io::read_scenario(path); });
  dqsd::fuzz::expect_only_input_errors([&] { dqsd::io::read_situation_output(path); });
  return 0;
}
