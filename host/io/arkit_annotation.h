#pragma once
// ARKitScenes' <video_id>_3dod_annotation.json as ground truth (docs/data.md, "ARKitScenes"):
// {"data": [{"label", "uid", "segments": {"obbAligned": {"centroid": [3], "axesLengths": [3],
// "normalizedAxes": [9]}}}], ...}, in the capture's world (z up, metres). normalizedAxes is a
// 3x3 matrix, row-major, whose row i is the world direction of the box axis along which the box
// is axesLengths[i] long (the released compute_box_3d turns the corners by its transpose).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "host/core/box3d.h"

namespace odam::io {

// The odam class of an ARKitScenes label, spelled as the released taxonomy spells it after
// ' ', '-' and '/' become '_': tv_monitor -> display, table, bathtub, sofa, chair, cabinet, and
// shelf -> bookshelf; -1 for the others (refrigerator, stove, bed, sink, washer, toilet, oven,
// dishwasher, fireplace, stool, and labels outside the taxonomy).
int class_of_arkit_label(std::string_view label);

struct ArkitBox {
  int class_id = -1;
  Box3D box;            // upright, in the box convention of docs/files.md
  double tilt_deg = 0;  // the box's third axis against world +z, which the dataset keeps vertical
  std::string label, uid;
};

struct ArkitAnnotation {
  std::vector<ArkitBox> boxes;  // in file order
  size_t other_labels = 0;      // boxes skipped for a label without an odam class
};

// Throws Error naming the file and the key (e.g. "<file>: data[2].segments.obbAligned.axesLengths:
// expected 3 numbers") on a malformed or truncated file, a centre beyond 1e5 m, a length that
// is not in (0, 1e3] m, or axes that are not orthonormal.
ArkitAnnotation read_arkit_annotation(const std::filesystem::path& path);

}  // namespace odam::io
