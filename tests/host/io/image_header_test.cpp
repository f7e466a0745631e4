// The size in a PNG's or JPEG's header against the size OpenCV wrote, and the refusals of what
// is not one, is cut short, or declares more pixels than the limit (issues 22 and 26).
#include "host/io/image_header.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "tests/host/io/builders.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

class ImageHeader : public test::ScratchDirTest {
 protected:
  std::filesystem::path image(const std::string& name, int width, int height, const std::vector<int>& params = {}) {
    const auto path = dir() / name;
    cv::imwrite(path.string(), cv::Mat(height, width, CV_8UC3, cv::Scalar(10, 200, 30)), params);
    return path;
  }
  std::filesystem::path bytes(const std::string& name, const test::Bytes& b) {
    return write(name, std::string(b.begin(), b.end()));
  }
  // A PNG signature and IHDR chunk declaring width x height (the rest of the file missing).
  static test::Bytes png_header(std::uint32_t width, std::uint32_t height) {
    test::Bytes b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    for (const std::uint32_t v : {width, height})
      for (int s = 24; s >= 0; s -= 8) b.push_back(std::uint8_t(v >> s));
    b.insert(b.end(), {8, 2, 0, 0, 0});
    return b;
  }
};

TEST_F(ImageHeader, ReadsTheSizeOpenCvWrote) {
  for (const auto& [name, params] :
       std::vector<std::pair<std::string, std::vector<int>>>{{"a.png", {}},
                                                             {"a.jpg", {}},
                                                             {"progressive.jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1}},
                                                             {"b.jpeg", {cv::IMWRITE_JPEG_QUALITY, 20}}}) {
    const ImageSize s = read_image_header(image(name, 37, 21, params));
    EXPECT_EQ(s.width, 37u) << name;
    EXPECT_EQ(s.height, 21u) << name;
  }
}

TEST_F(ImageHeader, RefusesHugeTruncatedAndForeignFiles) {
  const auto error = [](const std::filesystem::path& p) { return test::error_of([&] { read_image_header(p); }); };
  const auto huge = bytes("huge.png", png_header(100000, 100000));
  EXPECT_EQ(error(huge),
            huge.string() + ": the header declares 100000x100000 pixels, more than the limit of 64 megapixels");
  const auto big = bytes("big.png", png_header(20000, 20000));
  EXPECT_NE(error(big).find("declares 20000x20000 pixels"), std::string::npos);
  test::Bytes fine = png_header(8000, 8000);  // 64 M, the limit
  fine.insert(fine.end(), {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82});
  EXPECT_EQ(read_image_header(bytes("fine.png", fine)).width, 8000u);
  const auto empty = bytes("empty.png", png_header(0, 10));
  EXPECT_EQ(error(empty), empty.string() + ": the header declares an empty 0x10 image");

  const auto text = write("x.jpg", "x\n");
  EXPECT_EQ(error(text), text.string() + ": not a PNG or JPEG image");
  const test::Bytes jpeg = io::read_file(image("whole.jpg", 16, 16));
  const auto cut = bytes("cut.jpg", test::Bytes(jpeg.begin(), jpeg.begin() + 30));
  EXPECT_EQ(error(cut), cut.string() + ": the file ends inside its header (truncated image?)");
  const test::Bytes png = png_header(4, 4);
  const auto cut_png = bytes("cut.png", test::Bytes(png.begin(), png.begin() + 18));
  EXPECT_EQ(error(cut_png), cut_png.string() + ": the file ends inside its header (truncated image?)");
  EXPECT_EQ(error(dir() / "none.png"), (dir() / "none.png").string() + ": no such image file");
}

// A frame cut short after its header once decoded with its missing rows grey; it is refused from
// its missing end marker. Padding after the marker is accepted.
TEST_F(ImageHeader, RefusesFilesCutBeforeTheirEndMarker) {
  const auto error = [](const std::filesystem::path& p) { return test::error_of([&] { read_image_header(p); }); };
  const test::Bytes jpeg = io::read_file(image("whole.jpg", 64, 64)), png = io::read_file(image("whole.png", 64, 64));
  const auto cut = bytes("cut.jpg", test::Bytes(jpeg.begin(), jpeg.end() - 40));
  EXPECT_EQ(error(cut), cut.string() + ": the file ends before its end-of-image marker (truncated JPEG?)");
  const auto cut_png = bytes("cut.png", test::Bytes(png.begin(), png.end() - 12));
  EXPECT_EQ(error(cut_png), cut_png.string() + ": the file ends before its IEND chunk (truncated PNG?)");
  test::Bytes padded = jpeg;
  padded.resize(padded.size() + 16, 0);
  EXPECT_EQ(read_image_header(bytes("padded.jpg", padded)).width, 64u);
}

}  // namespace
}  // namespace odam::io
