// The tracker on a simulated sequence (IoU baseline, compared with the ground-truth identities),
// through the GNN callback, and by ground-truth instance.
#include "host/mapping/tracker.h"
#include "host/core/camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>

#include "host/eval/association.h"
#include "tests/host/mapping/scene.h"

namespace odam::mapping {
namespace {

using test::camera;
using test::kPi;
using test::look_at;

struct GtObject {
  uint32_t class_id;
  Eigen::Vector3d center, size;
  double yaw;
};

// The detection of a ground-truth object, if all its corners are in front of the camera and
// its centre projects into the image; noise on centre, size and yaw in the camera frame.
std::optional<Detection> observe(const GtObject& g, const Eigen::Matrix4d& t_wc, const CameraModel& cam,
                                 std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  const Eigen::Matrix3d r_cw = t_wc.block<3, 3>(0, 0).transpose();
  const Eigen::Vector3d t_cw = -r_cw * t_wc.block<3, 1>(0, 3);
  const Eigen::Matrix3d r_wo = Eigen::AngleAxisd(g.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Detection d;
  d.class_id = g.class_id;
  d.score = 0.7 + 0.2 * std::abs(std::sin(g.center.x()));
  double x1 = 1e9, y1 = 1e9, x2 = -1e9, y2 = -1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1 ? 0.5 : -0.5) * g.size.x(), (c & 2 ? 0.5 : -0.5) * g.size.y(),
                                 (c & 4 ? 0.5 : -0.5) * g.size.z());
    const Eigen::Vector3d p = r_cw * (r_wo * corner + g.center) + t_cw;
    if (p.z() < 0.1) return std::nullopt;
    const Eigen::Vector3d uv = cam.k * (p / p.z());
    x1 = std::min(x1, uv.x());
    y1 = std::min(y1, uv.y());
    x2 = std::max(x2, uv.x());
    y2 = std::max(y2, uv.y());
  }
  const Eigen::Vector3d c = r_cw * g.center + t_cw;
  const Eigen::Vector3d uv = cam.k * (c / c.z());
  if (uv.x() < 0 || uv.x() > cam.width || uv.y() < 0 || uv.y() > cam.height) return std::nullopt;
  d.box = {std::max(x1, 0.0), std::max(y1, 0.0), std::min(x2, double(cam.width)), std::min(y2, double(cam.height))};
  for (int a = 0; a < 3; ++a) {
    d.center[size_t(a)] = c[a] + 0.02 * n(rng);
    d.size[size_t(a)] = g.size[a] + 0.02 * n(rng);
  }
  // What the detector sees: yaw about the camera's up axis, folded into its [0, pi) bins.
  const double yaw_co = g.yaw - camera_azimuth(t_wc) + 0.05 * n(rng);
  d.yaw = yaw_co - kPi * std::floor(yaw_co / kPi);
  return d;
}

// n detections of one class in a row along x, `spacing` apart at depth 3, scores descending from
// 0.9 (so the tracker keeps them in input order).
std::vector<Detection> detections_in_a_row(size_t n, double spacing) {
  std::vector<Detection> dets(n);
  for (size_t k = 0; k < n; ++k) {
    dets[k].score = 0.9 - 0.1 * double(k);
    dets[k].center = {spacing * double(k), 0, 3};
    dets[k].size = {0.3, 0.3, 0.3};
  }
  return dets;
}

TEST(MappingSim, IouTrackerFollowsTheGroundTruthIdentities) {
  // 5 objects of 3 classes (0 chair, 1 table, 2 sofa) in a 6 x 5 m room.
  const std::vector<GtObject> objects{{0, {1.0, 1.0, 0.45}, {0.5, 0.5, 0.9}, 0.3},
                                      {0, {1.9, 1.3, 0.45}, {0.5, 0.5, 0.9}, 1.0},
                                      {1, {3.0, 2.5, 0.40}, {1.2, 0.8, 0.8}, 0.2},
                                      {2, {4.5, 4.0, 0.45}, {2.0, 0.9, 0.9}, 1.4},
                                      {1, {1.5, 4.0, 0.40}, {1.0, 1.0, 0.8}, 0.0}};
  const CameraModel cam = camera();
  std::mt19937 rng(11);
  Tracker tracker;
  constexpr uint32_t kFrames = 40;
  // (object or -1 for the spurious detection) -> the track each of its detections went to.
  std::map<int, std::vector<int>> assigned;
  size_t missed = 0;
  for (uint32_t f = 0; f < kFrames; ++f) {
    // Along an arc around the room centre, 1.5 m high, looking at the centre of the floor.
    const double theta = -kPi / 2 + 1.2 * kPi * f / (kFrames - 1);
    const Eigen::Vector3d eye(3.0 + 3.2 * std::cos(theta), 2.5 + 3.0 * std::sin(theta),
                              1.5 + 0.1 * std::sin(3 * theta));
    const Eigen::Matrix4d t_wc = look_at(eye, {3.0, 2.5, 0.3});
    std::vector<Detection> dets;
    std::vector<int> truth;
    for (size_t o = 0; o < objects.size(); ++o) {
      const auto d = observe(objects[o], t_wc, cam, rng);
      if (!d) continue;
      if ((f + 3 * o) % 7 == 0) {  // missed now and then
        ++missed;
        continue;
      }
      dets.push_back(*d);
      truth.push_back(int(o));
    }
    if (f == 20) {  // one spurious detection, 0.8 m in front of the camera, in the air
      Detection s;
      s.class_id = 2;
      s.score = 0.65;
      s.box = {300, 220, 340, 260};
      s.center = {0, 0, 0.8};
      s.size = {0.3, 0.3, 0.3};
      dets.push_back(s);
      truth.push_back(-1);
    }
    const std::vector<int> ids = tracker.step({f, dets, t_wc, cam});
    ASSERT_EQ(ids.size(), dets.size());
    for (size_t k = 0; k < dets.size(); ++k) assigned[truth[k]].push_back(ids[k]);
  }

  // Every object seen, all its detections in one track, and no track shared.
  size_t detections = 0, pure = 0;
  std::map<int, int> owner;  // track -> object
  for (const auto& [object, ids] : assigned) {
    ASSERT_GE(ids.size(), object < 0 ? 1u : 5u) << "object " << object;
    std::map<int, size_t> count;
    for (int id : ids) ++count[id];
    const auto best =
        std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; });
    EXPECT_EQ(count.size(), 1u) << "object " << object << " split over " << count.size() << " tracks";
    EXPECT_NE(best->first, -1);
    EXPECT_FALSE(owner.count(best->first)) << "track " << best->first << " holds two objects";
    owner[best->first] = object;
    detections += ids.size();
    pure += best->second;
  }
  EXPECT_EQ(assigned.size(), objects.size() + 1);
  EXPECT_EQ(tracker.store().size(), objects.size() + 1);  // the spurious detection's own track
  // The store agrees: each track's frames are those of its object's detections.
  for (const auto& [track, object] : owner)
    EXPECT_EQ(frame_ids(tracker.store().tracks()[size_t(track)]).size(), assigned[object].size());
  const double purity = double(pure) / double(detections);
  EXPECT_EQ(purity, 1.0);
  std::printf(
      "simulated sequence: %u frames, %zu detections (%zu missed, 1 spurious), %zu tracks for %zu objects, "
      "purity %.3f\n",
      kFrames, detections, missed, tracker.store().size(), objects.size(), purity);
  ::testing::Test::RecordProperty("purity", std::to_string(purity));
  ::testing::Test::RecordProperty("tracks", std::to_string(tracker.store().size()));
}

TEST(MappingSim, GnnCallbackDrivesTheDecisions) {
  // A stand-in GNN: detection j goes to track j (p 0.9) while there are tracks, detection m
  // starts a track (dustbin 0.9), any further one is dropped (dustbin 0.3).
  size_t calls = 0;
  auto gnn = [&](std::span<const associator::Track> tracks, std::span<const associator::Observation> dets) {
    ++calls;
    const auto m = uint32_t(tracks.size()), n = uint32_t(dets.size());
    for (const associator::Track& t : tracks) EXPECT_LE(t.size(), associator::kWindow);
    associator::LogAssignment z{m, n, std::vector<float>(size_t(m + 1) * (n + 1), std::log(0.01f))};
    for (uint32_t j = 0; j < n; ++j) {
      if (j < m)
        z.values[size_t(j) * (n + 1) + j] = std::log(0.9f);
      else
        z.values[size_t(m) * (n + 1) + j] = std::log(j == m ? 0.9f : 0.3f);
    }
    return z;
  };
  Tracker tracker(gnn);
  const CameraModel cam = camera();
  const Eigen::Matrix4d t_wc = look_at({0, -3, 1}, {0, 0, 1});
  const std::vector<Detection> dets = detections_in_a_row(4, 0.3);
  // Frame 0: the first frame with detections starts a track each, no GNN call.
  EXPECT_EQ(tracker.step({0, std::span(dets).first(2), t_wc, cam}), (std::vector<int>{0, 1}));
  EXPECT_EQ(calls, 0u);
  // Frame 1: dets 0, 1 attached, det 2 a new track, det 3 dropped.
  EXPECT_EQ(tracker.step({1, dets, t_wc, cam}), (std::vector<int>{0, 1, 2, -1}));
  EXPECT_EQ(calls, 1u);
  ASSERT_EQ(tracker.store().size(), 3u);
  EXPECT_EQ(frame_ids(tracker.store().tracks()[0]), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(frame_ids(tracker.store().tracks()[2]), (std::vector<uint32_t>{1}));
  // No detections: nothing happens.
  EXPECT_TRUE(tracker.step({2, {}, t_wc, cam}).empty());
  EXPECT_EQ(calls, 1u);
}

// A stand-in GNN that gives detection j the fate fates[j]: a track index (p 0.9), kNew (dustbin
// 0.9: a new track) or kDrop (dustbin 0.3, matched to nothing: dropped).
constexpr int kNew = -1, kDrop = -2;
GnnAssociate scripted_gnn(std::vector<int> fates) {
  return [fates](std::span<const associator::Track> tracks, std::span<const associator::Observation> dets) {
    const auto m = uint32_t(tracks.size()), n = uint32_t(dets.size());
    associator::LogAssignment z{m, n, std::vector<float>(size_t(m + 1) * (n + 1), std::log(0.01f))};
    for (uint32_t j = 0; j < n; ++j) {
      if (fates[j] >= 0)
        z.values[size_t(fates[j]) * (n + 1) + j] = std::log(0.9f);
      else
        z.values[size_t(m) * (n + 1) + j] = std::log(fates[j] == kNew ? 0.9f : 0.3f);
    }
    return z;
  };
}

TEST(MappingSim, GnnChecksRefuseAttachmentsWithoutOverlapAndFallBackTo3dIou) {
  const CameraModel cam = camera();
  const Eigen::Matrix4d t_wc = look_at({0, -3, 1}, {0, 0, 1});
  // Frame 0 starts tracks 0, 1 (class 0) and 2 (class 1), 0.3 m cubes 1.5 m apart.
  std::vector<Detection> first = detections_in_a_row(3, 1.5);
  first[2].class_id = 1;
  // Frame 1: the same places plus a fourth 1.5 m further, all class 0. The GNN sends det 0 to
  // track 1 (no overlap: refused; the fallback gives it track 0, which it covers), det 1 to a new
  // track (the fallback gives it track 1), det 2 to track 2 (another class: refused, and no free
  // class-0 track overlaps it, so it starts track 3), and drops det 3 (nothing overlaps it).
  const std::vector<Detection> second = detections_in_a_row(4, 1.5);
  const std::vector<int> fates{1, kNew, 2, kDrop};

  Tracker checked(scripted_gnn(fates), {.checks = true});
  checked.step({0, first, t_wc, cam});
  EXPECT_EQ(checked.step({1, second, t_wc, cam}), (std::vector<int>{0, 1, 3, -1}));
  EXPECT_EQ(checked.gnn_counts().attached, 0u);
  EXPECT_EQ(checked.gnn_counts().gate_refused, 2u);
  EXPECT_EQ(checked.gnn_counts().iou_attached, 2u);

  // Unchecked, the released rule stands as the GNN said.
  Tracker plain(scripted_gnn(fates));
  plain.step({0, first, t_wc, cam});
  EXPECT_EQ(plain.step({1, second, t_wc, cam}), (std::vector<int>{1, 3, 2, -1}));
  EXPECT_EQ(plain.gnn_counts().attached, 2u);
  EXPECT_EQ(plain.gnn_counts().gate_refused, 0u);
  EXPECT_EQ(plain.gnn_counts().iou_attached, 0u);
}

TEST(MappingSim, GnnChecksKeepAnAttachmentThatOverlapsItsTrack) {
  const CameraModel cam = camera();
  const Eigen::Matrix4d t_wc = look_at({0, -3, 1}, {0, 0, 1});
  const std::vector<Detection> first = detections_in_a_row(2, 0.2);  // 0.3 m cubes overlapping by a third
  std::vector<Detection> second = first;
  // The GNN swaps them: each still overlaps the other's track (IoU 0.1 / 0.5), so both stand.
  Tracker checked(scripted_gnn({1, 0}), {.checks = true});
  checked.step({0, first, t_wc, cam});
  EXPECT_EQ(checked.step({1, second, t_wc, cam}), (std::vector<int>{1, 0}));
  EXPECT_EQ(checked.gnn_counts().attached, 2u);
  EXPECT_EQ(checked.gnn_counts().gate_refused, 0u);
}

TEST(MappingSim, ByInstanceFollowsTheGivenInstancesWhereverTheBoxesAre) {
  Tracker tracker{ByInstance{}};
  const CameraModel cam = camera();
  const Eigen::Matrix4d t_wc = look_at({0, -3, 1}, {0, 0, 1});
  // 1.5 m apart, so no geometric rule would put two of them in one track: only the instances decide.
  const std::vector<Detection> dets = detections_in_a_row(4, 1.5);
  const int none = kNoInstance;
  // Frame 0: instances 7 and 4 start tracks 0 and 1; the detection of nothing starts track 2.
  const std::vector<int> first{7, 4, none};
  EXPECT_EQ(tracker.step({0, std::span(dets).first(3), t_wc, cam, first}), (std::vector<int>{0, 1, 2}));
  // Frame 1: swapped positions still follow the instances; the second detection of instance 4
  // in the frame is dropped; a new instance starts track 3.
  const std::vector<int> second{4, 7, 4, 9};
  EXPECT_EQ(tracker.step({1, dets, t_wc, cam, second}), (std::vector<int>{1, 0, -1, 3}));
  ASSERT_EQ(tracker.store().size(), 4u);
  EXPECT_EQ(frame_ids(tracker.store().tracks()[0]), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(frame_ids(tracker.store().tracks()[2]), (std::vector<uint32_t>{0}));
  // A detection of nothing never joins an earlier track.
  const std::vector<int> third{none};
  EXPECT_EQ(tracker.step({2, std::span(dets).first(1), t_wc, cam, third}), (std::vector<int>{4}));
  // Instances that do not match the detections are an error, not a guess.
  EXPECT_THROW(tracker.step({3, dets, t_wc, cam, third}), std::invalid_argument);
}

}  // namespace
}  // namespace odam::mapping
