// libFuzzer target: the AIS decoder and the vessel table. Bad sentences are counted, never thrown
// (io/ais.hpp), so any exception or sanitizer report here is a bug.
#include <string_view>

#include "dqsd/io/ais.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dqsd::io::AisTraffic traffic;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t nl = text.find('\n', from);
    traffic.feed(
        text.substr(from, nl == std::string_view::npos ? std::string_view::npos : nl - from),
        1797370200.0);
    if (nl == std::string_view::npos) break;
    from = nl + 1;
  }
  static const dqsd::world::LocalProjection projection({1.2, 103.8});
  dqsd::io::AisTargetCounts counts;
  traffic.targets(projection, Eigen::Vector2d::Zero(), Eigen::Vector2d(10000.0, 0.0),
                  dqsd::io::AisTargetOptions{}, &counts);
  return 0;
}
