#pragma once
// ODAM's 79-value observations and the one place each that turns a track's history into the
// fixed window the fuser reads and a frame's detections into the fixed rows the matcher reads
// (tools/python/odam_associator.py's window_tracks and collate_detections are the other side).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace odam::associator {

// [frame_id, class, x1, y1, x2, y2 (normalised), dim(3), t_co(3), sin(yaw_co), cos(yaw_co), score, code(64)]
constexpr uint32_t kObsDim = 79;
constexpr uint32_t kWindow = 100;        // observations of a track the fuser sees
constexpr uint32_t kMaxDetections = 30;  // detection rows of the matcher, as the released _collater pads them
constexpr float kPad = -1.0f;            // every value of a padding row, frame id included

using Observation = std::array<float, kObsDim>;
using Track = std::vector<Observation>;  // oldest first

// One observation's values before they become a row: the box already normalised by the image
// size, the centre and yaw in the frame of the camera the row is expressed in.
struct ObservationValues {
  double frame = 0, class_id = 0;
  std::array<double, 4> box{};
  std::array<double, 3> dims{}, t_co{};
  double yaw_co = 0, score = 0;
};

// The row, in the order above; the 64 code values stay kPad, as released.
Observation observation_row(const ObservationValues& v);

// [tracks, kWindow, kObsDim]: each track's last kWindow observations, then kPad rows when it
// has fewer. Where the padding goes does not matter: the fuser knows no position besides the
// frame id, and the pool averages.
std::vector<float> window_tracks(std::span<const Track> tracks);

// [kMaxDetections, kObsDim]: the first kMaxDetections detections, then kPad rows. The padding
// rows go through every layer unmasked, as released, so they change the real rows' outputs.
std::vector<float> collate_detections(std::span<const Observation> detections);

}  // namespace odam::associator
