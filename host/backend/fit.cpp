#include "host/backend/fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "host/backend/box_cost.h"
#include "host/backend/cuboid_cost.h"
#include "host/backend/enclosing_box.h"
#include "host/backend/prior_cost.h"
#include "host/core/camera.h"
#include "host/core/sampling.h"

namespace odam::backend {
namespace {

constexpr double kMinAxis = 0.01;  // m: semi-axes stay above 1 cm
constexpr double kMaxAxis = 10;    // m

Eigen::Vector2d representation_epsilon(Representation r) {
  switch (r) {
    case Representation::Cuboid:
    case Representation::RoundedCuboid: return {kMinEpsilon, kMinEpsilon};
    case Representation::Ellipsoid: return {1, 1};
    case Representation::SuperQuadric: break;
  }
  return {0.9, 0.9};
}

bool finite(const std::array<double, 4>& b) {
  return std::isfinite(b[0]) && std::isfinite(b[1]) && std::isfinite(b[2]) && std::isfinite(b[3]);
}

bool finite(const SuperQuadric& q) {
  return q.center.allFinite() && q.rotation.allFinite() && q.axes.allFinite() && q.epsilon.allFinite();
}

template <typename Cost, int kRotationSize>
ceres::CostFunction* autodiff(Cost* f) {
  const int residuals = f->num_residuals();
  return new ceres::AutoDiffCostFunction<Cost, ceres::DYNAMIC, 3, kRotationSize, 3, 2>(f, residuals);
}

// The exact cuboid's corners, or the surface samples of the other representations.
template <int kRotationSize>
ceres::CostFunction* box_cost(Representation r, std::vector<SurfaceAngle> angles, std::vector<ViewGeometry> views,
                              const Eigen::Matrix3d& k, SideLoss loss, double min_depth) {
  if (r == Representation::Cuboid)
    return autodiff<CuboidSidesCost<kRotationSize>, kRotationSize>(
        new CuboidSidesCost<kRotationSize>(std::move(views), k, loss, min_depth));
  return autodiff<BoxSidesCost<kRotationSize>, kRotationSize>(
      new BoxSidesCost<kRotationSize>(std::move(angles), std::move(views), k, loss, min_depth));
}

// A fitted size more than this factor from the detections' average on any axis is implausible:
// the detector's sizes are off by 20-30 % (docs/backend.md), a fit that doubles or halves one
// has lost the object.
constexpr double kImplausibleFactor = 2;

struct ViewCoverage {
  int behind = 0, inside = 0;  // views with the centre behind the near plane; projecting near the detection
};

ViewCoverage coverage(const Eigen::Vector3d& center, std::span<const ViewGeometry> views, const CameraModel& cam,
                      double min_depth) {
  ViewCoverage out;
  for (const ViewGeometry& v : views) {
    const Eigen::Vector3d c = v.r_cw * center + v.t_cw;
    if (!(c.z() > min_depth)) {
      ++out.behind;
      continue;
    }
    const Eigen::Vector3d uv = cam.k * (c / c.z());
    // Near: within the detected box grown by its own width and height on every side, which a
    // large object seen close (its centre out of the image) still meets.
    const double w = v.box[2] - v.box[0], h = v.box[3] - v.box[1];
    out.inside += uv.x() >= v.box[0] - w && uv.x() <= v.box[2] + w && uv.y() >= v.box[1] - h && uv.y() <= v.box[3] + h;
  }
  return out;
}

// The guard rails on a finished fit (fit.h), each against the start: the centre must not go
// behind a camera it was in front of, nor project near the detected boxes in fewer than half of
// the views (and fewer than the start did); the size must stay within a factor of two of the detections' average on
// every axis. The box term alone is not a guard: the anchor and the floor raise it on purpose,
// and refusing those fits cost 3 points of F1 on the held-out rooms (docs/backend.md).
Rejection check_fit(const SuperQuadric& q, const SuperQuadric& start, std::span<const ViewGeometry> views,
                    const CameraModel& cam, const Eigen::Vector3d& mean_dims, double min_depth) {
  const ViewCoverage now = coverage(q.center, views, cam, min_depth),
                     then = coverage(start.center, views, cam, min_depth);
  if (now.behind > then.behind) return Rejection::BehindCamera;
  if (2 * now.inside < int(views.size()) && now.inside < then.inside) return Rejection::OutOfView;
  for (int a = 0; a < 3; ++a) {
    const double ratio = 2 * q.axes[a] / std::max(mean_dims[a], 2 * kMinAxis);
    if (!(ratio <= kImplausibleFactor && ratio >= 1 / kImplausibleFactor)) return Rejection::ImplausibleSize;
  }
  return Rejection::None;
}

}  // namespace

std::string_view name(Rejection r) {
  switch (r) {
    case Rejection::None: return "none";
    case Rejection::NotFinite: return "not_finite";
    case Rejection::BehindCamera: return "behind_camera";
    case Rejection::OutOfView: return "out_of_view";
    case Rejection::ImplausibleSize: return "implausible_size";
  }
  return "none";
}

std::array<bool, 4> kept_sides(const std::array<double, 4>& box, const CameraModel& cam, double border) {
  return {box[0] > border, box[1] > border, box[2] < cam.width - border, box[3] < cam.height - border};
}

bool usable(const View& v, const CameraModel& cam, double border) {
  if (!v.t_wc.allFinite() || !finite(v.box) || !(v.box[2] > v.box[0]) || !(v.box[3] > v.box[1])) return false;
  const std::array<bool, 4> kept = kept_sides(v.box, cam, border);
  return kept[0] || kept[1] || kept[2] || kept[3];
}

SuperQuadric initial_shape(const mapping::TrackEstimate& average, Representation r) {
  const Eigen::Vector3d dims(average.dims[0], average.dims[1], average.dims[2]);
  return upright({average.t_wo[0], average.t_wo[1], average.t_wo[2]}, average.yaw_wo, (dims / 2).cwiseMax(kMinAxis),
                 representation_epsilon(r));
}

FitResult fit_object(uint32_t class_id, const mapping::TrackEstimate& average, std::span<const View> views,
                     const CameraModel& cam, const ScalePrior* prior, const FitOptions& o, const SuperQuadric* start) {
  FitResult result;
  result.shape = start && finite(*start) ? *start : initial_shape(average, o.representation);
  if (o.representation != Representation::SuperQuadric) result.shape.epsilon = representation_epsilon(o.representation);
  result.shape.axes = result.shape.axes.cwiseMax(kMinAxis).cwiseMin(kMaxAxis);
  result.shape.epsilon = result.shape.epsilon.cwiseMax(kMinEpsilon).cwiseMin(kMaxEpsilon);
  if (!o.full_rotation) result.shape.rotation = {0, 0, result.shape.yaw()};

  std::vector<ViewGeometry> geometry;
  for (const View& v : views) {
    if (!usable(v, cam, o.border)) continue;
    ViewGeometry g;
    g.r_cw = v.t_wc.block<3, 3>(0, 0).transpose();
    g.t_cw = -g.r_cw * v.t_wc.block<3, 1>(0, 3);
    g.box = v.box;
    g.kept = kept_sides(v.box, cam, o.border);
    geometry.push_back(g);
  }
  result.usable_views = int(geometry.size());
  if (result.usable_views < o.min_views || geometry.empty() || !finite(result.shape)) {
    result.box = enclosing_box(result.shape);
    return result;
  }

  SideLoss loss;
  loss.kind = o.loss;
  loss.sigma = std::sqrt(o.sigma2);
  loss.l1_weight = 1.0 / double(geometry.size());
  loss.cauchy_scale = o.cauchy_scale;
  loss.short_weight = o.short_weight;

  // Parameter blocks, optimised in place.
  SuperQuadric& q = result.shape;
  const bool hold_yaw = o.anchor == Anchor::Detections && !o.full_rotation;
  double yaw = hold_yaw ? average.yaw_wo : q.yaw();
  double* rotation = o.full_rotation ? q.rotation.data() : &yaw;
  std::vector<SurfaceAngle> angles = sample_surface(q.axes, q.epsilon, o.points);
  const std::vector<ViewGeometry> poses = geometry;  // the cost takes the views; the guard rails read them
  ceres::Problem problem;
  ceres::CostFunction* cost =
      o.full_rotation ? box_cost<3>(o.representation, std::move(angles), std::move(geometry), cam.k, loss, o.min_depth)
                      : box_cost<1>(o.representation, std::move(angles), std::move(geometry), cam.k, loss, o.min_depth);
  const ceres::ResidualBlockId box_block =
      problem.AddResidualBlock(cost, nullptr, q.center.data(), rotation, q.axes.data(), q.epsilon.data());
  const auto evaluate_box_cost = [&] {
    double c = std::numeric_limits<double>::quiet_NaN();
    problem.EvaluateResidualBlock(box_block, true, &c, nullptr, nullptr);
    return c;
  };
  result.start_box_cost = evaluate_box_cost();

  const ClassPrior* p = prior && o.prior != PriorKind::None ? prior->find(class_id) : nullptr;
  const Eigen::Vector3d mean_dims(average.dims[0], average.dims[1], average.dims[2]);
  if (p && o.prior == PriorKind::Paper) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PaperPriorCost, 3, 3>(new PaperPriorCost{p->sqrt_information, mean_dims}),
        nullptr, q.axes.data());
  } else if (p && o.prior == PriorKind::Released) {
    const Eigen::Vector3d s0 = (mean_dims.cwiseMax(2 * kMinAxis) / 2).cwiseSqrt();
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ReleasedPriorCost, 3, 3>(new ReleasedPriorCost{p->sqrt_information, s0}),
        nullptr, q.axes.data());
  }
  if (o.anchor == Anchor::Detections) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SizeAnchorCost, 3, 3>(
                                 new SizeAnchorCost{mean_dims.cwiseMax(2 * kMinAxis), o.anchor_size_rel}),
                             nullptr, q.axes.data());
    if (hold_yaw) problem.SetParameterBlockConstant(rotation);
  }
  if (o.floor && !o.full_rotation)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<FloorCost, 1, 3, 3>(new FloorCost{*o.floor, o.floor_sigma}), nullptr,
        q.center.data(), q.axes.data());
  for (int a = 0; a < 3; ++a) {
    problem.SetParameterLowerBound(q.axes.data(), a, kMinAxis);
    problem.SetParameterUpperBound(q.axes.data(), a, kMaxAxis);
  }
  if (o.representation == Representation::SuperQuadric) {
    for (int e = 0; e < 2; ++e) {
      problem.SetParameterLowerBound(q.epsilon.data(), e, kMinEpsilon);
      problem.SetParameterUpperBound(q.epsilon.data(), e, kMaxEpsilon);
    }
  } else {
    problem.SetParameterBlockConstant(q.epsilon.data());
  }

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = o.iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  const SuperQuadric before = q;
  ceres::Solver::Summary summary;
  // Pose and size first with the exponents held, then everything: from a yaw far off, free
  // exponents would rather turn the section into a diamond (e2 -> 1.6) than turn the object.
  int iterations = 0;
  if (o.representation == Representation::SuperQuadric) {
    problem.SetParameterBlockConstant(q.epsilon.data());
    ceres::Solve(solver, &problem, &summary);
    iterations += int(summary.iterations.size()) - 1;
    problem.SetParameterBlockVariable(q.epsilon.data());
  }
  ceres::Solve(solver, &problem, &summary);
  iterations += int(summary.iterations.size()) - 1;
  result.box_cost = evaluate_box_cost();
  if (!o.full_rotation) q.rotation = {0, 0, std::remainder(yaw, 2 * std::numbers::pi)};
  result.iterations = iterations;
  // Never hand back NaN, whatever the views were.
  result.rejected = finite(q) ? check_fit(q, before, poses, cam, mean_dims, o.min_depth) : Rejection::NotFinite;
  result.optimised = result.rejected == Rejection::None;
  if (!result.optimised) q = before, result.box_cost = result.start_box_cost;
  result.box = enclosing_box(q);
  return result;
}

}  // namespace odam::backend
