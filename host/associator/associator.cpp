#include "host/associator/associator.h"

#include <algorithm>

#include "host/associator/record.h"
#include "host/associator/weights.h"
#include "host/core/error.h"
#include "runtime/ops/sinkhorn.h"

namespace odam::associator {

Associator::Associator(rt::Device& device, const io::Checkpoint& ckpt, AssociatorConfig config,
                       AssociatorOptions options)
    : device_(device),
      config_(std::move(config)),
      options_(options),
      weights_(std::make_unique<Weights>(load_weights(device, ckpt, config_))) {}

Associator::~Associator() = default;

const rt::Stream* Associator::stream() const { return rec_ ? rec_->stream.get() : nullptr; }

namespace {

// The encoder's inputs of `rows` observations: frame ids, and values 1..78 zero-padded to 80.
void split_observations(std::span<const float> obs, size_t rows, std::vector<float>& frame_ids,
                        std::vector<float>& features) {
  frame_ids.assign(rows, 0.0f);
  features.assign(rows * kFeaturesPadded, 0.0f);
  for (size_t r = 0; r < rows; ++r) {
    frame_ids[r] = obs[r * kObsDim];
    std::copy_n(&obs[r * kObsDim + 1], kFeatures, &features[r * kFeaturesPadded]);
  }
}

}  // namespace

LogAssignment Associator::run(std::span<const Track> tracks, std::span<const Observation> detections) {
  if (tracks.empty() || detections.empty())
    throw Error("associator: needs at least one track and one detection (got " + std::to_string(tracks.size()) +
                " and " + std::to_string(detections.size()) + ")");
  if (tracks.size() > rt::ops::kSinkhornMaxSide)
    throw Error("associator: at most " + std::to_string(rt::ops::kSinkhornMaxSide) + " tracks");
  for (size_t i = 0; i < tracks.size(); ++i)
    if (tracks[i].empty()) throw Error("associator: track " + std::to_string(i) + " has no observations");
  const uint32_t m = uint32_t(tracks.size()), n = uint32_t(std::min<size_t>(detections.size(), kMaxDetections));
  if (!rec_ || rec_->m != m || rec_->n != n) {
    rec_.reset();  // the old graph's memory goes before the new one's is allocated
    rec_ = record(device_, *weights_, config_, m, n, {options_.profile, options_.shapes});
  }

  std::vector<float> ids, features;
  const std::vector<float> window = window_tracks(tracks);
  split_observations(window, size_t(m) * kWindow, ids, features);
  rec_->history.frame_ids.upload(ids);
  rec_->history.features.upload(features);
  split_observations(collate_detections(detections), kMaxDetections, ids, features);
  rec_->detections.frame_ids.upload(ids);
  rec_->detections.features.upload(features);
  rec_->stream->run();
  return {m, n, rec_->out.download()};
}

}  // namespace odam::associator
