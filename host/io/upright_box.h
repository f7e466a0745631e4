#pragma once
// The upright, yaw-oriented box (docs/files.md, "Conventions") of an oriented box in the world,
// for ground truth annotated as oriented boxes (Scan2CAD's placed CAD models, ARKitScenes'
// boxes): the box's axis nearest world +z becomes its up axis, and the tilt is dropped.
#include <Eigen/Core>
#include <array>

#include "host/core/box3d.h"

namespace odam::io {

struct UprightBox {
  Box3D box;
  double tilt_deg = 0;  // angle between the box's nominal up axis (axes[2]) and world +z
};

// The box's three axes in the world (`directions`, of any non-zero length) and its full extents
// along them, in the order (depth, width, up) the box would have standing upright. The
// world-vertical one of the three becomes z; the yaw is the world heading of the axis after it
// in the cycle (depth, width, up), wrapped into [0, pi). Sizes are the box's own extents, so a
// small tilt keeps them.
UprightBox upright_box_of_axes(const Eigen::Vector3d& center, const std::array<Eigen::Vector3d, 3>& directions,
                               const std::array<double, 3>& extents);

}  // namespace odam::io
