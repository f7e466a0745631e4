// The pictures of odam run: projected box edges land where the pinhole model puts them, the
// top-down plot fills footprints with the class colour, and images round-trip through files.
#include "host/pipeline/drawing.h"
#include "host/io/image.h"

#include <gtest/gtest.h>

#include "host/core/class_colors.h"
#include "host/core/error.h"
#include "tests/support/scratch_dir.h"

namespace odam::pipeline {
namespace {

io::RgbImage black(uint32_t w, uint32_t h) { return {h, w, std::vector<uint8_t>(size_t(w) * h * 3, 0)}; }

Rgb pixel(const io::RgbImage& im, int x, int y) {
  const size_t i = (size_t(y) * im.width + size_t(x)) * 3;
  return {im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]};
}

TEST(Drawing, BoxEdgesLandWhereThePinholePutsThem) {
  // Camera at the origin looking down +z (T_wc = I); a 1 m cube 4 m ahead. Its near face
  // (z = 3.5) spans x, y in [-0.5, 0.5]: with f = 350 and c = (160, 120) that is 50 px either
  // side of the centre, so its top edge is the row y = 70 from x = 110 to 210.
  io::RgbImage im = black(320, 240);
  Eigen::Matrix3d k;
  k << 350, 0, 160, 0, 350, 120, 0, 0, 1;
  const ObjectView cube{{{0, 0, 4}, {1, 1, 1}, 0}, 5, 1};
  draw_boxes(im, std::span(&cube, 1), k, Eigen::Matrix4d::Identity());
  EXPECT_EQ(pixel(im, 160, 70), odam::class_color(5));   // top edge of the near face
  EXPECT_EQ(pixel(im, 160, 170), odam::class_color(5));  // bottom edge
  EXPECT_EQ(pixel(im, 110, 120), odam::class_color(5));  // left edge
  EXPECT_EQ(pixel(im, 160, 120), (Rgb{0, 0, 0}));        // the face's inside stays untouched
  EXPECT_EQ(pixel(im, 20, 220), (Rgb{0, 0, 0}));
}

TEST(Drawing, BoxBehindTheCameraDrawsNothing) {
  io::RgbImage im = black(64, 48);
  const ObjectView behind{{{0, 0, -3}, {1, 1, 1}, 0.3}, 1, 2};
  draw_boxes(im, std::span(&behind, 1), Eigen::Matrix3d::Identity() * 50, Eigen::Matrix4d::Identity());
  for (uint8_t v : im.rgb) ASSERT_EQ(v, 0);
}

TEST(Drawing, TopdownFillsFootprintsInTheClassColour) {
  // Two 1 m squares 3 m apart: each centre pixel carries its class colour, the midpoint is
  // background (white or grid grey).
  const std::vector<ObjectView> objects = {{{{0, 0, 0.5}, {1, 1, 1}, 0}, 1, 1}, {{{3, 0, 0.5}, {1, 1, 1}, 0}, 6, 2}};
  const io::RgbImage im = draw_topdown({objects, {}, {}}, 500);
  // Extent 4.5 m (x) by 2 m (y) after the 0.5 m margins; the longer side maps to 499 px.
  const double scale = 499 / 5.0;
  const auto at = [&](double x, double y) {
    return pixel(im, int(std::lround((x + 1.0) * scale)), int(std::lround((1.0 - y) * scale)));
  };
  EXPECT_EQ(at(0.2, 0.2), odam::class_color(1));
  EXPECT_EQ(at(3.2, -0.2), odam::class_color(6));
  const Rgb gap = at(1.6, 0.3);
  EXPECT_GE(gap[0], 220);
}

// Issue 26: an object 1e8 m away (or a camera 1e16 m away) once drew a line per metre. The grid
// coarsens by powers of ten until its lines are at least 8 px apart.
TEST(Drawing, TopdownGridIsBoundedByThePicture) {
  const std::vector<ObjectView> objects = {{{{0, 0, 0.5}, {1, 1, 1}, 0}, 1, 1},
                                           {{{1e8, 0, 0.5}, {1, 1, 1}, 0}, 6, 2},
                                           {{{0, 1e8, 0.5}, {1, 1, 1}, 0}, 6, 3}};
  const io::RgbImage im = draw_topdown({objects, {}, {}}, 800);
  ASSERT_EQ(im.width, 800u);
  // 1e8 + 2 m on 799 px is 7.99 px per 1e6 m, so the lines fall every 1e7 m, 79.9 px apart: 11
  // of them across row 40, which lies between two horizontal lines and away from the objects.
  std::vector<int> grey;
  for (int x = 0; x < int(im.width); ++x)
    if (pixel(im, x, 40) == (Rgb{225, 225, 225})) grey.push_back(x);
  ASSERT_EQ(grey.size(), 11u);
  for (size_t i = 1; i < grey.size(); ++i) {
    EXPECT_GE(grey[i] - grey[i - 1], 79) << grey[i];
    EXPECT_LE(grey[i] - grey[i - 1], 80) << grey[i];
  }
  const std::vector<Eigen::Vector3d> path = {{0, 0, 1}, {1e16, 0, 1}};
  EXPECT_GE(draw_topdown({objects, {}, path}, 800).width, 799u);  // drawn, in a moment
}

class DrawingFiles : public test::ScratchDirTest {};

TEST_F(DrawingFiles, PngRoundTripsAndBadNamesAreRejected) {
  io::RgbImage im = black(8, 4);
  im.rgb[3] = 200;  // pixel (1, 0), red
  io::write_image(dir() / "a.png", im);
  const io::RgbImage back = io::load_rgb(dir() / "a.png");
  EXPECT_EQ(back.rgb, im.rgb);
  EXPECT_THROW(io::write_image(dir() / "a.bmpx", im), Error);
}

}  // namespace
}  // namespace odam::pipeline
