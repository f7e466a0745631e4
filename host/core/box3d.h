#pragma once
// Upright boxes turned about world +z, and their exact 3D IoU as the Scan2CAD benchmark computes
// it: the two footprint rectangles intersected by Sutherland-Hodgman clipping, times the overlap
// of the z ranges.
#include <array>

namespace odam {

struct Box3D {
  std::array<double, 3> center{};
  std::array<double, 3> size{};  // full extents along the box's own x, y (turned by yaw) and z
  double yaw = 0;                // radians about world +z
};

double volume(const Box3D& b);

// The area shared by the two footprints (the boxes' xy rectangles).
double footprint_overlap(const Box3D& a, const Box3D& b);

// Intersection over union of the two volumes, in [0,1]. A box of zero (or non-finite) volume
// has IoU 0 with everything, itself included.
double iou(const Box3D& a, const Box3D& b);

}  // namespace odam
