#pragma once
// Fitting one object: an oriented super-quadric from its detected 2D boxes in many posed views,
// under the class scale prior, with Ceres (Levenberg-Marquardt). See docs/backend.md.
//
//   FitResult r = fit_object(class_id, average, views, camera, &prior, options);
//
// `average` is the detector's average for the object (mapping::estimate of its track: mean
// centre, mean size, the yaw's rotation average): the fit starts there unless `start` is given,
// and the prior pulls the size towards it. Objects with fewer than options.min_views usable
// views are not optimised and keep the average. Guard rails: a fit is kept only where it is
// finite, leaves the centre in front of the cameras and inside at least half of their images (or
// no worse than its start), and keeps the size within a factor of two of the average
// (Rejection); otherwise the object keeps its start.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

#include "host/backend/fit_options.h"
#include "host/backend/scale_prior.h"
#include "host/core/box3d.h"
#include "host/core/camera.h"
#include "host/core/superquadric.h"
#include "host/mapping/tracks.h"

namespace odam::backend {

// One detection of the object: the camera pose (camera-to-world) and the box it was seen in.
struct View {
  Eigen::Matrix4d t_wc = Eigen::Matrix4d::Identity();
  std::array<double, 4> box{};  // x1, y1, x2, y2 px
  uint32_t frame = 0;
};

// Why a fit was not kept (the object keeps the shape it started from).
enum class Rejection {
  None,
  NotFinite,        // the solver left a NaN or an infinity
  BehindCamera,     // the centre is not in front of every camera that saw the object
  OutOfView,        // the centre projects near the detected box in fewer than half of the views
  ImplausibleSize,  // an axis is more than twice or less than half the detections' average
};
std::string_view name(Rejection r);

struct FitResult {
  SuperQuadric shape;
  Box3D box;                             // the minimum yaw-oriented box around the shape (enclosing_box.h)
  int usable_views = 0;                  // views that keep at least one box side
  bool optimised = false;                // false: the start shape kept (too few usable views)
  int iterations = 0;                    // solver iterations run
  Rejection rejected = Rejection::None;  // not None: optimised is false and shape is the start
  // The box term's cost (robust loss applied; no prior, anchor or floor) at the start and at the
  // result, over the same views: what a refit with an extra term (the floor) gives up for it.
  // NaN when nothing was fitted.
  double start_box_cost = std::numeric_limits<double>::quiet_NaN();
  double box_cost = std::numeric_limits<double>::quiet_NaN();
};

// The sides of `box` that are object edges: not within `border` px of the image border.
std::array<bool, 4> kept_sides(const std::array<double, 4>& box, const CameraModel& cam, double border);

// A view the fit can use: finite pose and box, positive area and at least one kept side.
bool usable(const View& v, const CameraModel& cam, double border);

// The shape a fit starts from: centre, yaw and semi-axes (size / 2) of the average, with the
// representation's exponents (0.9, the released start, for the free super-quadric).
SuperQuadric initial_shape(const mapping::TrackEstimate& average, Representation r);

// cam.k must be upper triangular with k(2, 2) == 1. `prior` may be null (or not cover the
// class): then no prior term. Never throws on degenerate views: they are left out.
FitResult fit_object(uint32_t class_id, const mapping::TrackEstimate& average, std::span<const View> views,
                     const CameraModel& cam, const ScalePrior* prior, const FitOptions& options,
                     const SuperQuadric* start = nullptr);

}  // namespace odam::backend
