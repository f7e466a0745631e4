#pragma once
// Which sides of a detection something in front may have cut short: a detection of the same
// frame that is nearer the camera and whose box reaches across the side. A modal box (the visible
// extent) ends where an occluder begins, so such a side is a lower bound on the object's extent,
// not its edge (docs/backend.md, "Occluded sides").
//
//   const FrameOccluders occluders(store.tracks(), poses);
//   std::vector<View> views = track_views(track, poses, &occluders);  // View::occluded filled
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "host/core/camera.h"
#include "host/mapping/tracks.h"

namespace odam::backend {

class FramePoses;

struct OccluderRule {
  double tolerance_px = 8;   // an occluder may start this far inside the side and still cover it
  double min_overlap = 0.3;  // of the side's length that the occluder's box must span
  double min_gap = 0.1;      // m: the occluder's centre is at least this much nearer the camera
};

// The rule for a camera's images: the tolerance 2.5 % of the image's larger side (8 px at 320x240,
// where the rule was chosen; a detector's box edges err in proportion to the image).
OccluderRule occluder_rule(const CameraModel& cam);

// A detection as an occluder: its box and the camera depth of its 3D centre.
struct Occluder {
  std::array<double, 4> box{};  // x1, y1, x2, y2 px
  double depth = 0;             // m
};

// The sides (x1, y1, x2, y2) of `box`, at camera depth `depth`, that one of `others` covers: nearer
// by rule.min_gap, starting within rule.tolerance_px of the side or before it and reaching at least
// rule.tolerance_px beyond it, along at least rule.min_overlap of the side.
std::array<bool, 4> covered_sides(const std::array<double, 4>& box, double depth, std::span<const Occluder> others,
                                  const OccluderRule& rule = {});

// Every observation of `tracks` as an occluder of the others in its frame.
class FrameOccluders {
 public:
  // Observations of frames without a pose in `poses` are left out.
  FrameOccluders(std::span<const mapping::MapTrack> tracks, const FramePoses& poses, OccluderRule rule = {});

  // The sides of `o` that another observation of its frame covers (all false without a pose).
  std::array<bool, 4> covered(const mapping::WorldObservation& o, const Eigen::Matrix4d& t_wc) const;

 private:
  OccluderRule rule_;
  std::map<uint32_t, std::vector<Occluder>> frames_;
};

// The camera depth of a world point seen from camera-to-world pose t_wc.
double camera_depth(const std::array<double, 3>& t_wo, const Eigen::Matrix4d& t_wc);

}  // namespace odam::backend
