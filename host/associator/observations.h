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

// The same windows packed for the fuser without their padding (AssociatorOptions::packed):
// each track's last kWindow observations, then, when it has fewer, one kPad row standing for all
// kWindow - rows of its padding rows. That changes nothing but rounding: the padding rows of a
// track enter the fuser identical, and as the fuser sees no position they stay identical through
// every layer; a key counted w times in the softmax and a row weighted w in the pool are the w
// rows. Tracks follow each other in order.
struct PackedWindows {
  std::vector<float> rows;      // [row_count, kObsDim]
  std::vector<float> segments;  // [tracks, 2]: first row, rows (observations plus the padding row)
  std::vector<float> weights;   // [row_count]: 1 for an observation, the padding rows for a padding row
  uint32_t row_count() const { return uint32_t(weights.size()); }
};
PackedWindows pack_windows(std::span<const Track> tracks);

// [kMaxDetections, kObsDim]: the first kMaxDetections detections, then kPad rows. The padding
// rows go through every layer unmasked, as released, so they change the real rows' outputs.
std::vector<float> collate_detections(std::span<const Observation> detections);

}  // namespace odam::associator
