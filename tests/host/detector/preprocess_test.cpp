#include "host/detector/preprocess.h"

#include <gtest/gtest.h>

#include <fstream>

#include "host/core/error.h"
#include "host/io/image.h"
#include "host/io/intrinsics.h"

namespace odam::detector {
namespace {

TEST(DetectorPreprocess, ResizeRuleOfDetr) {
  const InputSize scannet = resized_size(968, 1296, 800, 1333);
  EXPECT_EQ(scannet.height, 800u);
  EXPECT_EQ(scannet.width, 1071u);  // int(800 * 1296 / 968)
  const InputSize portrait = resized_size(1296, 968, 800, 1333);
  EXPECT_EQ(portrait.height, 1071u);
  EXPECT_EQ(portrait.width, 800u);
  // 2000x500: 800 on the short side would make the long one 3200 > 1333, so the short side
  // becomes round(1333 * 500 / 2000) = 333 and the long one int(333 * 4) = 1332.
  const InputSize wide = resized_size(500, 2000, 800, 1333);
  EXPECT_EQ(wide.height, 333u);
  EXPECT_EQ(wide.width, 1332u);
  const InputSize same = resized_size(256, 341, 256, 1333);
  EXPECT_EQ(same.height, 256u);
  EXPECT_EQ(same.width, 341u);
}

TEST(DetectorPreprocess, NormalisesRgbWithTheImagenetStatisticsWithoutResampling) {
  io::RgbImage img;
  img.height = 1, img.width = 2;
  img.rgb = {255, 0, 128, 10, 20, 30};
  const NetworkInput in = preprocess(img, 1, 1333);
  ASSERT_EQ(in.height, 1u);
  ASSERT_EQ(in.width, 2u);
  ASSERT_EQ(in.nhwc.size(), 8u);
  EXPECT_FLOAT_EQ(in.nhwc[0], (1.0f - 0.485f) / 0.229f);
  EXPECT_FLOAT_EQ(in.nhwc[1], (0.0f - 0.456f) / 0.224f);
  EXPECT_FLOAT_EQ(in.nhwc[2], (128 / 255.0f - 0.406f) / 0.225f);
  EXPECT_EQ(in.nhwc[3], 0.0f);
  EXPECT_FLOAT_EQ(in.nhwc[4], (10 / 255.0f - 0.485f) / 0.229f);
}

TEST(DetectorPreprocess, ResizesWhenTheSizeDiffers) {
  io::RgbImage img;
  img.height = 4, img.width = 8;
  img.rgb.assign(4 * 8 * 3, 100);
  const NetworkInput in = preprocess(img, 2, 1333);
  EXPECT_EQ(in.height, 2u);
  EXPECT_EQ(in.width, 4u);
  EXPECT_FLOAT_EQ(in.nhwc[4 * 3 + 1], (100 / 255.0f - 0.456f) / 0.224f) << "a flat image stays flat";
}

TEST(DetectorPreprocess, UnreadableImagesAreOneLineErrors) {
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_THROW(io::load_rgb(dir / "odam_no_such_image.png"), Error);
  const auto junk = dir / "odam_junk_image.png";
  std::ofstream(junk) << "not a png";
  try {
    io::load_rgb(junk);
    FAIL() << "decoded junk";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("odam_junk_image.png"), std::string::npos) << e.what();
  }
}

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(DetectorIntrinsics, ReadsScannet4x4And3x3) {
  const auto k4 = io::read_intrinsics(
      write_text("odam_k4.txt",
                 "1170.187988 0.000000 647.750000 0.000000\n0.000000 1170.187988 483.750000 0.000000\n"
                 "0.000000 0.000000 1.000000 0.000000\n0.000000 0.000000 0.000000 1.000000\n"));
  EXPECT_DOUBLE_EQ(k4(0, 0), 1170.187988);
  EXPECT_DOUBLE_EQ(k4(0, 2), 647.75);
  EXPECT_DOUBLE_EQ(k4(1, 2), 483.75);
  const auto k3 = io::read_intrinsics(write_text("odam_k3.txt", "500 0 320 0 400 240 0 0 1"));
  EXPECT_DOUBLE_EQ(k3(1, 1), 400);
  EXPECT_THROW(io::read_intrinsics(write_text("odam_k_short.txt", "1 2 3")), Error);
  EXPECT_THROW(io::read_intrinsics(write_text("odam_k_word.txt", "500 0 320 0 400 x 0 0 1")), Error);
  EXPECT_THROW(io::read_intrinsics(write_text("odam_k_bad.txt", "0 0 320 0 400 240 0 0 1")), Error);
}

TEST(DetectorIntrinsics, DefaultIsScannetScaledToTheImage) {
  const auto k = io::default_intrinsics(648, 484);
  EXPECT_NEAR(k(0, 0), 1170.187988 / 2, 1e-9);
  EXPECT_NEAR(k(1, 2), 483.75 / 2, 1e-9);
}

}  // namespace
}  // namespace odam::detector
