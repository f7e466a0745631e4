#include "host/io/image_header.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include "host/core/error.h"

namespace odam::io {
namespace {

class HeaderReader {
 public:
  explicit HeaderReader(const std::filesystem::path& path) : path_(path), in_(path, std::ios::binary) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) || !in_) throw Error(path.string() + ": no such image file");
  }
  std::uint32_t byte() {
    const int c = in_.get();
    if (c == std::char_traits<char>::eof()) fail("the file ends inside its header (truncated image?)");
    return static_cast<std::uint32_t>(c);
  }
  std::uint32_t big_endian(int n) {
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | byte();
    return v;
  }
  void skip(std::uint32_t n) {
    in_.seekg(n, std::ios::cur);
    if (!in_) fail("the file ends inside its header (truncated image?)");
  }
  // Whether the file's last `n` bytes hold `marker`.
  bool ends_with_marker(std::string_view marker, std::streamoff n) {
    in_.clear();
    in_.seekg(0, std::ios::end);
    const std::streamoff size = in_.tellg();
    in_.seekg(std::max<std::streamoff>(0, size - n));
    const std::string tail((std::istreambuf_iterator<char>(in_)), std::istreambuf_iterator<char>());
    return tail.find(marker) != std::string::npos;
  }
  [[noreturn]] void fail(const std::string& why) const { throw Error(path_.string() + ": " + why); }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
};

// After the 8-byte signature, the first chunk is IHDR: length, type, width, height.
ImageSize png_size(HeaderReader& r) {
  if (r.big_endian(4) != 0x0D0A1A0Au) r.fail("not a PNG (broken signature)");  // the signature's second half
  r.big_endian(4);                                                             // the chunk length
  if (r.big_endian(4) != 0x49484452u) r.fail("not a PNG (the first chunk is not IHDR)");
  ImageSize s;
  s.width = r.big_endian(4);
  s.height = r.big_endian(4);
  return s;
}

// Markers until the first start-of-frame, whose payload is precision, height, width.
ImageSize jpeg_size(HeaderReader& r) {
  for (;;) {
    if (r.byte() != 0xFF) r.fail("not a JPEG (expected a marker)");
    std::uint32_t m = r.byte();
    while (m == 0xFF) m = r.byte();                       // fill bytes
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) continue;  // markers without a payload
    if (m == 0xD9 || m == 0xDA) r.fail("JPEG without a frame header before its image data");
    const std::uint32_t length = r.big_endian(2);
    if (length < 2) r.fail("not a JPEG (a marker segment shorter than its length field)");
    const bool start_of_frame = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
    if (!start_of_frame) {
      r.skip(length - 2);
      continue;
    }
    r.byte();  // sample precision
    ImageSize s;
    s.height = r.big_endian(2);
    s.width = r.big_endian(2);
    return s;
  }
}

}  // namespace

ImageSize read_image_header(const std::filesystem::path& path) {
  HeaderReader r(path);
  const std::uint32_t first = r.big_endian(2);
  ImageSize s;
  const bool png = first == 0x8950 && r.big_endian(2) == 0x4E47;  // "\x89PNG"
  if (png)
    s = png_size(r);
  else if (first == 0xFFD8)
    s = jpeg_size(r);
  else
    r.fail("not a PNG or JPEG image");
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  if (s.width == 0 || s.height == 0) r.fail("the header declares an empty " + size + " image");
  if (std::uint64_t{s.width} * s.height > kMaxImagePixels)
    r.fail("the header declares " + size + " pixels, more than the limit of " +
           std::to_string(kMaxImagePixels / 1'000'000) + " megapixels");
  // A cut-short file would decode with its missing rows grey, and a libjpeg warning on stderr. A
  // few writers pad after the end marker, hence the search in the last bytes.
  constexpr std::streamoff kTail = 64;
  if (png && !r.ends_with_marker("IEND", kTail)) r.fail("the file ends before its IEND chunk (truncated PNG?)");
  if (!png && !r.ends_with_marker("\xFF\xD9", kTail))
    r.fail("the file ends before its end-of-image marker (truncated JPEG?)");
  return s;
}

}  // namespace odam::io
