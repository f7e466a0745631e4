#pragma once
// The detections file (docs/files.md): external per-frame detections for `odam run
// --detections`, written by `odam oracle`. Malformed files throw Error naming the file and
// the key, e.g. "dets.json: frames[3].detections[0].box: expected 4 numbers".
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "host/core/detection.h"

namespace odam::io {

// A file with 3D detections says which camera azimuth its yaws use: "azimuth": "forward", the
// released one (host/mapping/tracks.h). Files without it are refused.
inline constexpr const char* kAzimuth = "forward";

struct FrameDetections {
  uint32_t frame = 0;
  // In file order. query is the index in the frame; without 3D attributes center, size and yaw
  // are 0; depth is center z.
  std::vector<Detection> detections;
  // Per detection: the ground-truth instance id (>= 1), or kNoInstance for a detection of
  // no object ("instance": 0 in the file) or when the file gives no ids.
  std::vector<int> instances;
};

struct DetectionsFile {
  uint32_t width = 0, height = 0;  // of the frames the boxes are in
  // Whether the detections carry center/size/yaw, and "instance". Either every detection of a
  // file has them or none has (a mixed file is an error), so the associator sees one kind of
  // input.
  bool has_3d = false;
  bool has_instances = false;
  std::vector<FrameDetections> frames;  // ascending frame id, each id once

  // The frame's detections, or nullptr when the file lists none for it.
  const FrameDetections* find(uint32_t frame) const;
};

DetectionsFile read_detections(const std::filesystem::path& path);

// Written to a temporary name and renamed. `meta`, when not null, is stored as "meta" (e.g.
// what made the file); readers ignore it. Throws Error when the instances of a frame do not
// line up with its detections.
void write_detections(const std::filesystem::path& path, const DetectionsFile& file,
                      const nlohmann::json& meta = nullptr);

}  // namespace odam::io
