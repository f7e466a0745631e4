#pragma once
// Simulated ground truth for the back-end tests and `odam bench fit`, independent of the code
// under test: true objects (boxes, upright cylinders, super-quadrics through their own implicit
// function), a scan-like camera trajectory around them, and the exact 2D boxes they project to,
// clipped to the image as a detector's boxes are.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "host/backend/fit.h"
#include "host/backend/scale_prior.h"
#include "host/core/box3d.h"
#include "host/core/camera.h"
#include "host/io/assets.h"
#include "host/mapping/tracks.h"
#include "reference/scenes/look_at.h"

namespace odam::backend::test {

constexpr double kPi = std::numbers::pi;
using ref::look_at;

// The bundled class scale prior (assets/scale_prior.json), read once for all the fits of a test run.
inline const ScalePrior& bundled_prior() {
  static const ScalePrior p = read_scale_prior(io::asset_path("scale_prior.json"));
  return p;
}

// ScanNet's colour camera (1296 x 968), the images ODAM's detector sees.
inline CameraModel camera() {
  CameraModel c;
  c.k << 1170.19, 0, 647.75, 0, 1170.19, 483.75, 0, 0, 1;
  c.width = 1296;
  c.height = 968;
  return c;
}

inline Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

inline Eigen::Matrix3d yaw_rotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Plausible true objects per class id: box size (depth, width, height; metres), height of the
// centre, and the super-quadric exponents of the true shape (box-like furniture has slightly
// rounded edges). Their box is the super-quadric's: 2a, turned by yaw.
struct ClassObject {
  std::array<double, 3> size;
  double center_z, e1, e2;
};
constexpr std::array<ClassObject, 8> kClassObjects{{
    {{0.15, 0.60, 0.40}, 0.95, 0.2, 0.2},   // display, standing on a table
    {{0.80, 1.40, 0.75}, 0.375, 0.3, 0.3},  // table
    {{0.75, 1.60, 0.55}, 0.275, 0.4, 0.3},  // bathtub
    {{0.28, 0.36, 0.45}, 0.225, 0.3, 0.5},  // trashbin, a rounded square one
    {{0.90, 2.00, 0.85}, 0.425, 0.4, 0.3},  // sofa
    {{0.55, 0.50, 0.90}, 0.45, 0.5, 0.4},   // chair
    {{0.50, 1.00, 1.10}, 0.55, 0.2, 0.2},   // cabinet
    {{0.35, 1.00, 1.80}, 0.90, 0.2, 0.2},   // bookshelf
}};

// The 8 corners of an upright box.
inline std::vector<Eigen::Vector3d> box_points(const Box3D& b) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    p.push_back(vec(b.center) + yaw_rotation(b.yaw) * s.cwiseProduct(vec(b.size)));
  }
  return p;
}

// The rims of an upright cylinder (radius, height) at 0.1 degree steps: its silhouette's extremes
// lie on them.
inline std::vector<Eigen::Vector3d> cylinder_points(const Eigen::Vector3d& center, double radius, double height) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 3600; ++i) {
    const double t = 2 * kPi * i / 3600;
    for (const double z : {-height / 2, height / 2})
      p.push_back(center + Eigen::Vector3d(radius * std::cos(t), radius * std::sin(t), z));
  }
  return p;
}

// A dense sample of a super-quadric's surface from its implicit function alone: along each
// direction d from the centre the surface is at t d with F(t d) = t^(2/e1) F(d) = 1.
inline std::vector<Eigen::Vector3d> implicit_surface_points(const Eigen::Vector3d& center, const Eigen::Matrix3d& r_wo,
                                                            const Eigen::Vector3d& a, double e1, double e2) {
  std::vector<Eigen::Vector3d> p;
  constexpr int n = 40000;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {  // Fibonacci sphere directions
    const double z = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - z * z);
    const Eigen::Vector3d d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    const double f =
        std::pow(std::pow(std::abs(d.x() / a.x()), 2 / e2) + std::pow(std::abs(d.y() / a.y()), 2 / e2), e2 / e1) +
        std::pow(std::abs(d.z() / a.z()), 2 / e1);
    p.push_back(center + r_wo * (d * std::pow(f, -e1 / 2)));
  }
  return p;
}
inline std::vector<Eigen::Vector3d> implicit_surface_points(const Eigen::Vector3d& center, double yaw,
                                                            const Eigen::Vector3d& a, double e1, double e2) {
  return implicit_surface_points(center, yaw_rotation(yaw), a, e1, e2);
}

// The detector-like box of world points: min/max of their pixels, clipped to the image; all
// zero when a point is behind the camera.
inline std::array<double, 4> project_box(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix4d& t_wc,
                                         const CameraModel& cam) {
  const Eigen::Matrix3d r_cw = t_wc.block<3, 3>(0, 0).transpose();
  const Eigen::Vector3d t_cw = -r_cw * t_wc.block<3, 1>(0, 3);
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> b{inf, inf, -inf, -inf};
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = r_cw * p + t_cw;
    if (q.z() <= 0.1) return {0, 0, 0, 0};
    const Eigen::Vector3d uv = cam.k * (q / q.z());
    b = {std::min(b[0], uv.x()), std::min(b[1], uv.y()), std::max(b[2], uv.x()), std::max(b[3], uv.y())};
  }
  return {std::clamp(b[0], 0.0, double(cam.width)), std::clamp(b[1], 0.0, double(cam.height)),
          std::clamp(b[2], 0.0, double(cam.width)), std::clamp(b[3], 0.0, double(cam.height))};
}

// A hand-held scan around `target`: `n` poses sweeping `sweep` radians of azimuth from
// `azimuth`, 2.2-3.0 m away, 1.2-1.7 m high, aimed within 0.25 m of the target.
inline std::vector<Eigen::Matrix4d> scan(const Eigen::Vector3d& target, int n, double azimuth, double sweep,
                                         uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  std::vector<Eigen::Matrix4d> poses;
  for (int i = 0; i < n; ++i) {
    const double s = n > 1 ? double(i) / (n - 1) : 0.5;
    const double phi = azimuth + sweep * s, radius = 2.6 + 0.4 * std::sin(3 * kPi * s);
    const Eigen::Vector3d eye(target.x() + radius * std::cos(phi), target.y() + radius * std::sin(phi),
                              1.45 + 0.25 * std::sin(2 * kPi * s + 1));
    poses.push_back(look_at(eye, target + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng) / 2)));
  }
  return poses;
}

// The views of an object (its exact boxes in each pose).
inline std::vector<View> views_of(const std::vector<Eigen::Vector3d>& object, const std::vector<Eigen::Matrix4d>& poses,
                                  const CameraModel& cam) {
  std::vector<View> views;
  for (size_t i = 0; i < poses.size(); ++i)
    views.push_back({poses[i], project_box(object, poses[i], cam), uint32_t(i)});
  return views;
}

// Gaussian noise of `sigma` px on every side, re-sorted and clipped to the image.
inline void add_box_noise(std::vector<View>& views, double sigma, const CameraModel& cam, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  for (View& v : views) {
    for (double& s : v.box) s += noise(rng);
    if (v.box[0] > v.box[2]) std::swap(v.box[0], v.box[2]);
    if (v.box[1] > v.box[3]) std::swap(v.box[1], v.box[3]);
    v.box = {std::clamp(v.box[0], 0.0, double(cam.width)), std::clamp(v.box[1], 0.0, double(cam.height)),
             std::clamp(v.box[2], 0.0, double(cam.width)), std::clamp(v.box[3], 0.0, double(cam.height))};
  }
}

// Occlusion: in a `fraction` of the views an occluder hides 20-50% of the box from one side,
// so that side moves inwards (the detector sees only the visible part).
inline void occlude(std::vector<View>& views, double fraction, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), cut(0.2, 0.5);
  std::uniform_int_distribution<int> side(0, 3);
  for (View& v : views) {
    if (u(rng) >= fraction) continue;
    const int s = side(rng);
    const double extent = s % 2 == 0 ? v.box[2] - v.box[0] : v.box[3] - v.box[1];
    v.box[size_t(s)] += (s < 2 ? 1 : -1) * cut(rng) * extent;
  }
}

// Occlusion by one thing in front, as a table hides a chair: in a `fraction` of the views the
// bottom 20-50% of the box is hidden, so its bottom side moves up in every one of them.
inline void occlude_bottom(std::vector<View>& views, double fraction, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), cut(0.2, 0.5);
  for (View& v : views)
    if (u(rng) < fraction) v.box[3] -= cut(rng) * (v.box[3] - v.box[1]);
}

// The average a detector would report: the true box off by `size_error` (relative, signs
// alternating over the axes), `offset` m in position and `yaw_error` in yaw.
inline mapping::TrackEstimate perturbed(const Box3D& truth, double size_error, double offset, double yaw_error) {
  mapping::TrackEstimate e;
  const Eigen::Vector3d dir = Eigen::Vector3d(1, -1, 0.5).normalized();
  for (int a = 0; a < 3; ++a) {
    e.t_wo[size_t(a)] = truth.center[size_t(a)] + offset * dir[a];
    e.dims[size_t(a)] = truth.size[size_t(a)] * (1 + (a % 2 == 0 ? size_error : -size_error));
  }
  e.yaw_wo = truth.yaw + yaw_error;
  return e;
}

// One object of class `class_id` (kClassObjects) at (0.4, -0.2) with yaw 0.4, seen in `n_views`
// exact boxes along a scan sweeping `sweep` radians (150 degrees by default), and a detector average 20% off in size,
// 0.3 m off in position and 30 degrees off in yaw.
struct Simulated {
  Box3D truth;
  std::vector<View> views;
  mapping::TrackEstimate average;
};

inline Simulated simulate_class(int class_id, int n_views, uint32_t seed, double sweep = 2.6) {
  const ClassObject& o = kClassObjects[size_t(class_id)];
  Simulated s;
  s.truth = {{0.4, -0.2, o.center_z}, o.size, 0.4};
  const auto poses = scan(vec(s.truth.center), n_views, -0.3 + 0.5 * class_id, sweep, seed);
  s.views = views_of(implicit_surface_points(vec(s.truth.center), s.truth.yaw, vec(s.truth.size) / 2, o.e1, o.e2),
                     poses, camera());
  s.average = perturbed(s.truth, 0.2, 0.3, kPi / 6);
  return s;
}

// A track of the views as the tracker would hold it: every observation carries the view's box and
// frame and the detector's estimate (the average with a little per-frame jitter, seeded).
inline mapping::MapTrack track_of(const std::vector<View>& views, const mapping::TrackEstimate& average,
                                  uint32_t class_id, uint32_t id, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0, 0.02);
  mapping::MapTrack track;
  track.id = id;
  for (const View& v : views) {
    mapping::WorldObservation o;
    o.class_id = class_id;
    o.score = 0.9;
    o.box = v.box;
    o.frame = v.frame;
    for (size_t a = 0; a < 3; ++a) {
      o.t_wo[a] = average.t_wo[a] + jitter(rng);
      o.dims[a] = average.dims[a] * (1 + jitter(rng));
    }
    o.yaw_wo = average.yaw_wo + jitter(rng);
    track.observations.push_back(o);
  }
  return track;
}

}  // namespace odam::backend::test
