#include "host/eval/identity.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "host/core/hungarian.h"

namespace odam::eval {
namespace {

double ratio(int num, int den) { return den == 0 ? 0.0 : static_cast<double>(num) / den; }

// The tracks an object's detections joined in one frame, in detection order (empty: dropped).
struct ObjectFrame {
  uint32_t frame = 0;
  std::vector<int> tracks;
};

// Each object's frames in ascending order, from detections with a known instance.
std::map<int, std::vector<ObjectFrame>> trajectories(std::span<const AssignedDetection> detections) {
  std::vector<AssignedDetection> known;
  for (const auto& d : detections)
    if (d.instance >= 0) known.push_back(d);
  std::stable_sort(known.begin(), known.end(),
                   [](const AssignedDetection& a, const AssignedDetection& b) { return a.frame < b.frame; });
  std::map<int, std::vector<ObjectFrame>> out;
  for (const auto& d : known) {
    auto& frames = out[d.instance];
    if (frames.empty() || frames.back().frame != d.frame) frames.push_back({d.frame, {}});
    if (d.track >= 0) frames.back().tracks.push_back(d.track);
  }
  return out;
}

bool holds(const std::vector<int>& tracks, int t) { return std::find(tracks.begin(), tracks.end(), t) != tracks.end(); }

// Switches and fragmentations of one object along its frames.
void count_breaks(const std::vector<ObjectFrame>& frames, ObjectIdentity& o) {
  int last = -1;
  bool gap = false;  // untracked since the last tracked frame
  for (const ObjectFrame& f : frames) {
    if (f.tracks.empty()) {
      gap = last >= 0;
      continue;
    }
    if (gap) ++o.fragmentations;
    gap = false;
    const int match = holds(f.tracks, last) ? last : f.tracks.front();
    if (last >= 0 && match != last) ++o.switches;
    last = match;
  }
}

}  // namespace

double IdentityScore::idf1() const { return ratio(2 * idtp, object_frames + track_frames); }
double IdentityScore::idp() const { return ratio(idtp, track_frames); }
double IdentityScore::idr() const { return ratio(idtp, object_frames); }

void IdentityScore::add(const IdentityScore& other) {
  idtp += other.idtp;
  object_frames += other.object_frames;
  track_frames += other.track_frames;
  switches += other.switches;
  fragmentations += other.fragmentations;
  objects.insert(objects.end(), other.objects.begin(), other.objects.end());
}

IdentityScore identity_scores(std::span<const AssignedDetection> detections) {
  IdentityScore s;
  for (const auto& d : detections) s.track_frames += d.instance >= 0 && d.track >= 0;
  const auto objects = trajectories(detections);

  // overlap[(object, track)]: the frames in which the object has a detection on the track.
  std::map<std::pair<int, int>, int> overlap;
  std::map<int, int> column;  // track -> column of the matching
  for (const auto& [instance, frames] : objects)
    for (const ObjectFrame& f : frames)
      for (const int t : std::set<int>(f.tracks.begin(), f.tracks.end())) {
        ++overlap[{instance, t}];
        column.emplace(t, 0);
      }
  std::vector<int> track_of_column;
  for (auto& [t, c] : column) {
    c = int(track_of_column.size());
    track_of_column.push_back(t);
  }
  // The identity matching: the largest total overlap, as the smallest total of its negation.
  const size_t rows = objects.size(), cols = track_of_column.size();
  std::vector<double> cost(rows * cols, 0.0);
  size_t r = 0;
  for (const auto& [instance, frames] : objects) {
    for (size_t c = 0; c < cols; ++c)
      if (const auto it = overlap.find({instance, track_of_column[c]}); it != overlap.end())
        cost[r * cols + c] = -it->second;
    ++r;
  }
  const std::vector<int> match = cols == 0 ? std::vector<int>(rows, -1) : odam::hungarian(cost, rows, cols);

  r = 0;
  for (const auto& [instance, frames] : objects) {
    ObjectIdentity o;
    o.instance = instance;
    o.frames = int(frames.size());
    // A zero-overlap pairing is no match: the object shares no frame with that track.
    if (match[r] >= 0 && cost[r * cols + match[r]] < 0) o.identity_track = track_of_column[match[r]];
    std::set<int> tracks;
    for (const ObjectFrame& f : frames) {
      tracks.insert(f.tracks.begin(), f.tracks.end());
      if (f.tracks.empty())
        ++o.dropped;
      else if (holds(f.tracks, o.identity_track))
        ++o.on_identity;
      else
        ++o.elsewhere;
    }
    o.tracks = int(tracks.size());
    count_breaks(frames, o);
    s.idtp += o.on_identity;
    s.object_frames += o.frames;
    s.switches += o.switches;
    s.fragmentations += o.fragmentations;
    s.objects.push_back(o);
    ++r;
  }
  return s;
}

}  // namespace odam::eval
