// libFuzzer target: the route-exchange readers (RTZ 1.0-1.2 and IHO S-421 GML), chosen by the
// first input byte so that one corpus seeds both.
#include "dqsd/io/route_reader.hpp"
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const char* suffix = (data[0] & 1) ? ".s421.gml" : ".rtz";
  const std::string path = dqsd::fuzz::write_input(data, size, suffix);
  dqsd::fuzz::expect_only_input_errors([&] { dqsd::io::read_exchange_route(path); });
  return 0;
}
