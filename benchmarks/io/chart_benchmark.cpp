// Reading a 50 MB chart through GDAL and clipping it to a scenario's extent, then the convex
// decomposition of what is kept (issue #16 floors: 5 s and 2 s). The chart is a shapefile of
// 48 400 islands (64-gons of 300 m radius on a 1.4 km grid, 308 km square about 1.2° N 103.8° E),
// written by ogr2ogr (gdal-bin) from GeoJSON on first use and kept in the temp folder. The extent
// is what `dqsd plan` clips to for a 40 km passage: the start-goal box plus 5 nm.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "dqsd/domain/polygon.hpp"
#include "dqsd/io/chart.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/collision_world.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kGrid = 220;
constexpr double kSpacing_m = 1400.0, kRadius_m = 300.0;
constexpr int kSides = 64;

const dqsd::world::LocalProjection& projection() {
  static const dqsd::world::LocalProjection p({1.20, 103.80});
  return p;
}

std::string chart_path() {
  const fs::path dir = fs::temp_directory_path() / "dqsd_chart_benchmark";
  const fs::path shp = dir / "islands.shp";
  if (fs::exists(shp)) return shp.string();
  fs::create_directories(dir);
  const fs::path gj = dir / "islands.geojson";
  {
    std::ofstream out(gj);
    out.precision(10);
    out << R"({"type":"FeatureCollection","features":[)";
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        // The grid centred on the origin, offset by half a spacing so that no island sits on it.
        const Eigen::Vector2d c((i - kGrid / 2 + 0.5) * kSpacing_m,
                                (j - kGrid / 2 + 0.5) * kSpacing_m);
        out << (i || j ? "," : "") << R"({"type":"Feature","properties":{"kind":"islet"},)"
            << R"("geometry":{"type":"Polygon","coordinates":[[)";
        for (int k = 0; k <= kSides; ++k) {
          const double a = 2.0 * dqsd::units::kPi * (k % kSides) / kSides;
          const dqsd::world::GeoPoint g =
              projection().to_geo(c + kRadius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
          out << (k ? "," : "") << "[" << g.lon_deg << "," << g.lat_deg << "]";
        }
        out << "]]}}";
      }
    }
    out << "]}";
  }
  const std::string cmd =
      "ogr2ogr -f 'ESRI Shapefile' " + shp.string() + " " + gj.string() + " -nln islands";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("ogr2ogr failed: " + cmd);
  fs::remove(gj);
  return shp.string();
}

dqsd::io::ChartOptions clip_options() {
  dqsd::io::ChartOptions o;
  o.layers = {{"islands", dqsd::world::AreaKind::land, ""}};
  o.simplify_m = 4.7;  // a tenth of the default tanker's beam
  const double margin = 5.0 * dqsd::units::kNauticalMile_m;
  o.clip_W =
      std::make_pair(Eigen::Vector2d(-margin, -margin), Eigen::Vector2d(margin, 40000.0 + margin));
  return o;
}

void BM_ReadAndClip50MbChart(benchmark::State& state) {
  const std::string path = chart_path();
  const dqsd::io::ChartOptions o = clip_options();
  dqsd::world::Map map;
  for (auto _ : state) {
    map = dqsd::io::read_chart(path, projection(), o);
    benchmark::DoNotOptimize(map);
  }
  state.counters["file_MB"] = static_cast<double>(fs::file_size(path)) / 1e6;
  state.counters["polygons_before"] = static_cast<double>(map.chart->polygons_before);
  state.counters["positions_before"] = static_cast<double>(map.chart->positions_before);
  state.counters["polygons_after"] = static_cast<double>(map.chart->polygons_after);
  state.counters["positions_after"] = static_cast<double>(map.chart->positions_after);
}
BENCHMARK(BM_ReadAndClip50MbChart)->Unit(benchmark::kSecond)->Iterations(3);

void BM_DecomposeClippedChart(benchmark::State& state) {
  const dqsd::world::Map map = dqsd::io::read_chart(chart_path(), projection(), clip_options());
  const dqsd::domain::Polygon hull = dqsd::domain::hull_rectangle(304.8, 47.17);
  std::size_t pieces = 0;
  for (auto _ : state) {
    const dqsd::world::CollisionWorld w(map, hull);
    pieces = w.piece_count();
  }
  state.counters["polygons"] = static_cast<double>(map.polygons.size());
  state.counters["convex_pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_DecomposeClippedChart)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
