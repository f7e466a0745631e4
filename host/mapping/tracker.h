#pragma once
// Frame-by-frame tracking: the current detections (at most kMaxDetections, highest scores) are
// associated with the tracks, by the IoU baseline, by a GNN callback returning the
// log-assignment, or (the ablation's bound on association) by ground-truth instance ids, and the
// store is updated: attached, new tracks, or dropped.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <vector>

#include "host/associator/associator.h"
#include "host/core/camera.h"
#include "host/mapping/decide.h"
#include "host/mapping/iou_association.h"
#include "host/mapping/tracks.h"

namespace odam::mapping {

struct FrameInput {
  uint32_t frame = 0;
  std::span<const Detection> detections;               // camera frame
  Eigen::Matrix4d t_wc = Eigen::Matrix4d::Identity();  // camera-to-world
  CameraModel camera;
  // One ground-truth instance per detection (kNoInstance: none); read only by
  // Tracker(ByInstance).
  std::span<const int> instances;
};

// Tag for the tracker that associates by ground-truth instance.
struct ByInstance {};

// The tracks re-expressed in the current camera frame (store order) and the detections as
// observations -> the (m + 1) x (n + 1) log-assignment, e.g. Associator::run.
using GnnAssociate = std::function<associator::LogAssignment(std::span<const associator::Track>,
                                                             std::span<const associator::Observation>)>;

struct GnnOptions {
  DecideOptions decide;
  // Geometric checks around the GNN's decisions (not in the released code; docs/associator.md,
  // "Geometric checks"). The gate: an attachment stands only where the detection has the track's
  // class and overlaps its mean (3D IoU > 0); a refused detection is left unattached. The
  // fallback: every detection the GNN left unattached (dropped, refused, or starting a track) is
  // matched by the 3D-IoU baseline against the tracks that no detection joined in this frame; the
  // ones it matches none of keep the GNN's fate (a refused one starts a track).
  bool checks = false;
};

// What the GNN and its checks decided over a sequence, in detections.
struct GnnCounts {
  size_t attached = 0;      // the GNN's attachments that stood
  size_t gate_refused = 0;  // the GNN's attachments that the gate refused
  size_t iou_attached = 0;  // detections the GNN left unattached that the fallback attached
};

class Tracker {
 public:
  explicit Tracker(IouOptions iou = {}) : iou_(iou) {}
  explicit Tracker(GnnAssociate gnn, GnnOptions options = {}) : gnn_(std::move(gnn)), gnn_options_(options) {}
  // Each detection joins the track of its instance, the first detection of an instance starts
  // it, and a second one of the same instance in a frame is dropped; a detection of no instance
  // starts a track of its own. Throws std::invalid_argument when a frame's instances do not
  // match its detections.
  explicit Tracker(ByInstance) : by_instance_(true) {}

  // For each detection of the frame (input order): the id of the track it joined or started,
  // or -1 when it was dropped (by the decision rule or the per-frame limit).
  std::vector<int> step(const FrameInput& in);

  const TrackStore& store() const { return store_; }
  const GnnCounts& gnn_counts() const { return gnn_counts_; }

  // The estimate the GNN's re-expression projects for track i (e.g. the back-end's online fit,
  // host/backend/online.h); without one, the track's detection mean.
  using EstimateOf = std::function<TrackEstimate(size_t track)>;
  void set_estimates(EstimateOf estimates) { estimates_ = std::move(estimates); }

 private:
  std::vector<int> associate_gnn(const FrameInput& in, std::span<const size_t> kept,
                                 std::span<const WorldObservation> world);
  void check_gnn(std::vector<int>& matches, std::span<const WorldObservation> world);
  std::vector<int> associate_by_instance(const FrameInput& in, std::span<const size_t> kept);

  GnnAssociate gnn_;  // empty (and not by_instance_): the IoU baseline
  bool by_instance_ = false;
  std::map<int, size_t> instance_track_;  // by_instance_: the track of each instance seen
  EstimateOf estimates_;
  IouOptions iou_;
  GnnOptions gnn_options_;
  GnnCounts gnn_counts_;
  TrackStore store_;
};

// The frame ids of a track's observations, oldest first.
std::vector<uint32_t> frame_ids(const MapTrack& track);

}  // namespace odam::mapping
