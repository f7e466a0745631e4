#pragma once
// Annotation error on the ground truth a map is scored against (issue 20's benchmark with the
// errors of real data): Scan2CAD's boxes are hand-aligned CAD models, off their objects by 5-10 cm,
// a few degrees of yaw and a few percent of scale. Scoring an exact map against perturbed boxes
// shows how much of a score such annotations can cost, and which settings hold up under it.
#include <cstdint>
#include <vector>

#include "host/eval/protocol.h"

namespace odam::eval {

struct AnnotationNoise {
  double center_m = 0;  // sigma of each centre coordinate, metres
  double yaw_deg = 0;   // sigma of the yaw, degrees
  double size_rel = 0;  // sigma of the relative error of each size
  uint64_t seed = 0;
};

// Each box gets its own draws, keyed by the seed, its scene and its index within the scene, so
// a scene's boxes do not depend on which other scenes are scored with it. Sizes are multiplied by
// max(0.1, 1 + N(0, size_rel^2)); the yaw is wrapped into [0, pi).
void perturb(std::vector<GroundTruth>& gt, const AnnotationNoise& noise);

}  // namespace odam::eval
