#pragma once
// The track store: every track (map object) as the list of its observations in the world frame,
// the track's current estimate, and the re-expression of a track (and of the current detections)
// in the current camera frame as the associator's 79-value observations.

// The yaw convention is host/core/camera.h's.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "host/associator/observations.h"
#include "host/core/box3d.h"
#include "host/core/camera.h"
#include "host/detector/postprocess.h"

namespace odam::mapping {

struct WorldObservation {
  uint32_t class_id = 0;
  double score = 0;
  std::array<double, 4> box{};   // x1, y1, x2, y2 in pixels of the frame it was seen in
  std::array<double, 3> dims{};  // full extents, metres
  std::array<double, 3> t_wo{};  // world frame
  double yaw_wo = 0;             // radians about world +z
  uint32_t frame = 0;
};

// A track's current estimate as a super-quadric: the mean of its detections (epsilon 0.9, as
// released) or, once the back-end has fitted it, the fitted shape (host/backend/online.h).
struct TrackEstimate {
  std::array<double, 3> t_wo{};
  std::array<double, 3> dims{};  // full extents: semi-axes dims / 2
  double yaw_wo = 0;
  std::array<double, 2> epsilon{0.9, 0.9};
};

struct MapTrack {
  uint32_t id = 0;
  std::vector<WorldObservation> observations;  // oldest first, never empty
};

WorldObservation to_world(const Detection& det, const Eigen::Matrix4d& t_wc, uint32_t frame);

// Mean t_wo, mean dims and the circular mean of yaw taken with period pi (a box turned by pi is
// the same box, and the detector's yaw only covers [0, pi)), after turning each observation by
// a quarter turn, sides swapped, where that brings it nearer the track's axis.
TrackEstimate estimate(const MapTrack& track);

// The released _prepare_tracks estimate: mean t_wo, the arithmetic mean of the dims clipped
// below at 0.05 m, the arithmetic (not circular) mean of the yaws as stored, epsilon 0.9.
TrackEstimate released_estimate(const MapTrack& track);

// The class most observations of the track have (the earliest such on ties).
uint32_t track_class(const MapTrack& track);

Box3D to_box(const TrackEstimate& e);

// The estimate as a super-quadric (semi-axes dims / 2, its epsilon), its surface sampled on the
// equal-distance latitude-longitude grid (host/core/sampling.h) and the points in front of the
// camera projected: min/max in pixels. All -1 when no point is in front of the camera.
std::array<double, 4> project_estimate(const TrackEstimate& e, const Eigen::Matrix4d& t_wc, const CameraModel& cam);

// The track's last `max_rows` observations in the current camera frame, each row's box replaced
// by the projected estimate normalised by W, H and clipped to [-1, 2]. Without an estimate, the
// track's mean (estimate(track)) is projected.
associator::Track reexpress(const MapTrack& track, const Eigen::Matrix4d& t_wc, const CameraModel& cam,
                            size_t max_rows = associator::kWindow);
associator::Track reexpress(const MapTrack& track, const TrackEstimate& estimate, const Eigen::Matrix4d& t_wc,
                            const CameraModel& cam, size_t max_rows = associator::kWindow);

// A detection of the current frame as an observation: its own box normalised by W, H.
associator::Observation detection_observation(const Detection& det, uint32_t frame, const CameraModel& cam);

class TrackStore {
 public:
  // Starts a track with one observation; returns its index.
  size_t start(const WorldObservation& obs);
  void attach(size_t track, const WorldObservation& obs) { tracks_[track].observations.push_back(obs); }
  std::span<const MapTrack> tracks() const { return tracks_; }
  size_t size() const { return tracks_.size(); }

 private:
  std::vector<MapTrack> tracks_;
};

}  // namespace odam::mapping
