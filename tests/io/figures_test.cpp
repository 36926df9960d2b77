// Figures: every file is produced, valid and not blank; one small figure against a golden image.
#include "dqsd/io/figures.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace dqsd::io {
namespace {

namespace fs = std::filesystem;

const DqsdModel& model() {
  static const DqsdModel m{ShipSubmodel(ship::preset("esso-osaka"))};
  return m;
}

fs::path temp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dqsd_figures_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t colour_count(cairo_surface_t* s) {
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  std::set<uint32_t> c;
  for (int y = 0; y < h; y += 2) {
    for (int x = 0; x < w; x += 2)
      c.insert(*reinterpret_cast<const uint32_t*>(d + y * stride + 4 * x));
  }
  return c.size();
}

TEST(Figures, EveryFigureIsWrittenAsValidNonBlankPngAndSvg) {
  const fs::path dir = temp("all");
  const auto stems = write_figures(model(), dir.string(), FigureOptions{0.5, true});
  ASSERT_EQ(stems.size(), 7u);
  for (const auto& stem : stems) {
    cairo_surface_t* png = cairo_image_surface_create_from_png((dir / (stem + ".png")).c_str());
    ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS) << stem;
    EXPECT_GT(colour_count(png), 15u) << stem << " looks blank";
    cairo_surface_destroy(png);
    std::ifstream svg(dir / (stem + ".svg"));
    std::stringstream ss;
    ss << svg.rdbuf();
    EXPECT_NE(ss.str().find("<svg"), std::string::npos) << stem;
    EXPECT_NE(ss.str().find("<path"), std::string::npos) << stem;
  }
  // Heat maps have many distinct colours (the colour map varies over the grid).
  cairo_surface_t* f1 = cairo_image_surface_create_from_png((dir / "figure1.png").c_str());
  EXPECT_GT(colour_count(f1), 200u);
  cairo_surface_destroy(f1);
}

TEST(Figures, ComparisonMatchesItsGoldenImage) {
  // Geometry only (no text, so fonts do not matter), at a quarter of the size. The golden image
  // was written by this code when the figure was checked by eye; regenerate it deliberately with
  // DQSD_UPDATE_GOLDEN=1 after an intended change.
  const fs::path dir = temp("golden");
  write_figure(model(), "comparison", dir.string(), FigureOptions{0.25, false});
  const std::string golden = DQSD_TEST_DATA "/golden_comparison.png";
  if (std::getenv("DQSD_UPDATE_GOLDEN"))
    fs::copy_file(dir / "comparison.png", golden, fs::copy_options::overwrite_existing);
  cairo_surface_t* a = cairo_image_surface_create_from_png((dir / "comparison.png").c_str());
  cairo_surface_t* b = cairo_image_surface_create_from_png(golden.c_str());
  ASSERT_EQ(cairo_surface_status(b), CAIRO_STATUS_SUCCESS) << golden;
  ASSERT_EQ(cairo_image_surface_get_width(a), cairo_image_surface_get_width(b));
  ASSERT_EQ(cairo_image_surface_get_height(a), cairo_image_surface_get_height(b));
  cairo_surface_flush(a);
  cairo_surface_flush(b);
  const int w = cairo_image_surface_get_width(a), h = cairo_image_surface_get_height(a);
  const int sa = cairo_image_surface_get_stride(a), sb = cairo_image_surface_get_stride(b);
  const unsigned char* da = cairo_image_surface_get_data(a);
  const unsigned char* db = cairo_image_surface_get_data(b);
  double diff = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < 4 * w; ++x) diff += std::abs(int(da[y * sa + x]) - int(db[y * sb + x]));
  }
  EXPECT_LT(diff / (4.0 * w * h), 0.5) << "mean absolute difference per channel (0-255)";
  cairo_surface_destroy(a);
  cairo_surface_destroy(b);
}

}  // namespace
}  // namespace dqsd::io
