#pragma once
// Association scored by identity, as multi-object tracking scores it (docs/evaluation.md), on
// the detections whose ground-truth instance is known. An object's trajectory is the frames in
// which it was detected; a track's, the frames of the detections it took. Detections of nothing
// are left out, as the matching accuracy leaves them out, so detector misses and spurious
// detections do not count: these score the association alone.
// - IDF1 (Ristani et al. 2016): objects and tracks are matched one-to-one so that IDTP, the
//   frames in which an object's detection is on its matched track, is largest;
//   IDF1 = 2 IDTP / (object frames + track frames).
// - ID switches (CLEAR MOT): frames in which an object is on another track than the one it was
//   last on. Among several detections of it in a frame, the one on that last track is its match.
// - Fragmentations (Li et al. 2009, as MOT16 counts them): times an object's trajectory goes
//   from tracked to untracked (every detection of it in the frame dropped by the association)
//   and is tracked again later.
#include <span>
#include <vector>

#include "host/eval/association.h"

namespace odam::eval {

// One ground-truth object; on_identity + elsewhere + dropped = frames.
struct ObjectIdentity {
  int instance = kNoInstance;
  int frames = 0;           // frames in which it was detected
  int tracks = 0;           // distinct tracks its detections joined: the tracks it was split into
  int identity_track = -1;  // the track IDF1's matching gave it, or -1
  int on_identity = 0;      // frames on that track: its share of IDTP
  int elsewhere = 0;        // frames on other tracks only
  int dropped = 0;          // frames with no detection of it on any track
  int switches = 0, fragmentations = 0;
};

struct IdentityScore {
  int idtp = 0;
  int object_frames = 0;  // IDTP + IDFN
  int track_frames = 0;   // IDTP + IDFP: the tracks' detections of known instances
  int switches = 0, fragmentations = 0;
  std::vector<ObjectIdentity> objects;  // by ascending instance, per sequence added

  double idf1() const;
  double idp() const;  // IDTP / track frames
  double idr() const;  // IDTP / object frames
  // Pools another sequence's scores: the counts add up, so idf1() is that of the sums.
  void add(const IdentityScore& other);
};

// The detections of one sequence (its track ids), in any order: `frame` orders them and, within
// a frame, their order decides which of two detections of one object is its match.
IdentityScore identity_scores(std::span<const AssignedDetection> detections);

}  // namespace odam::eval
