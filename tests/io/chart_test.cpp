// Charts through GDAL (io/chart.hpp). Every chart here is written by GDAL's own tools (ogr2ogr of
// gdal-bin): S-57 cells by GDAL's S57 writer from vector primitives (connected and isolated nodes,
// edges) and feature records that point at them, shapefiles and GeoPackages from GeoJSON. The
// expected areas are computed here from the coordinates written.
#include "dqsd/io/chart.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/units.hpp"
#include "run_command.hpp"

namespace dqsd::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path temp_dir() {
  // Per process, so that two builds' suites running at once do not share files.
  const fs::path d = fs::temp_directory_path() / ("dqsd_chart_test_" + std::to_string(getpid())) /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void ogr2ogr(const std::string& args) {
  const dqsd::testing::CommandResult r = dqsd::testing::run_command("ogr2ogr " + args + " 2>&1");
  ASSERT_EQ(r.code, 0) << "ogr2ogr " << args << "\n" << r.out;
}

/// lon, lat of a rectangle's corners.
using Ring = std::vector<std::array<double, 2>>;
Ring rect(double lon0, double lat0, double lon1, double lat1) {
  return {{lon0, lat0}, {lon1, lat0}, {lon1, lat1}, {lon0, lat1}};
}

/// An S-57 cell in the chain-node structure: each area is one closed edge from a connected node
/// back to itself, each point hazard an isolated node. Written by ogr2ogr's S57 driver from a
/// GeoPackage whose layers are the primitive and object-class layers GDAL's writer takes.
class S57Cell {
 public:
  void area(const std::string& objclass, int objl, const Ring& ring,
            json attributes = json::object()) {
    const int id = next_++;
    nodes_.push_back(
        feature({{"RCNM", 120}, {"RCID", id}}, {{"type", "Point"}, {"coordinates", ring[0]}}));
    json line = json::array();
    for (std::size_t i = 1; i < ring.size(); ++i) line.push_back(ring[i]);
    edges_.push_back(feature({{"RCNM", 130},
                              {"RCID", id},
                              {"NAME_RCNM_0", 120},
                              {"NAME_RCID_0", id},
                              {"ORNT_0", 255},
                              {"USAG_0", 255},
                              {"TOPI_0", 1},
                              {"MASK_0", 255},
                              {"NAME_RCNM_1", 120},
                              {"NAME_RCID_1", id},
                              {"ORNT_1", 255},
                              {"USAG_1", 255},
                              {"TOPI_1", 2},
                              {"MASK_1", 255}},
                             {{"type", "LineString"}, {"coordinates", line}}));
    attributes.update({{"RCID", id},
                       {"PRIM", 3},
                       {"GRUP", 1},
                       {"OBJL", objl},
                       {"AGEN", 550},
                       {"FIDN", id},
                       {"FIDS", 1},
                       {"NAME_RCNM", {130}},
                       {"NAME_RCID", {id}},
                       {"ORNT", {1}},
                       {"USAG", {1}},
                       {"MASK", {2}}});
    objects_[objclass].push_back(feature(attributes, nullptr));
  }
  void point(const std::string& objclass, int objl, double lon, double lat,
             json attributes = json::object()) {
    const int id = next_++;
    isolated_.push_back(
        feature({{"RCNM", 110}, {"RCID", id}}, {{"type", "Point"}, {"coordinates", {lon, lat}}}));
    attributes.update({{"RCID", id},
                       {"PRIM", 1},
                       {"GRUP", 2},
                       {"OBJL", objl},
                       {"AGEN", 550},
                       {"FIDN", id},
                       {"FIDS", 1},
                       {"NAME_RCNM", {110}},
                       {"NAME_RCID", {id}},
                       {"ORNT", {255}},
                       {"USAG", {255}},
                       {"MASK", {255}}});
    objects_[objclass].push_back(feature(attributes, nullptr));
  }
  /// Writes the cell; returns its path.
  std::string write(const fs::path& dir, const std::string& name) const {
    const fs::path gpkg = dir / (name + "-source.gpkg");
    bool first = true;
    const auto layer = [&](const std::string& lname, const json& features) {
      if (features.empty()) return;
      const fs::path gj = dir / (name + "-" + lname + ".geojson");
      std::ofstream(gj) << json{{"type", "FeatureCollection"}, {"features", features}}.dump();
      ogr2ogr(std::string(first ? "" : "-update ") + "-f GPKG " + gpkg.string() + " " +
              gj.string() + " -nln " + lname);
      first = false;
    };
    layer("IsolatedNode", isolated_);
    layer("ConnectedNode", nodes_);
    layer("Edge", edges_);
    for (const auto& [cls, features] : objects_) layer(cls, features);
    const fs::path cell = dir / (name + ".000");
    ogr2ogr("-f S57 " + cell.string() + " " + gpkg.string());
    return cell.string();
  }

 private:
  static json feature(json properties, json geometry) {
    return {{"type", "Feature"},
            {"properties", std::move(properties)},
            {"geometry", std::move(geometry)}};
  }
  int next_ = 1;
  json nodes_ = json::array(), isolated_ = json::array(), edges_ = json::array();
  std::map<std::string, json> objects_;
};

// The chart's origin: off Singapore, where the shipped scenarios are.
const world::LocalProjection kProjection({1.20, 103.80});

double area_of(const world::MapPolygon& p) {
  double a = domain::signed_area(p.outer);
  for (const auto& h : p.holes) a += domain::signed_area(h);  // holes are clockwise: negative
  return a;
}

double projected_area(const Ring& ring) {
  domain::Polygon p;
  for (const auto& c : ring) p.push_back(kProjection.to_local({c[1], c[0]}));
  return std::abs(domain::signed_area(p));
}

std::vector<const world::MapPolygon*> of_kind(const world::Map& m, world::AreaKind k) {
  std::vector<const world::MapPolygon*> out;
  for (const auto& p : m.polygons) {
    if (p.kind == k) out.push_back(&p);
  }
  return out;
}

S57Cell sample_cell() {
  S57Cell c;
  c.area("LNDARE", 71, rect(103.82, 1.19, 103.83, 1.21));  // an island
  c.area("DEPARE", 42, rect(103.84, 1.19, 103.85, 1.21),
         {{"DRVAL1", 5.0}, {"DRVAL2", 10.0}});  // 5 m
  c.area("DEPARE", 42, rect(103.86, 1.19, 103.87, 1.21),
         {{"DRVAL1", 30.0}, {"DRVAL2", 50.0}});  // deep
  c.area("RESARE", 112, rect(103.88, 1.19, 103.89, 1.21));
  c.point("OBSTRN", 86, 103.835, 1.23, {{"VALSOU", 3.0}});    // a 3 m obstruction
  c.point("WRECKS", 159, 103.845, 1.23, {{"VALSOU", 40.0}});  // a deep wreck
  c.point("UWTROC", 153, 103.855, 1.23);                      // a rock of unknown depth
  return c;
}

TEST(Chart, S57ObjectClassesBecomeLandShoalAndRestricted) {
  const fs::path dir = temp_dir();
  const std::string cell = sample_cell().write(dir, "TEST0001");
  ChartOptions o;
  o.safety_depth_m = 22.0;
  o.point_buffer_m = 50.0;
  const world::Map m = read_chart(cell, kProjection, o);
  ASSERT_TRUE(m.chart);
  EXPECT_EQ(m.chart->driver, "S57");
  EXPECT_EQ(m.chart->datasets, 1u);
  const auto land = of_kind(m, world::AreaKind::land), shoal = of_kind(m, world::AreaKind::shoal),
             restricted = of_kind(m, world::AreaKind::restricted);
  ASSERT_EQ(land.size(), 1u);
  ASSERT_EQ(restricted.size(), 1u);
  // Shoal: the 5 m depth area, the 3 m obstruction, the rock of unknown depth; not the 30 m area
  // nor the 40 m wreck.
  ASSERT_EQ(shoal.size(), 3u);
  EXPECT_EQ(m.chart->features_used, 5u);
  EXPECT_NEAR(area_of(*land[0]), projected_area(rect(103.82, 1.19, 103.83, 1.21)),
              1e-6 * area_of(*land[0]));
  EXPECT_NEAR(area_of(*restricted[0]), projected_area(rect(103.88, 1.19, 103.89, 1.21)),
              1e-6 * area_of(*restricted[0]));
  // A point hazard is a 32-gon inscribed in a 50 m circle: area 16 r² sin(π/16), centred on it.
  int disks = 0;
  for (const auto* s : shoal) {
    if (s->outer.size() != 32) continue;
    ++disks;
    EXPECT_NEAR(area_of(*s), 16.0 * 50.0 * 50.0 * std::sin(dqsd::units::kPi / 16.0), 1e-6);
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& p : s->outer) c += p / 32.0;
    const Eigen::Vector2d a = kProjection.to_local({1.23, 103.835}),
                          b = kProjection.to_local({1.23, 103.855});
    EXPECT_LT(std::min((c - a).norm(), (c - b).norm()), 1e-6);
  }
  EXPECT_EQ(disks, 2);
  for (const auto& p : m.polygons)
    EXPECT_GT(domain::signed_area(p.outer), 0.0) << p.id;  // outer rings CCW

  // A safety depth of 4 m: the 5 m area is no longer a shoal, the 3 m obstruction still is.
  o.safety_depth_m = 4.0;
  EXPECT_EQ(of_kind(read_chart(cell, kProjection, o), world::AreaKind::shoal).size(), 2u);
}

TEST(Chart, ClippedToTheExtentAndCountedBeforeAndAfter) {
  const fs::path dir = temp_dir();
  const std::string cell = sample_cell().write(dir, "TEST0002");
  ChartOptions o;
  o.safety_depth_m = 22.0;
  // A box through the middle of the island (lat 1.20), everything east of lon 103.835 outside.
  const Eigen::Vector2d lo = kProjection.to_local({1.15, 103.70}),
                        hi = kProjection.to_local({1.20, 103.835});
  o.clip_W = std::make_pair(lo, hi);
  const world::Map m = read_chart(cell, kProjection, o);
  ASSERT_TRUE(m.chart);
  EXPECT_EQ(m.polygons.size(), 1u);  // the southern half of the island
  ASSERT_EQ(of_kind(m, world::AreaKind::land).size(), 1u);
  EXPECT_NEAR(area_of(m.polygons[0]), projected_area(rect(103.82, 1.19, 103.83, 1.20)),
              1e-3 * area_of(m.polygons[0]));
  EXPECT_EQ(m.chart->polygons_before,
            5u);  // the deep area and the deep wreck are not read as areas
  EXPECT_EQ(m.chart->polygons_after, 1u);
  EXPECT_GT(m.chart->positions_before, m.chart->positions_after);
}

TEST(Chart, SimplifiedWithinTheTolerance) {
  const fs::path dir = temp_dir();
  S57Cell c;
  Ring circle;  // a round island of 2 km radius drawn with 2000 vertices
  const Eigen::Vector2d centre = kProjection.to_local({1.25, 103.85});
  for (int i = 0; i < 2000; ++i) {
    const double a = 2.0 * dqsd::units::kPi * i / 2000.0;
    const world::GeoPoint g =
        kProjection.to_geo(centre + 2000.0 * Eigen::Vector2d(std::cos(a), std::sin(a)));
    circle.push_back({g.lon_deg, g.lat_deg});
  }
  c.area("LNDARE", 71, circle);
  const std::string cell = c.write(dir, "TEST0003");
  ChartOptions o;
  o.simplify_m = 2.0;
  const world::Map m = read_chart(cell, kProjection, o);
  ASSERT_EQ(m.polygons.size(), 1u);
  const domain::Polygon& s = m.polygons[0].outer;
  EXPECT_LT(s.size(), 400u);
  EXPECT_EQ(m.chart->positions_before, 2001u);  // the closed ring as read
  // Every vertex drawn lies within the tolerance (plus the S-57 coordinate grid, 1e-7°) of the
  // simplified ring.
  double worst = 0.0;
  for (const auto& g : circle) {
    const Eigen::Vector2d p = kProjection.to_local({g[1], g[0]});
    double best = INFINITY;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Eigen::Vector2d a = s[i], b = s[(i + 1) % s.size()];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
    worst = std::max(worst, best);
  }
  EXPECT_LE(worst, 2.0 + 0.05);
}

TEST(Chart, AFolderOfCellsReadsEveryCell) {
  const fs::path dir = temp_dir();
  S57Cell a, b;
  a.area("LNDARE", 71, rect(103.82, 1.19, 103.83, 1.21));
  b.area("LNDARE", 71, rect(103.92, 1.19, 103.93, 1.21));
  fs::create_directories(dir / "ENC_ROOT" / "A");
  fs::create_directories(dir / "ENC_ROOT" / "B");
  a.write(dir / "ENC_ROOT" / "A", "TESTA001");
  b.write(dir / "ENC_ROOT" / "B", "TESTB001");
  const world::Map m = read_chart((dir / "ENC_ROOT").string(), kProjection, ChartOptions{});
  EXPECT_EQ(m.chart->datasets, 2u);
  EXPECT_EQ(of_kind(m, world::AreaKind::land).size(), 2u);
}

/// GeoJSON with a `type` attribute, turned by ogr2ogr into another format (and CRS).
std::string gis_file(const fs::path& dir, const std::string& name, const std::string& args) {
  const json features = json::array(
      {{{"type", "Feature"},
        {"properties", {{"type", "rock"}}},
        {"geometry",
         {{"type", "Polygon"},
          {"coordinates",
           {{{103.82, 1.19}, {103.83, 1.19}, {103.83, 1.21}, {103.82, 1.21}, {103.82, 1.19}}}}}}},
       {{"type", "Feature"},
        {"properties", {{"type", "reef"}}},
        {"geometry",
         {{"type", "Polygon"},
          {"coordinates",
           {{{103.84, 1.19}, {103.85, 1.19}, {103.85, 1.21}, {103.84, 1.21}, {103.84, 1.19}}}}}}}});
  const fs::path src = dir / "coast.geojson";
  std::ofstream(src) << json{{"type", "FeatureCollection"}, {"features", features}}.dump();
  const fs::path out = dir / name;
  ogr2ogr(args + " " + out.string() + " " + src.string() + " -nln coast");
  return out.string();
}

TEST(Chart, ShapefilesAndGeoPackagesReadThroughTheLayerMapping) {
  const fs::path dir = temp_dir();
  ChartOptions o;
  o.layers = {{"coast", world::AreaKind::land, "type = 'rock'"},
              {"coast", world::AreaKind::shoal, "type = 'reef'"}};
  for (const std::string& file : {gis_file(dir, "coast.shp", "-f \"ESRI Shapefile\""),
                                  gis_file(dir, "coast-utm.gpkg", "-f GPKG -t_srs EPSG:32648")}) {
    SCOPED_TRACE(file);
    const world::Map m = read_chart(file, kProjection, o);
    const auto land = of_kind(m, world::AreaKind::land), shoal = of_kind(m, world::AreaKind::shoal);
    ASSERT_EQ(land.size(), 1u);
    ASSERT_EQ(shoal.size(), 1u);
    // The UTM GeoPackage comes back through GDAL's transformation to WGS 84: to a millimetre.
    const Eigen::Vector2d corner = kProjection.to_local({1.19, 103.82});
    double nearest = INFINITY;
    for (const auto& p : land[0]->outer) nearest = std::min(nearest, (p - corner).norm());
    EXPECT_LT(nearest, 1e-3);
    EXPECT_NEAR(area_of(*land[0]), projected_area(rect(103.82, 1.19, 103.83, 1.21)),
                1e-6 * area_of(*land[0]));
  }
}

void expect_input_error(const std::function<void()>& f,
                        std::initializer_list<const char*> fragments) {
  try {
    f();
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    for (const char* s : fragments)
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
  }
}

TEST(Chart, BadChartsAndMappingsNameTheFileKeyAndValue) {
  const fs::path dir = temp_dir();
  const std::string shp = gis_file(dir, "coast.shp", "-f \"ESRI Shapefile\"");
  expect_input_error([&] { read_chart(shp, kProjection, ChartOptions{}); },
                     {"coast.shp", "layers", "coast"});
  ChartOptions unknown;
  unknown.layers = {{"coastline", world::AreaKind::land, ""}};
  expect_input_error([&] { read_chart(shp, kProjection, unknown); },
                     {"layers[0].layer", "coastline", "no such layer"});
  ChartOptions bad_filter;
  bad_filter.layers = {{"coast", world::AreaKind::land, "type === rock"}};
  expect_input_error([&] { read_chart(shp, kProjection, bad_filter); },
                     {"layers[0].where", "type === rock"});
  const fs::path junk = dir / "junk.000";
  std::ofstream(junk) << "not a chart";
  expect_input_error([&] { read_chart(junk.string(), kProjection, ChartOptions{}); },
                     {"junk.000", "GDAL cannot open"});
  expect_input_error(
      [&] { read_chart((dir / "nothing.000").string(), kProjection, ChartOptions{}); },
      {"not found"});
  fs::create_directories(dir / "empty");
  expect_input_error([&] { read_chart((dir / "empty").string(), kProjection, ChartOptions{}); },
                     {"no S-57 cells"});
}

TEST(Chart, AChartOfOtherWatersAndACorruptCellExitWith2) {
  const fs::path dir = temp_dir();
  const std::string cell = sample_cell().write(dir, "TEST0005");
  ChartOptions far;  // a box 100 km north of every feature
  far.clip_W =
      std::make_pair(kProjection.to_local({2.10, 103.70}), kProjection.to_local({2.20, 103.90}));
  expect_input_error([&] { read_chart(cell, kProjection, far); },
                     {"TEST0005.000", "no chart feature lies inside the scenario's extent"});
  // Through the command line: exit 2 with the file and the reason, for both.
  const std::string scenario = R"(name: s
map: MAP
own_ship: {start: {lat: LAT, lon: 103.80, heading_deg: 90, speed_kn: 12}}
goal: {lat: LAT, lon: 103.81, radius_m: 300}
)";
  const auto write_scenario = [&](const std::string& name, const std::string& map,
                                  const std::string& lat) {
    std::string text = scenario;
    text.replace(text.find("MAP"), 3, map);
    for (std::size_t at; (at = text.find("LAT")) != std::string::npos;) text.replace(at, 3, lat);
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const dqsd::testing::CommandResult other =
      dqsd::testing::run_dqsd("inspect " + write_scenario("other.yaml", "TEST0005.000", "2.5"));
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("TEST0005.000"), std::string::npos) << other.out;
  EXPECT_NE(other.out.find("no chart feature lies inside"), std::string::npos) << other.out;
  std::string bytes;
  {
    std::ifstream in(cell, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "CORRUPT1.000", std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  const dqsd::testing::CommandResult corrupt =
      dqsd::testing::run_dqsd("inspect " + write_scenario("corrupt.yaml", "CORRUPT1.000", "1.17"));
  EXPECT_EQ(corrupt.code, 2) << corrupt.out;
  EXPECT_NE(corrupt.out.find("CORRUPT1.000"), std::string::npos) << corrupt.out;
}

TEST(Chart, AScenarioNamesACellAndItsSafetyDepth) {
  const fs::path dir = temp_dir();
  sample_cell().write(dir, "TEST0004");
  const std::string yaml = R"(name: chart
map: TEST0004.000
origin: {lat: 1.20, lon: 103.80}
own_ship:
  preset: esso-osaka
  safety_depth_m: 4
  start: {lat: 1.17, lon: 103.80, heading_deg: 90, speed_kn: 12}
goal: {lat: 1.17, lon: 103.90, radius_m: 500}
chart: {point_buffer_m: 100, margin_m: 20000}
)";
  std::ofstream(dir / "chart.yaml") << yaml;
  const world::Scenario sc = read_scenario((dir / "chart.yaml").string());
  ASSERT_TRUE(sc.map.chart);
  EXPECT_EQ(sc.map.chart->safety_depth_m, 4.0);
  EXPECT_EQ(of_kind(sc.map, world::AreaKind::shoal).size(), 2u);  // the 3 m obstruction, the rock
  // The default: the draught plus 10 % of it, at least 1 m.
  world::OwnShip own = sc.own;
  own.safety_depth_m.reset();
  const double d = own.ship.particulars.draft_m;
  EXPECT_DOUBLE_EQ(world::safety_depth_m(own), d + std::max(1.0, 0.1 * d));
  // dqsd inspect reports the safety depth and the counts.
  const dqsd::testing::CommandResult r =
      dqsd::testing::run_dqsd("inspect " + (dir / "chart.yaml").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["chart"]["driver"], "S57");
  EXPECT_EQ(j["chart"]["safety_depth_m"], 4.0);
  EXPECT_EQ(j["chart"]["polygons_after"], 4);
  // A layers mapping is refused for an S-57 cell, with the key named.
  std::ofstream(dir / "bad.yaml") << yaml << "layers: [{layer: LNDARE, kind: land}]\n";
  expect_input_error([&] { read_scenario((dir / "bad.yaml").string()); },
                     {"layers", "object class"});
}

}  // namespace
}  // namespace dqsd::io

namespace dqsd::io {
namespace {

// The shipped cell (maps/charts/make_strait_s57.py, GDAL's S57 writer) holds the strait map: the
// same areas as maps/strait.geojson, to the S-57 coordinate grid (1e-7°, about 1 cm).
TEST(Chart, TheShippedCellIsTheStraitMap) {
  const world::Scenario cell = read_scenario(std::string(DQSD_MAPS) + "/strait-crossing-s57.yaml");
  const world::Scenario geojson = read_scenario(std::string(DQSD_MAPS) + "/strait-crossing.yaml");
  ASSERT_TRUE(cell.map.chart);
  EXPECT_EQ(cell.map.chart->driver, "S57");
  ASSERT_EQ(cell.map.polygons.size(), geojson.map.polygons.size());
  for (const auto& g : geojson.map.polygons) {
    SCOPED_TRACE(g.id);
    int matches = 0;
    for (const auto& c : cell.map.polygons) {
      if (c.kind != g.kind || std::abs(area_of(c) - area_of(g)) > 1e-6 * area_of(g)) continue;
      ++matches;
      double worst = 0.0;  // every GeoJSON vertex is a vertex of the cell's polygon
      for (const auto& p : g.outer) {
        double best = INFINITY;
        for (const auto& q : c.outer) best = std::min(best, (p - q).norm());
        worst = std::max(worst, best);
      }
      EXPECT_LT(worst, 0.02);
    }
    EXPECT_EQ(matches, 1);
  }
}

// Ships' routeing objects (issue #29): S-57 TSSLPT, TSEZNE, FAIRWY with ORIENT and TRAFIC become
// routeing areas, not obstacles; a lane without ORIENT is kept with a warning that names the cell
// and the feature; an ORIENT outside [0, 360) is an InputError naming both.
TEST(Chart, S57RouteingObjectsAreReadWithTheirOrientationAndTraffic) {
  const fs::path dir = temp_dir();
  S57Cell c = sample_cell();
  c.area("TSSLPT", 148, rect(103.90, 1.18, 103.95, 1.19), {{"ORIENT", 90.0}});
  c.area("TSSLPT", 148, rect(103.90, 1.20, 103.95, 1.21));  // no ORIENT
  c.area("TSEZNE", 150, rect(103.90, 1.19, 103.95, 1.20));
  c.area("FAIRWY", 51, rect(103.96, 1.18, 104.00, 1.21), {{"ORIENT", 90.0}, {"TRAFIC", 4}});
  c.area("FAIRWY", 51, rect(104.01, 1.18, 104.05, 1.21), {{"ORIENT", 270.0}, {"TRAFIC", 3}});
  const std::string cell = c.write(dir, "TEST0010");
  ChartOptions o;
  o.safety_depth_m = 22.0;
  const world::Map m = read_chart(cell, kProjection, o);
  // The obstacles are those of sample_cell() alone.
  EXPECT_EQ(m.polygons.size(), 5u);
  ASSERT_EQ(m.routeing.size(), 5u);
  ASSERT_TRUE(m.chart);
  EXPECT_EQ(m.chart->routeing_features, 5u);
  EXPECT_EQ(m.chart->features_used, 5u);  // as without them
  std::map<std::string, std::vector<const world::RouteingArea*>> by_kind;
  for (const auto& a : m.routeing) by_kind[world::to_string(a.kind)].push_back(&a);
  ASSERT_EQ(by_kind["tss_lane"].size(), 2u);
  ASSERT_EQ(by_kind["separation_zone"].size(), 1u);
  ASSERT_EQ(by_kind["fairway"].size(), 2u);
  const auto* directed =
      by_kind["tss_lane"][0]->orientation_rad ? by_kind["tss_lane"][0] : by_kind["tss_lane"][1];
  const auto* undirected =
      directed == by_kind["tss_lane"][0] ? by_kind["tss_lane"][1] : by_kind["tss_lane"][0];
  ASSERT_TRUE(directed->orientation_rad);
  EXPECT_NEAR(*directed->orientation_rad, 0.5 * dqsd::units::kPi, 1e-12);
  EXPECT_FALSE(undirected->orientation_rad);
  EXPECT_NEAR(std::abs(domain::signed_area(directed->outer)),
              projected_area(rect(103.90, 1.18, 103.95, 1.19)),
              1e-6 * projected_area(rect(103.90, 1.18, 103.95, 1.19)));
  // TRAFIC 4: two-way; TRAFIC 3 (one-way) along ORIENT 270.
  for (const auto* f : by_kind["fairway"]) {
    ASSERT_TRUE(f->orientation_rad);
    if (std::abs(*f->orientation_rad - 0.5 * dqsd::units::kPi) < 1e-9) {
      EXPECT_TRUE(f->two_way);
    } else {
      EXPECT_NEAR(*f->orientation_rad, 1.5 * dqsd::units::kPi, 1e-12);
      EXPECT_FALSE(f->two_way);
    }
  }
  // The warning names the cell and the lane without ORIENT (its id, as the route check's).
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("TEST0010.000"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find(undirected->id), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("may only be crossed"), std::string::npos) << m.warnings[0];

  S57Cell bad;
  bad.area("LNDARE", 71, rect(103.82, 1.19, 103.83, 1.21));
  bad.area("TSSLPT", 148, rect(103.90, 1.18, 103.95, 1.19), {{"ORIENT", 400.0}});
  const std::string bad_cell = bad.write(dir, "TEST0011");
  expect_input_error([&] { read_chart(bad_cell, kProjection, o); },
                     {"TEST0011.000", "TSSLPT.ORIENT", "400", "TSSLPT:", "[0, 360)"});
}

TEST(Chart, RouteingLayersThroughTheLayerMapping) {
  const fs::path dir = temp_dir();
  const json features = json::array(
      {{{"type", "Feature"},
        {"properties", {{"type", "lane"}, {"dir", 45.0}}},
        {"geometry",
         {{"type", "Polygon"},
          {"coordinates",
           {{{103.82, 1.19}, {103.83, 1.19}, {103.83, 1.21}, {103.82, 1.21}, {103.82, 1.19}}}}}}},
       {{"type", "Feature"},
        {"properties", {{"type", "rock"}}},
        {"geometry",
         {{"type", "Polygon"},
          {"coordinates",
           {{{103.84, 1.19}, {103.85, 1.19}, {103.85, 1.21}, {103.84, 1.21}, {103.84, 1.19}}}}}}}});
  const fs::path src = dir / "tss.geojson";
  std::ofstream(src) << json{{"type", "FeatureCollection"}, {"features", features}}.dump();
  const fs::path gpkg = dir / "tss.gpkg";
  ogr2ogr("-f GPKG " + gpkg.string() + " " + src.string() + " -nln tss");
  ChartOptions o;
  o.layers = {{"tss", world::AreaKind::land, "type = 'rock'"},
              {"tss", world::RouteingKind::tss_lane, "type = 'lane'", "dir"}};
  const world::Map m = read_chart(gpkg.string(), kProjection, o);
  ASSERT_EQ(m.polygons.size(), 1u);
  ASSERT_EQ(m.routeing.size(), 1u);
  EXPECT_EQ(m.routeing[0].kind, world::RouteingKind::tss_lane);
  ASSERT_TRUE(m.routeing[0].orientation_rad);
  EXPECT_NEAR(*m.routeing[0].orientation_rad, 0.25 * dqsd::units::kPi, 1e-12);
  EXPECT_TRUE(m.warnings.empty());
  // The default orientation field is ORIENT, which this layer lacks: a warning naming the file.
  o.layers[1].orientation_field = "ORIENT";
  const world::Map w = read_chart(gpkg.string(), kProjection, o);
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_NE(w.warnings[0].find("tss.gpkg"), std::string::npos) << w.warnings[0];
  EXPECT_FALSE(w.routeing[0].orientation_rad);
}

// The shipped cell with a TSS and a fairway (charts/make_strait_tss_s57.py): its obstacles are
// the strait's, and its routeing objects are where the script put them.
TEST(Chart, TheShippedTssCellHasItsLanesZoneAndFairway) {
  const world::Scenario tss =
      read_scenario(std::string(DQSD_MAPS) + "/strait-crossing-tss-s57.yaml");
  const world::Scenario plain = read_scenario(std::string(DQSD_MAPS) + "/strait-crossing-s57.yaml");
  ASSERT_EQ(tss.map.polygons.size(), plain.map.polygons.size());
  for (std::size_t i = 0; i < tss.map.polygons.size(); ++i)
    EXPECT_EQ(tss.map.polygons[i].outer, plain.map.polygons[i].outer);
  EXPECT_TRUE(tss.map.warnings.empty());
  ASSERT_EQ(tss.map.routeing.size(), 4u);
  int east = 0, west = 0, zones = 0, fairways = 0;
  for (const auto& a : tss.map.routeing) {
    // A point in the middle of each box the script wrote, and its orientation.
    const auto inside = [&](double lat, double lon) {
      return world::contains(a, tss.projection.to_local({lat, lon}));
    };
    if (a.kind == world::RouteingKind::tss_lane && a.orientation_rad &&
        std::abs(*a.orientation_rad - 0.5 * dqsd::units::kPi) < 1e-9) {
      ++east;
      EXPECT_TRUE(inside(1.19, 103.855));
    } else if (a.kind == world::RouteingKind::tss_lane && a.orientation_rad &&
               std::abs(*a.orientation_rad - 1.5 * dqsd::units::kPi) < 1e-9) {
      ++west;
      EXPECT_TRUE(inside(1.21, 103.855));
    } else if (a.kind == world::RouteingKind::separation_zone) {
      ++zones;
      EXPECT_TRUE(inside(1.20, 103.855));
    } else if (a.kind == world::RouteingKind::fairway) {
      ++fairways;
      EXPECT_TRUE(a.two_way);
      EXPECT_TRUE(inside(1.20, 103.97));
    }
  }
  EXPECT_EQ(east, 1);
  EXPECT_EQ(west, 1);
  EXPECT_EQ(zones, 1);
  EXPECT_EQ(fairways, 1);
}

// The approximate Gibraltar scheme (charts/make_gibraltar_tss.py, the scenario's routeing: key):
// the AIS sample's westbound tanker is in the westbound lane, the eastbound container ship and the
// own ship's start in the eastbound lane, each within 25° of its lane's direction.
TEST(Chart, TheGibraltarSchemeHoldsTheSamplesShipsInTheirLanes) {
  const world::Scenario sc = read_scenario(std::string(DQSD_MAPS) + "/gibraltar-strait.yaml");
  ASSERT_EQ(sc.map.routeing.size(), 3u);
  const auto lane_at = [&](double lat, double lon) -> const world::RouteingArea* {
    for (const auto& a : sc.map.routeing) {
      if (world::contains(a, sc.projection.to_local({lat, lon}))) return &a;
    }
    return nullptr;
  };
  // Positions and courses from maps/ais/make_gibraltar_sample.py.
  const struct {
    double lat, lon, course_deg;
  } ships[] = {{35.985, -5.50, 262.0}, {35.9390, -5.6731, 82.0}, {35.93, -5.75, 82.0}};
  for (const auto& s : ships) {
    SCOPED_TRACE(s.course_deg);
    const world::RouteingArea* a = lane_at(s.lat, s.lon);
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->kind, world::RouteingKind::tss_lane);
    ASSERT_TRUE(a->orientation_rad);
    double d = std::abs(dqsd::units::to_deg(*a->orientation_rad) - s.course_deg);
    d = std::min(d, 360.0 - d);
    EXPECT_LT(d, 25.0);
  }
  // The separation zone lies between them, on the scheme's centreline.
  const world::RouteingArea* mid = lane_at(35.9605, -5.595);
  ASSERT_NE(mid, nullptr);
  EXPECT_EQ(mid->kind, world::RouteingKind::separation_zone);
}

}  // namespace
}  // namespace dqsd::io
