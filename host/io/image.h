#pragma once
// Colour images on disk: decoding any format OpenCV reads into 8-bit RGB, and writing one as
// .jpg (quality 90) or .png, atomically (host/io/atomic_file.h).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace odam::io {

struct RgbImage {
  uint32_t height = 0, width = 0;
  std::vector<uint8_t> rgb;  // height x width x 3, R first
};

// Decodes any format OpenCV reads (PNG, JPEG, ...); throws Error naming the file when it
// cannot. OpenCV's BGR order is turned into RGB.
RgbImage load_rgb(const std::filesystem::path& path);

// Throws Error naming the file when the extension is unknown or the write fails.
void write_image(const std::filesystem::path& path, const RgbImage& image);

}  // namespace odam::io
