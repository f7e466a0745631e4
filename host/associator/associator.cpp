#include "host/associator/associator.h"

#include <algorithm>
#include <chrono>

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

// Packed history rows are allocated in steps of this many, so that a recording survives frames
// whose tracks grow by a few observations (the extra rows belong to no track).
constexpr uint32_t kHistoryRowStep = 64;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The encoder's inputs of `rows` observations: frame ids, and values 1..78 zero-padded to 80;
// zeros past the observations, up to `capacity` rows.
void split_observations(std::span<const float> obs, size_t rows, size_t capacity, std::vector<float>& frame_ids,
                        std::vector<float>& features) {
  frame_ids.assign(capacity, 0.0f);
  features.assign(capacity * kFeaturesPadded, 0.0f);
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
  const auto t0 = Clock::now();
  times_ = {};
  const uint32_t m = uint32_t(tracks.size()), n = uint32_t(std::min<size_t>(detections.size(), kMaxDetections));
  PackedWindows packed;
  std::vector<float> window;
  uint32_t rows = m * kWindow, capacity = rows;
  if (options_.packed) {
    packed = pack_windows(tracks);
    rows = packed.row_count();
    capacity = (rows + kHistoryRowStep - 1) / kHistoryRowStep * kHistoryRowStep;
  } else {
    window = window_tracks(tracks);
  }
  // A packed recording is kept while its rows hold this frame's; it is replaced once they are
  // 2 steps too many, so that shrinking tracks do not keep paying for rows they left.
  const bool fits =
      rec_ && rec_->m == m && rec_->n == n && rec_->packed == options_.packed &&
      (!options_.packed || (rec_->history.rows >= rows && rec_->history.rows <= capacity + kHistoryRowStep));
  if (!fits) {
    const auto r0 = Clock::now();
    rec_.reset();  // the old graph's memory goes before the new one's is allocated
    rec_ = record(device_, *weights_, config_, m, n, {options_.profile, options_.shapes}, options_.packed, capacity);
    times_.record_ms = ms_since(r0);
    times_.recorded = true;
  }

  std::vector<float> ids, features;
  if (options_.packed) {
    const uint32_t held = rec_->history.rows;
    split_observations(packed.rows, rows, held, ids, features);
    packed.weights.resize(held, 0.0f);  // rows of no track
    rec_->segments.upload(packed.segments);
    rec_->query_blocks.upload(rt::ops::segment_query_blocks(packed.segments, query_block_count(m, held)));
    rec_->key_weights.upload(packed.weights);
  } else {
    split_observations(window, rows, rows, ids, features);
  }
  rec_->history.frame_ids.upload(ids);
  rec_->history.features.upload(features);
  split_observations(collate_detections(detections), kMaxDetections, kMaxDetections, ids, features);
  rec_->detections.frame_ids.upload(ids);
  rec_->detections.features.upload(features);
  times_.prepare_ms = ms_since(t0) - times_.record_ms;
  const auto r0 = Clock::now();
  rec_->stream->run();
  times_.run_ms = ms_since(r0);
  const auto d0 = Clock::now();
  LogAssignment z{m, n, rec_->out.download()};
  times_.download_ms = ms_since(d0);
  return z;
}

}  // namespace odam::associator
