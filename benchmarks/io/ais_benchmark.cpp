// AIS decoding throughput (issue #16 floor: >= 1 M sentences/s on one core). A mix as a coastal
// receiver sees it: class A and B position reports, a two-sentence type 5, a class B static pair
// and a message of another type, cycled; items/s is sentences per second.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "dqsd/io/ais.hpp"

namespace {

// Worked examples of gpsd's test/sample.aivdm (see tests/io/ais_test.cpp).
const std::vector<std::string> kMix = {
    "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A",
    "!AIVDM,1,1,,A,16SteH0P00Jt63hHaa6SagvJ087r,0*42",
    "!AIVDM,1,1,,B,25Cjtd0Oj;Jp7ilG7=UkKBoB0<06,0*60",
    "!AIVDM,1,1,,A,38Id705000rRVJhE7cl9n;160000,0*40",
    "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C",
    "!AIVDM,2,2,1,A,88888888880,2*25",
    "!AIVDM,1,1,,A,B52K>;h00Fc>jpUlNV@ikwpUoP06,0*4C",
    "!AIVDM,1,1,,B,C5N3SRgPEnJGEBT>NhWAwwo862PaLELTBJ:V00000000S0D:R220,0*0B",
    "!AIVDM,1,1,,A,H42O55i18tMET00000000000000,2*6D",
    "!AIVDM,1,1,,A,H42O55lti4hhhilD3nink000?050,0*40",
    "!AIVDM,1,1,,A,403OviQuMGCqWrRO9>E6fE700@GO,0*4D",
    "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A",
};

void BM_AisDecodeMix(benchmark::State& state) {
  dqsd::io::AisDecoder decoder;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(decoder.feed(kMix[i]));
    if (++i == kMix.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AisDecodeMix);

void BM_AisDecodeClassAPosition(benchmark::State& state) {
  dqsd::io::AisDecoder decoder;
  for (auto _ : state) benchmark::DoNotOptimize(decoder.feed(kMix[0]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AisDecodeClassAPosition);

/// Decoding plus the vessel table (what AisTraffic::feed adds: the map by MMSI).
void BM_AisTrafficFeedMix(benchmark::State& state) {
  dqsd::io::AisTraffic traffic;
  std::size_t i = 0;
  for (auto _ : state) {
    traffic.feed(kMix[i], 1797370200.0);
    if (++i == kMix.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AisTrafficFeedMix);

}  // namespace
