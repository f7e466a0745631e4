#pragma once
// ScanNet's .sens stream (SensReader's sensorData.h, version 4), read in place: the header, then
// an index of the frames made by one pass over their fixed-size headers that seeks past the
// images, so that a frame's colour bytes are read from disk only when asked for. Nothing is
// exported. Layout, little-endian:
//   uint32 version (4); uint64 n, char[n] sensor name;
//   float[16] intrinsic_color, extrinsic_color, intrinsic_depth, extrinsic_depth (row-major 4x4);
//   int32 colour compression (-1 unknown, 0 raw, 1 PNG, 2 JPEG), int32 depth compression (-1
//   unknown, 0 raw ushort, 1 zlib ushort, 2 occi ushort); uint32 colour width, height, depth
//   width, height; float depth shift; uint64 frame count;
//   per frame: float[16] camera_to_world, uint64 colour and depth timestamps, uint64 colour and
//   depth byte counts, then the colour bytes and the depth bytes.
// (IMU frames may follow; odam does not read them.)
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace odam::io {

struct SensHeader {
  std::string sensor;
  Eigen::Matrix4d intrinsic_color, extrinsic_color, intrinsic_depth, extrinsic_depth;
  int32_t color_compression = -1, depth_compression = -1;
  uint32_t color_width = 0, color_height = 0, depth_width = 0, depth_height = 0;
  float depth_shift = 0;
};

struct SensFrame {
  Eigen::Matrix4d camera_to_world;  // inf entries mark a lost pose, as in ScanNet's exports
  uint64_t timestamp_color = 0, timestamp_depth = 0;
  uint64_t color_offset = 0, color_size = 0;  // where the compressed colour image lies in the file
  uint64_t depth_offset = 0, depth_size = 0;
};

class SensFile {
 public:
  // Throws Error naming the file on another version, a colour compression other than JPEG
  // or PNG, or a file that ends inside the header or a frame.
  explicit SensFile(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  const SensHeader& header() const { return header_; }
  std::span<const SensFrame> frames() const { return frames_; }

  // Frame k's compressed colour image (JPEG or PNG bytes), read from the file now.
  std::vector<uint8_t> color_bytes(size_t k) const;

 private:
  std::filesystem::path path_;
  SensHeader header_;
  std::vector<SensFrame> frames_;
};

}  // namespace odam::io
