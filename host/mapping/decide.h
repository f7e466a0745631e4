#pragma once
// The released decision rule on the associator's log-assignment, and the per-frame limit on
// detections.
#include <cstdint>
#include <span>
#include <vector>

#include "host/associator/associator.h"
#include "host/detector/postprocess.h"

namespace odam::mapping {

// Per frame, the highest scores: as many as the associator sees (as released, where the rest
// never reach it), so every kept detection has its column in the log-assignment and none past
// the 30th is attached or starts a track.
constexpr size_t kMaxDetections = associator::kMaxDetections;

// The released rule: Hungarian on p = exp of the inner m x n block with cost 1 - p; a pair is a
// match when p > threshold. Returns the matched track (or -1) of each detection.
std::vector<int> decide_matches(const associator::LogAssignment& z, float threshold);

struct DecideOptions {
  double match = 0.1;      // a Hungarian pair with p above this is a match
  double attach = 0.8;     // a match with p at least this attaches the detection to the track
  double new_track = 0.8;  // an unmatched detection with dustbin p at least this starts a track
};

enum class Fate { Attach, NewTrack, Drop };

struct Decision {
  Fate fate = Fate::Drop;
  int track = -1;  // the track row of z for Attach, else -1
};

// One decision per detection column of z ((m + 1) x (n + 1), log probabilities). Hungarian on
// p = exp of the inner block with cost 1 - p; matched but below `attach`: dropped, not new.
std::vector<Decision> decide(const associator::LogAssignment& z, const DecideOptions& options = {});

// Indices of the at most `limit` highest-scoring detections, in descending score (ties: index).
std::vector<size_t> top_detections(std::span<const Detection> dets, size_t limit = kMaxDetections);

}  // namespace odam::mapping
