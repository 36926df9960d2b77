// libFuzzer target: the GeoJSON map reader.
#include "dqsd/io/geojson.hpp"
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const dqsd::world::LocalProjection projection({1.2, 103.8});
  dqsd::fuzz::expect_only_input_errors(
      [&] { dqsd::io::parse_geojson_map(text, "fuzz.geojson", projection); });
  return 0;
}
