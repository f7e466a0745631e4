#include "host/mapping/tracker.h"

#include <stdexcept>
#include <string>

#include "host/core/detection.h"

namespace odam::mapping {
namespace {
constexpr int kDropped = -2;  // a match value: neither attached nor a new track
}  // namespace

std::vector<int> Tracker::step(const FrameInput& in) {
  std::vector<int> out(in.detections.size(), -1);
  const std::vector<size_t> kept = top_detections(in.detections);
  if (kept.empty()) return out;
  std::vector<WorldObservation> world;
  for (size_t d : kept) world.push_back(to_world(in.detections[d], in.t_wc, in.frame));

  // Decided against the store as it was before this frame, then applied.
  std::vector<int> matches;
  if (by_instance_)
    matches = associate_by_instance(in, kept);
  else if (store_.size() == 0)
    matches.assign(kept.size(), -1);  // the first frame with detections starts every track
  else if (gnn_)
    matches = associate_gnn(in, kept, world);
  else
    matches = iou_associate(store_.tracks(), world, iou_);

  for (size_t k = 0; k < kept.size(); ++k) {
    const int track = matches[k];
    if (track >= 0) {
      store_.attach(size_t(track), world[k]);
      out[kept[k]] = track;
    } else if (track == -1) {
      out[kept[k]] = int(store_.start(world[k]));
      if (by_instance_ && in.instances[kept[k]] != kNoInstance)
        instance_track_[in.instances[kept[k]]] = size_t(out[kept[k]]);
    }
  }
  return out;
}

// Matches as iou_associate gives them, plus kDropped.
std::vector<int> Tracker::associate_gnn(const FrameInput& in, std::span<const size_t> kept,
                                        std::span<const WorldObservation> world) {
  std::vector<associator::Track> tracks;
  for (size_t i = 0; i < store_.size(); ++i) {
    const MapTrack& t = store_.tracks()[i];
    tracks.push_back(estimates_ ? reexpress(t, estimates_(i), in.t_wc, in.camera) : reexpress(t, in.t_wc, in.camera));
  }
  std::vector<associator::Observation> dets;
  for (size_t d : kept) dets.push_back(detection_observation(in.detections[d], in.frame, in.camera));
  const std::vector<Decision> decisions = decide(gnn_(tracks, dets), gnn_options_.decide);
  std::vector<int> matches(kept.size());
  for (size_t k = 0; k < kept.size(); ++k)
    matches[k] = decisions[k].fate == Fate::Attach     ? decisions[k].track
                 : decisions[k].fate == Fate::NewTrack ? -1
                                                       : kDropped;
  for (int m : matches) gnn_counts_.attached += m >= 0 ? 1 : 0;
  if (gnn_options_.checks) check_gnn(matches, world);
  return matches;
}

void Tracker::check_gnn(std::vector<int>& matches, std::span<const WorldObservation> world) {
  for (size_t k = 0; k < matches.size(); ++k)
    if (matches[k] >= 0 && track_iou(store_.tracks()[size_t(matches[k])], world[k]) <= 0.0) {
      matches[k] = -1;
      --gnn_counts_.attached;
      ++gnn_counts_.gate_refused;
    }
  std::vector<bool> joined(store_.size(), false);
  for (int m : matches)
    if (m >= 0) joined[size_t(m)] = true;
  std::vector<size_t> free_tracks, left;
  for (size_t i = 0; i < store_.size(); ++i)
    if (!joined[i]) free_tracks.push_back(i);
  std::vector<WorldObservation> left_dets;
  for (size_t k = 0; k < matches.size(); ++k)
    if (matches[k] < 0) {
      left.push_back(k);
      left_dets.push_back(world[k]);
    }
  const std::vector<int> fallback = iou_associate(store_.tracks(), free_tracks, left_dets, iou_);
  for (size_t j = 0; j < left.size(); ++j)
    if (fallback[j] >= 0) {
      matches[left[j]] = fallback[j];
      ++gnn_counts_.iou_attached;
    }
}

std::vector<int> Tracker::associate_by_instance(const FrameInput& in, std::span<const size_t> kept) {
  if (in.instances.size() != in.detections.size())
    throw std::invalid_argument("frame " + std::to_string(in.frame) + ": " + std::to_string(in.instances.size()) +
                                " ground-truth instances for " + std::to_string(in.detections.size()) + " detections");
  std::vector<int> matches(kept.size(), -1);
  std::map<int, size_t> first_in_frame;  // instance -> its highest-scoring detection here
  for (size_t k = 0; k < kept.size(); ++k) {
    const int instance = in.instances[kept[k]];
    if (instance == kNoInstance) continue;
    if (!first_in_frame.emplace(instance, k).second) {
      matches[k] = kDropped;
    } else if (const auto t = instance_track_.find(instance); t != instance_track_.end()) {
      matches[k] = int(t->second);
    }
  }
  return matches;
}

std::vector<uint32_t> frame_ids(const MapTrack& track) {
  std::vector<uint32_t> ids;
  for (const WorldObservation& o : track.observations) ids.push_back(o.frame);
  return ids;
}

}  // namespace odam::mapping
