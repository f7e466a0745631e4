#include "host/mapping/tracks.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "host/core/camera.h"
#include "host/core/sampling.h"

namespace odam::mapping {
namespace {

constexpr int kRings = 24, kSegments = 48;  // the equal-distance grid, symmetric about the object's axes
constexpr double kMinAxis = 1e-3;           // m: a degenerate size still samples
constexpr double kMinDepth = 1e-3;          // points closer than this (or behind) are not projected

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

float normalised(double v, double extent) { return float(std::clamp(v / extent, -1.0, 2.0)); }

}  // namespace

WorldObservation to_world(const Detection& det, const Eigen::Matrix4d& t_wc, uint32_t frame) {
  WorldObservation o;
  o.class_id = det.class_id;
  o.score = det.score;
  o.box = det.box;
  o.dims = det.size;
  o.t_wo = camera_to_world(t_wc, det.center);
  o.yaw_wo = det.yaw + camera_azimuth(t_wc);
  o.frame = frame;
  return o;
}

TrackEstimate estimate(const MapTrack& track) {
  // A box turned by a quarter turn, with its two horizontal sides swapped, is the same box, and
  // the detector gives either form (a quarter of its table detections on the tuning rooms). So
  // each observation is first put in the form nearest the track's axis, the circular mean of
  // 4 yaw (period pi/2); averaging the forms as they come would blend a table's length with
  // its width.
  double s4 = 0, c4 = 0;
  for (const WorldObservation& o : track.observations) {
    s4 += std::sin(4 * o.yaw_wo);
    c4 += std::cos(4 * o.yaw_wo);
  }
  const double axis = std::atan2(s4, c4) / 4;
  TrackEstimate e;
  double s = 0, c = 0;
  for (const WorldObservation& o : track.observations) {
    std::array<double, 3> dims = o.dims;
    double yaw = o.yaw_wo;
    const double off = std::remainder(yaw - axis, std::numbers::pi);  // in [-pi/2, pi/2]
    if (std::abs(off) > std::numbers::pi / 4) {
      std::swap(dims[0], dims[1]);
      yaw -= std::copysign(std::numbers::pi / 2, off);
    }
    for (int a = 0; a < 3; ++a) {
      e.t_wo[a] += o.t_wo[a];
      e.dims[a] += dims[a];
    }
    s += std::sin(2 * yaw);
    c += std::cos(2 * yaw);
  }
  const double n = double(track.observations.size());
  for (int a = 0; a < 3; ++a) {
    e.t_wo[a] /= n;
    e.dims[a] /= n;
  }
  e.yaw_wo = std::atan2(s, c) / 2;
  return e;
}

TrackEstimate released_estimate(const MapTrack& track) {
  constexpr double kMinDim = 0.05;  // m, the released clip
  TrackEstimate e;
  double yaw = 0;
  for (const WorldObservation& o : track.observations) {
    for (int a = 0; a < 3; ++a) {
      e.t_wo[a] += o.t_wo[a];
      e.dims[a] += o.dims[a];
    }
    yaw += o.yaw_wo;
  }
  const double n = double(track.observations.size());
  for (int a = 0; a < 3; ++a) {
    e.t_wo[a] /= n;
    e.dims[a] = std::max(e.dims[a] / n, kMinDim);
  }
  e.yaw_wo = yaw / n;
  return e;
}

uint32_t track_class(const MapTrack& track) {
  uint32_t best = track.observations.front().class_id;
  size_t best_count = 0;
  for (const WorldObservation& o : track.observations) {
    const auto count = size_t(std::count_if(track.observations.begin(), track.observations.end(),
                                            [&](const WorldObservation& p) { return p.class_id == o.class_id; }));
    if (count > best_count) {
      best = o.class_id;
      best_count = count;
    }
  }
  return best;
}

Box3D to_box(const TrackEstimate& e) { return {e.t_wo, e.dims, e.yaw_wo}; }

std::array<double, 4> project_estimate(const TrackEstimate& e, const Eigen::Matrix4d& t_wc, const CameraModel& cam) {
  const Eigen::Matrix3d r_wo = Eigen::AngleAxisd(e.yaw_wo, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d r_cw = t_wc.block<3, 3>(0, 0).transpose();
  const Eigen::Vector3d t_cw = -r_cw * t_wc.block<3, 1>(0, 3);
  const Eigen::Matrix3d r_co = r_cw * r_wo;
  const Eigen::Vector3d t_co = r_cw * vec(e.t_wo) + t_cw;
  const Eigen::Vector3d half = (vec(e.dims) / 2).cwiseMax(kMinAxis);
  const Eigen::Vector2d epsilon(e.epsilon[0], e.epsilon[1]);
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x1 = inf, y1 = inf, x2 = -inf, y2 = -inf;
  const SurfaceGrid grid = odam::equal_distance_grid(half, epsilon, kRings, kSegments);
  for (const double eta : grid.etas)
    for (const double omega : grid.omegas) {
      const SurfaceAngle a = SurfaceAngle::of(eta, omega);
      const Eigen::Vector3d p_c = r_co * odam::surface_point<double>(a, half.data(), epsilon.data()) + t_co;
      if (p_c.z() < kMinDepth) continue;
      const Eigen::Vector3d uv = cam.k * (p_c / p_c.z());
      x1 = std::min(x1, uv.x());
      y1 = std::min(y1, uv.y());
      x2 = std::max(x2, uv.x());
      y2 = std::max(y2, uv.y());
    }
  if (x1 > x2) return {-1, -1, -1, -1};
  return {x1, y1, x2, y2};
}

associator::Track reexpress(const MapTrack& track, const Eigen::Matrix4d& t_wc, const CameraModel& cam,
                            size_t max_rows) {
  return reexpress(track, estimate(track), t_wc, cam, max_rows);
}

associator::Track reexpress(const MapTrack& track, const TrackEstimate& estimate, const Eigen::Matrix4d& t_wc,
                            const CameraModel& cam, size_t max_rows) {
  const std::array<double, 4> box = project_estimate(estimate, t_wc, cam);
  const double azimuth = camera_azimuth(t_wc);
  const size_t first = track.observations.size() - std::min(max_rows, track.observations.size());
  associator::Track rows;
  for (size_t r = first; r < track.observations.size(); ++r) {
    const WorldObservation& o = track.observations[r];
    const std::array<double, 3> t_co = world_to_camera(t_wc, o.t_wo);
    rows.push_back(associator::observation_row({double(o.frame),
                                                double(o.class_id),
                                                {normalised(box[0], cam.width), normalised(box[1], cam.height),
                                                 normalised(box[2], cam.width), normalised(box[3], cam.height)},
                                                o.dims,
                                                t_co,
                                                o.yaw_wo - azimuth,
                                                o.score}));
  }
  return rows;
}

associator::Observation detection_observation(const Detection& det, uint32_t frame, const CameraModel& cam) {
  return associator::observation_row(
      {double(frame),
       double(det.class_id),
       {det.box[0] / cam.width, det.box[1] / cam.height, det.box[2] / cam.width, det.box[3] / cam.height},
       det.size,
       det.center,
       det.yaw,
       det.score});
}

size_t TrackStore::start(const WorldObservation& obs) {
  tracks_.push_back({uint32_t(tracks_.size()), {obs}});
  return tracks_.size() - 1;
}

}  // namespace odam::mapping
