#pragma once
// The pixel size a PNG or JPEG file declares, read from its header without decoding it: a
// 1 MB file can claim 20000x20000 pixels, which OpenCV would decode into gigabytes (or refuse
// with an exception) only after seconds of work.
#include <cstdint>
#include <filesystem>

namespace odam::io {

// Far above any camera odam maps from (ScanNet's colour frames are 1.25 megapixels), far below
// what would exhaust the memory of a laptop once decoded and resized.
inline constexpr std::uint64_t kMaxImagePixels = 64'000'000;

struct ImageSize {
  std::uint32_t width = 0, height = 0;
};

// The size in the header of a PNG (IHDR) or JPEG (its SOF marker). Throws Error naming the
// file when it is missing, neither a PNG nor a JPEG, cut short before the size, declares a zero
// size, declares more than kMaxImagePixels, or ends before its end marker (PNG IEND, JPEG EOI).
ImageSize read_image_header(const std::filesystem::path& path);

}  // namespace odam::io
