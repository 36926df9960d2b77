// Route pictures: both files are produced, valid and not blank.
#include "dqsd/io/route_picture.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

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

}  // namespace
}  // namespace dqsd::io
