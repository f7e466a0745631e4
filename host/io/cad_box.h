#pragma once
// The geometry of Scan2CAD ground truth (docs/data.md, "Scan2CAD"): a "trs" as a 4x4 matrix, and
// the upright, yaw-oriented box of a CAD model's bounding box once the model is placed in the
// world. ShapeNet models are y-up and face along their z axis, so the object frame of a box
// (x depth, y width, z up; docs/files.md) is the model's (z, x, y).
#include <Eigen/Core>
#include <array>

#include "host/io/upright_box.h"

namespace odam::io {

// T * R * S, as Scan2CAD's make_M_from_tqs: translation, unit quaternion [w, x, y, z] (it is
// normalised here) and per-axis scale.
Eigen::Matrix4d trs_matrix(const std::array<double, 3>& translation, const std::array<double, 4>& rotation_wxyz,
                           const std::array<double, 3>& scale);

// The box of half extents `bbox` (model axes, centred at the model origin: the released
// evaluation ignores the model's centre offset) under the affine map `model_to_world`, stood
// upright by upright_box_of_axes: its yaw is the heading of the model's depth axis when the model
// stands upright, and tilt_deg the angle of the model's up axis (its y) from world +z.
UprightBox upright_box(const Eigen::Matrix4d& model_to_world, const std::array<double, 3>& bbox);

}  // namespace odam::io
