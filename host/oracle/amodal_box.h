#pragma once
// The amodal 2D box of a ground-truth 3D box: the pixel bounds of its projection, the part
// behind the near plane cut away, clipped to the image. Unlike the modal box of the instance
// mask, it covers the occluded and the out-of-frame parts of the object, as the back-end's box
// term assumes (host/backend/box_cost.h compares the projected surface's bounds with it).
#include <Eigen/Core>
#include <array>
#include <optional>

#include "host/core/box3d.h"
#include "host/core/camera.h"
#include "host/mapping/tracks.h"

namespace odam::oracle {

inline constexpr double kAmodalNearPlane = 0.05;  // metres in front of the camera

// [x1, y1, x2, y2] in pixels; nullopt when no part of the box is in front of the near plane or
// the clipped box has no area inside the image. T_wc: camera-to-world.
std::optional<std::array<double, 4>> amodal_box(const Box3D& box, const Eigen::Matrix4d& t_wc,
                                                const CameraModel& camera);

}  // namespace odam::oracle
