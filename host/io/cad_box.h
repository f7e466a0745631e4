#pragma once
// The geometry of Scan2CAD ground truth (docs/data.md, "Scan2CAD"): a "trs" as a 4x4 matrix, and
// the upright, yaw-oriented box of a CAD model's bounding box once the model is placed in the
// world. ShapeNet models are y-up and face along their z axis, so the object frame of a box
// (x depth, y width, z up; docs/files.md) is the model's (z, x, y).
#include <Eigen/Core>
#include <array>

#include "host/core/box3d.h"

namespace odam::io {

// T * R * S, as Scan2CAD's make_M_from_tqs: translation, unit quaternion [w, x, y, z] (it is
// normalised here) and per-axis scale.
Eigen::Matrix4d trs_matrix(const std::array<double, 3>& translation, const std::array<double, 4>& rotation_wxyz,
                           const std::array<double, 3>& scale);

struct CadBox {
  Box3D box;
  double tilt_deg = 0;  // angle between the model's up axis (its y) and world +z
};

// The box of half extents `bbox` (model axes, centred at the model origin: the released
// evaluation ignores the model's centre offset) under the affine map `model_to_world`. The
// world-vertical one of the three box axes becomes z; the yaw is the world heading of the
// axis after it in the cycle (depth, width, up), which is the model's depth axis when the model
// stands upright, wrapped into [0, pi). Sizes are the box's own extents, so a small tilt keeps
// them and is dropped.
CadBox upright_box(const Eigen::Matrix4d& model_to_world, const std::array<double, 3>& bbox);

}  // namespace odam::io
