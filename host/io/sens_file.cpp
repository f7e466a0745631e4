#include "host/io/sens_file.h"

#include <bit>
#include <fstream>

#include "host/core/error.h"

namespace odam::io {
namespace {

static_assert(std::endian::native == std::endian::little, ".sens is read in host byte order");

// Reads from the stream, or fails naming the file and what was being read.
class Reader {
 public:
  Reader(std::ifstream& in, const std::filesystem::path& path) : in_(in), path_(path) {}
  template <typename T>
  T value(const std::string& what) {
    T v{};
    bytes(&v, sizeof v, what);
    return v;
  }
  Eigen::Matrix4d matrix(const std::string& what) {
    float m[16];
    bytes(m, sizeof m, what);
    Eigen::Matrix4d out;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out(r, c) = m[4 * r + c];
    return out;
  }
  void bytes(void* to, size_t n, const std::string& what) {
    if (!in_.read(static_cast<char*>(to), std::streamsize(n)))
      throw Error(path_.string() + ": the file ends inside " + what + " (truncated?)");
  }

 private:
  std::ifstream& in_;
  const std::filesystem::path& path_;
};

}  // namespace

SensFile::SensFile(const std::filesystem::path& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open the .sens file");
  const uint64_t file_size = std::filesystem::file_size(path);
  Reader r(in, path);
  const uint32_t version = r.value<uint32_t>("the version");
  if (version != 4) throw Error(path.string() + ": .sens version " + std::to_string(version) + ", expected 4");
  const uint64_t name_size = r.value<uint64_t>("the sensor name");
  if (name_size > 4096)
    throw Error(path.string() + ": a sensor name of " + std::to_string(name_size) + " bytes, expected at most 4096");
  header_.sensor.resize(name_size);
  r.bytes(header_.sensor.data(), name_size, "the sensor name");
  header_.intrinsic_color = r.matrix("the colour intrinsics");
  header_.extrinsic_color = r.matrix("the colour extrinsics");
  header_.intrinsic_depth = r.matrix("the depth intrinsics");
  header_.extrinsic_depth = r.matrix("the depth extrinsics");
  header_.color_compression = r.value<int32_t>("the colour compression");
  header_.depth_compression = r.value<int32_t>("the depth compression");
  header_.color_width = r.value<uint32_t>("the colour width");
  header_.color_height = r.value<uint32_t>("the colour height");
  header_.depth_width = r.value<uint32_t>("the depth width");
  header_.depth_height = r.value<uint32_t>("the depth height");
  header_.depth_shift = r.value<float>("the depth shift");
  if (header_.color_compression != 1 && header_.color_compression != 2)
    throw Error(path.string() + ": colour compression " + std::to_string(header_.color_compression) +
                ", expected 1 (PNG) or 2 (JPEG)");
  const uint64_t count = r.value<uint64_t>("the frame count");
  // Each frame takes at least its 96-byte header: a larger count is a broken file.
  if (count > file_size / 96)
    throw Error(path.string() + ": " + std::to_string(count) + " frames do not fit in " + std::to_string(file_size) +
                " bytes");
  frames_.reserve(count);
  for (uint64_t k = 0; k < count; ++k) {
    const std::string what = "frame " + std::to_string(k);
    SensFrame f;
    f.camera_to_world = r.matrix(what);
    f.timestamp_color = r.value<uint64_t>(what);
    f.timestamp_depth = r.value<uint64_t>(what);
    f.color_size = r.value<uint64_t>(what);
    f.depth_size = r.value<uint64_t>(what);
    f.color_offset = uint64_t(in.tellg());
    f.depth_offset = f.color_offset + f.color_size;
    if (f.color_size > file_size || f.depth_size > file_size || f.depth_offset + f.depth_size > file_size)
      throw Error(path.string() + ": the file ends inside " + what + "'s images (truncated?)");
    in.seekg(std::streamoff(f.depth_offset + f.depth_size));
    frames_.push_back(f);
  }
}

std::vector<uint8_t> SensFile::color_bytes(size_t k) const {
  const SensFrame& f = frames_.at(k);
  std::ifstream in(path_, std::ios::binary);
  std::vector<uint8_t> out(f.color_size);
  if (!in.seekg(std::streamoff(f.color_offset)) ||
      !in.read(reinterpret_cast<char*>(out.data()), std::streamsize(out.size())))
    throw Error(path_.string() + ": cannot read frame " + std::to_string(k) + "'s colour image");
  return out;
}

}  // namespace odam::io
