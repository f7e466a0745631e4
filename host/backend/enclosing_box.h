#pragma once
// The minimum yaw-oriented box around a super-quadric, as the released code reports it: its z
// extent is the surface's z range, and its footprint is the minimum-area rectangle among those
// aligned with an edge of the footprint's convex hull (the minimum-area rectangle has a side on
// the hull). The box is turned to the one of its four equivalent yaws nearest the object's.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "host/core/box3d.h"
#include "host/core/superquadric.h"

namespace odam::backend {

// Convex hull of 2D points, counter-clockwise, without repeated or collinear points.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

// The box of world points; `yaw_hint` picks among the four equivalent yaws and wins ties within
// 1% of the area (so that a round footprint, or sampling noise in the hull, does not turn the box).
Box3D enclosing_box(std::span<const Eigen::Vector3d> points, double yaw_hint);

// The box of the super-quadric: of its equator's section (4096 equal-distance points) and axis
// tips when it is upright, of a dense equal-distance grid and the tips when it is tilted.
Box3D enclosing_box(const SuperQuadric& q);

}  // namespace odam::backend
