// Route pictures: both files are produced, valid and not blank.
#include "dqsd/io/route_picture.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "dqsd/io/picture_frame.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "straight_route.hpp"

namespace dqsd::io {
namespace {

TEST(RoutePicture, PngAndSvgAreWrittenAndShowTheScene) {
  const smooth::Problem sc = read_scenario(std::string(DQSD_MAPS) + "/strait-crossing.yaml");
  const world::World w(sc);
  const plan::Trajectory route = testing::straight_route(w, 100);  // the picture does not judge it
  const auto dir = std::filesystem::temp_directory_path() / "dqsd_picture_test";
  std::filesystem::create_directories(dir);
  PictureOptions po;
  po.size_px = 600;
  write_route_picture(w, sc.planner, route, dir.string(), "route", "test", po);

  cairo_surface_t* png = cairo_image_surface_create_from_png((dir / "route.png").c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const int wpx = cairo_image_surface_get_width(png), h = cairo_image_surface_get_height(png),
            stride = cairo_image_surface_get_stride(png);
  EXPECT_EQ(std::max(wpx, h), 600);  // the longer side
  EXPECT_GT(std::min(wpx, h), 300);  // at most 2:1
  const unsigned char* data = cairo_image_surface_get_data(png);
  std::set<uint32_t> colours;
  for (int y = 0; y < h; y += 3) {
    for (int x = 0; x < wpx; x += 3)
      colours.insert(*reinterpret_cast<const uint32_t*>(data + y * stride + 4 * x));
  }
  cairo_surface_destroy(png);
  EXPECT_GT(colours.size(), 20u) << "a blank or nearly blank picture";

  std::ifstream svg(dir / "route.svg");
  std::stringstream ss;
  ss << svg.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("<svg"), std::string::npos);
  std::size_t paths = 0;
  for (std::size_t at = text.find("<path"); at != std::string::npos;
       at = text.find("<path", at + 1))
    ++paths;
  EXPECT_GT(paths, 30u);  // coasts, shoal, anchorage, fog zone, tracks, domains, route, legend
  EXPECT_FALSE(std::filesystem::exists(dir / ".route.png.tmp"));
}

/// The colour of the picture's pixel at a world point (ARGB32, as cairo stores it).
uint32_t pixel_at(const std::filesystem::path& png_file, double u_px, double v_px) {
  cairo_surface_t* png = cairo_image_surface_create_from_png(png_file.c_str());
  const int stride = cairo_image_surface_get_stride(png);
  const unsigned char* data = cairo_image_surface_get_data(png);
  const uint32_t c = *reinterpret_cast<const uint32_t*>(data + static_cast<int>(v_px) * stride +
                                                        4 * static_cast<int>(u_px));
  cairo_surface_destroy(png);
  return c;
}

// The scheme's separation zone is drawn over the water (tinted violet), and the same pixel of the
// same scene without the chart's routeing objects is plain water.
TEST(RoutePicture, TheSchemesLanesAndZonesAreDrawn) {
  smooth::Problem sc = read_scenario(std::string(DQSD_MAPS) + "/gibraltar-strait.yaml");
  const auto zone = std::find_if(sc.map.routeing.begin(), sc.map.routeing.end(), [](const auto& a) {
    return a.kind == world::RouteingKind::separation_zone && a.is_area();
  });
  ASSERT_NE(zone, sc.map.routeing.end());
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& q : zone->outer) c += q;
  c /= static_cast<double>(zone->outer.size());
  ASSERT_TRUE(world::contains(*zone, c));
  const auto dir = std::filesystem::temp_directory_path() / "dqsd_picture_routeing_test";
  std::filesystem::create_directories(dir);
  PictureOptions po;
  po.size_px = 800;
  std::vector<uint32_t> seen;
  for (bool with : {true, false}) {
    smooth::Problem s = sc;
    if (!with) s.map.routeing.clear();
    s.targets.clear();  // nothing drawn over the zone's middle
    const world::World w(s);
    const plan::Trajectory route = testing::straight_route(w, 50);
    write_route_picture(w, s.planner, route, dir.string(), "route", "test", po);
    // The pixel of c: the frame is the same with and without (the map and the route decide it).
    const PictureFrame f = picture_frame(s, route, po.observation_range_m, {});
    const double scale = (po.size_px - 80.0) / std::max(f.east_m(), f.north_m());
    seen.push_back(pixel_at(dir / "route.png", 40.0 + (c.y() - f.lo_W.y()) * scale,
                            40.0 + (f.hi_W.x() - c.x()) * scale));
  }
  // Without the scheme: the water's light blue (0.86, 0.93, 0.98: green over red). With it:
  // violet (0.50, 0.25, 0.70) at 28 % over it, whose green falls below its red.
  const auto red = [](uint32_t px) { return static_cast<int>((px >> 16) & 0xff); };
  const auto green = [](uint32_t px) { return static_cast<int>((px >> 8) & 0xff); };
  EXPECT_NEAR(red(seen[1]), 219, 2);
  EXPECT_NEAR(green(seen[1]), 237, 2);
  EXPECT_LT(green(seen[0]), red(seen[0]));
}

}  // namespace
}  // namespace dqsd::io
