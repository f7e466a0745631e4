// Oracle detections: exact boxes and 3D attributes without noise, the noise statistics as
// configured, determinism, and the whole sequence read from disk.
#include "host/oracle/oracle.h"
#include "host/core/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <vector>

#include "host/eval/association.h"
#include "host/mapping/tracks.h"
#include "tests/host/io/builders.h"
#include "tests/host/io/tiny_sequence.h"
#include "tests/host/mapping/scene.h"
#include "tests/support/scratch_dir.h"

namespace odam::oracle {
namespace {

using mapping::test::kPi;
using test::error_of;

struct Painted {
  int instance;
  int x1, y1, x2, y2;  // pixels [x1, x2) x [y1, y2)
};

io::InstanceImage paint(uint32_t width, uint32_t height, const std::vector<Painted>& rects) {
  io::InstanceImage im{width, height, std::vector<uint16_t>(size_t(width) * height, 0)};
  for (const Painted& r : rects)
    for (int y = r.y1; y < r.y2; ++y)
      for (int x = r.x1; x < r.x2; ++x) im.ids[size_t(y) * width + size_t(x)] = uint16_t(r.instance);
  return im;
}

// The difference of two yaws of a box (period pi), in [-pi/2, pi/2).
double yaw_difference(double a, double b) {
  const double d = std::fmod(a - b + kPi / 2, kPi);
  return (d < 0 ? d + kPi : d) - kPi / 2;
}

// Six objects of different classes in front of the camera below.
std::map<int, OracleObject> objects() {
  std::map<int, OracleObject> o;
  o[1] = {5, {{3, 1, 0.45}, {0.5, 0.55, 0.9}, 0.4}};
  o[2] = {1, {{4, -1, 0.37}, {0.8, 1.6, 0.74}, 2.0}};
  o[3] = {4, {{5, 0.5, 0.4}, {0.9, 2.0, 0.8}, -1.0}};
  o[4] = {7, {{6, -2, 1.0}, {0.4, 1.2, 2.0}, 3.0}};
  o[5] = {3, {{2.5, -0.5, 0.2}, {0.3, 0.3, 0.4}, 0.0}};
  o[300] = {0, {{3.5, 0, 1.0}, {0.1, 0.6, 0.4}, 1.2}};
  return o;
}

const std::vector<Painted> kRects = {{1, 100, 50, 180, 200},  {2, 200, 260, 330, 400}, {3, 350, 60, 470, 170},
                                     {4, 480, 220, 600, 420}, {5, 40, 300, 90, 380},   {300, 250, 100, 330, 240}};

// Azimuth about -70 degrees: no multiple of 90, so a wrong sign of the yaw conversion shows.
Eigen::Matrix4d camera_pose() { return mapping::test::look_at({0, 0, 1.5}, {4, 1.5, 1}); }

TEST(Oracle, WithoutNoiseBoxesArePaintedRectanglesAnd3dIsTheGroundTruth) {
  std::vector<Painted> rects = kRects;
  rects.push_back({2, 200, 260, 240, 300});  // a second patch of instance 2 inside its box
  rects.push_back({1, 120, 60, 140, 80});
  rects.push_back({300, 260, 110, 262, 112});
  rects.push_back({9, 10, 10, 30, 30});    // no ground-truth object
  rects.push_back({0, 40, 300, 90, 380});  // instance 5 erased but for 5 x 5 = 25 pixels
  rects.push_back({5, 40, 300, 45, 305});
  const io::InstanceImage image = paint(640, 480, rects);

  const CameraModel cam = mapping::test::camera();
  Oracle oracle(objects(), {}, cam);
  const Eigen::Matrix4d t_wc = camera_pose();
  const io::FrameDetections f = oracle.frame(12, image, t_wc);
  EXPECT_EQ(f.frame, 12u);
  ASSERT_EQ(f.instances, (std::vector<int>{1, 2, 3, 4, 300}));
  const std::map<int, OracleObject> gt = objects();
  for (size_t i = 0; i < f.detections.size(); ++i) {
    const Detection& d = f.detections[i];
    const OracleObject& o = gt.at(f.instances[i]);
    const Painted& r =
        *std::find_if(kRects.begin(), kRects.end(), [&](const Painted& p) { return p.instance == f.instances[i]; });
    EXPECT_EQ(d.box, (std::array<double, 4>{double(r.x1), double(r.y1), double(r.x2), double(r.y2)})) << f.instances[i];
    EXPECT_EQ(d.query, i);
    EXPECT_EQ(int(d.class_id), o.class_id);
    EXPECT_EQ(d.score, 1.0);
    EXPECT_EQ(d.size, o.box.size);
    EXPECT_EQ(d.depth, d.center[2]);
    EXPECT_GE(d.yaw, 0);
    EXPECT_LT(d.yaw, kPi);
    // Back to the world by the tracker's own conversion: the ground-truth box.
    const mapping::WorldObservation w = mapping::to_world(d, t_wc, 12);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(w.t_wo[size_t(a)], o.box.center[size_t(a)], 1e-12);
    EXPECT_NEAR(yaw_difference(w.yaw_wo, o.box.yaw), 0, 1e-12);
    EXPECT_NEAR(odam::iou({w.t_wo, w.dims, w.yaw_wo}, o.box), 1, 1e-9);
  }
  EXPECT_EQ(oracle.stats().small, 1u);
  EXPECT_EQ(oracle.stats().unknown, 1u);
  EXPECT_EQ(oracle.stats().detections, 5u);
  EXPECT_EQ(oracle.stats().dropped + oracle.stats().flipped + oracle.stats().spurious, 0u);
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }
double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

// 400 frames of the same view: 2400 candidate detections. Every tolerance is at least 4 standard
// errors of the estimate it bounds.
TEST(Oracle, NoiseStatisticsAreAsConfigured) {
  OracleOptions o;
  o.noise = {.box_px = 3,
             .depth_rel = 0.1,
             .size_rel = 0.05,
             .yaw_deg = 10,
             .flip_prob = 0.3,
             .drop_prob = 0.2,
             .spurious_rate = 1.5,
             .seed = 7};
  const CameraModel cam = mapping::test::camera();
  Oracle noisy(objects(), o, cam), exact(objects(), {}, cam);
  const io::InstanceImage image = paint(640, 480, kRects);
  const Eigen::Matrix4d t_wc = camera_pose();
  const std::map<int, OracleObject> gt = objects();
  const io::FrameDetections truth = exact.frame(0, image, t_wc);
  std::map<int, const Detection*> by_instance;
  for (size_t i = 0; i < truth.detections.size(); ++i) by_instance[truth.instances[i]] = &truth.detections[i];

  constexpr int kFrames = 400;
  std::vector<double> side, depth, size, yaw;
  size_t kept = 0, flips = 0, spurious = 0;
  std::map<int, int> flipped_to;
  for (uint32_t frame = 0; frame < kFrames; ++frame) {
    const io::FrameDetections f = noisy.frame(frame, image, t_wc);
    for (size_t i = 0; i < f.detections.size(); ++i) {
      const Detection& d = f.detections[i];
      if (f.instances[i] == kNoInstance) {
        ++spurious;
        EXPECT_LT(d.class_id, 8u);
        EXPECT_TRUE(d.box[0] >= 0 && d.box[1] >= 0 && d.box[2] <= 640 && d.box[3] <= 480 && d.box[0] < d.box[2]);
        EXPECT_TRUE(d.center[2] >= 1 && d.center[2] <= 4);
        const Eigen::Vector3d p = cam.k * Eigen::Vector3d(d.center[0], d.center[1], d.center[2]) / d.center[2];
        EXPECT_NEAR(p.x(), (d.box[0] + d.box[2]) / 2, 1e-9);  // at the box centre's ray
        continue;
      }
      const Detection& e = *by_instance.at(f.instances[i]);
      ++kept;
      for (int s = 0; s < 4; ++s) side.push_back(d.box[size_t(s)] - e.box[size_t(s)]);
      const Eigen::Vector3d c(d.center[0], d.center[1], d.center[2]), ce(e.center[0], e.center[1], e.center[2]);
      depth.push_back(c.norm() / ce.norm() - 1);
      EXPECT_NEAR((c.normalized() - ce.normalized()).norm(), 0, 1e-12);  // along the same ray
      for (int a = 0; a < 3; ++a) size.push_back(d.size[size_t(a)] / e.size[size_t(a)] - 1);
      yaw.push_back(yaw_difference(d.yaw, e.yaw) * 180 / kPi);
      if (d.class_id != e.class_id) {
        ++flips;
        ++flipped_to[int(d.class_id)];
      }
    }
  }
  const double candidates = 6.0 * kFrames;
  EXPECT_NEAR(double(noisy.stats().dropped) / candidates, 0.2, 0.04);
  EXPECT_EQ(noisy.stats().dropped + kept, size_t(candidates));
  EXPECT_NEAR(double(flips) / double(kept), 0.3, 0.05);
  EXPECT_EQ(noisy.stats().flipped, flips);
  // A flip goes to each of the 7 other classes evenly: class c receives 1/7 of the flips of
  // every true class but itself, (6 - [c is a true class]) / 42 of all flips.
  std::set<int> true_classes;
  for (const auto& [id, obj] : gt) true_classes.insert(obj.class_id);
  for (int c = 0; c < 8; ++c)
    EXPECT_NEAR(double(flipped_to[c]) / double(flips), (6.0 - double(true_classes.count(c))) / 42, 0.06) << c;
  EXPECT_NEAR(mean(side), 0, 0.15);
  EXPECT_NEAR(stddev(side), 3, 0.15);
  EXPECT_NEAR(mean(depth), 0, 0.01);
  EXPECT_NEAR(stddev(depth), 0.1, 0.006);
  EXPECT_NEAR(mean(size), 0, 0.005);
  EXPECT_NEAR(stddev(size), 0.05, 0.003);
  EXPECT_NEAR(mean(yaw), 0, 1);
  EXPECT_NEAR(stddev(yaw), 10, 0.6);
  EXPECT_NEAR(double(spurious) / kFrames, 1.5, 0.25);
  EXPECT_EQ(noisy.stats().spurious, spurious);
}

bool same(const io::FrameDetections& a, const io::FrameDetections& b) {
  if (a.instances != b.instances || a.detections.size() != b.detections.size()) return false;
  for (size_t i = 0; i < a.detections.size(); ++i) {
    const Detection &x = a.detections[i], &y = b.detections[i];
    if (x.class_id != y.class_id || x.box != y.box || x.center != y.center || x.size != y.size || x.yaw != y.yaw)
      return false;
  }
  return true;
}

TEST(Oracle, NoiseIsDeterministicPerSeedFrameAndInstance) {
  OracleOptions o;
  o.noise = {.box_px = 2,
             .depth_rel = 0.1,
             .size_rel = 0.1,
             .yaw_deg = 5,
             .flip_prob = 0.2,
             .drop_prob = 0.2,
             .spurious_rate = 1,
             .seed = 11};
  const CameraModel cam = mapping::test::camera();
  const io::InstanceImage image = paint(640, 480, kRects);
  const Eigen::Matrix4d t_wc = camera_pose();
  Oracle a(objects(), o, cam), b(objects(), o, cam);
  for (uint32_t f = 0; f < 5; ++f) a.frame(f, image, t_wc);
  // Frame 5 alone, after frames 0-4: the same detections (a stride does not reshuffle noise).
  EXPECT_TRUE(same(a.frame(5, image, t_wc), b.frame(5, image, t_wc)));
  OracleOptions other = o;
  other.noise.seed = 12;
  EXPECT_FALSE(same(Oracle(objects(), other, cam).frame(5, image, t_wc), b.frame(5, image, t_wc)));
  // Turning the drops off keeps every other draw: the kept detections are unchanged.
  OracleOptions no_drop = o;
  no_drop.noise.drop_prob = 0;
  const io::FrameDetections with = b.frame(6, image, t_wc),
                            without = Oracle(objects(), no_drop, cam).frame(6, image, t_wc);
  for (size_t i = 0; i < with.detections.size(); ++i) {
    if (with.instances[i] == kNoInstance) continue;
    const auto j = size_t(std::find(without.instances.begin(), without.instances.end(), with.instances[i]) -
                          without.instances.begin());
    ASSERT_LT(j, without.instances.size());
    EXPECT_EQ(with.detections[i].box, without.detections[j].box);
    EXPECT_EQ(with.detections[i].center, without.detections[j].center);
  }
}

TEST(Oracle, CorrelatedErrorsAreTheSameInEveryFrameAndDifferBetweenObjects) {
  OracleOptions o;
  o.noise = {.depth_bias_rel = 0.2, .size_bias_rel = 0.1, .yaw_bias_deg = 10, .seed = 3};
  const CameraModel cam = mapping::test::camera();
  const io::InstanceImage image = paint(640, 480, kRects);
  const Eigen::Matrix4d t_wc = camera_pose();
  Oracle biased(objects(), o, cam), exact(objects(), {}, cam);
  const io::FrameDetections truth = exact.frame(0, image, t_wc), first = biased.frame(0, image, t_wc);
  ASSERT_EQ(first.detections.size(), truth.detections.size());
  std::vector<double> depth_factor;
  for (size_t i = 0; i < truth.detections.size(); ++i)
    depth_factor.push_back(first.detections[i].center[2] / truth.detections[i].center[2]);
  // Each object keeps its own error, frame after frame; the centre stays on its ray.
  for (uint32_t frame = 1; frame < 20; ++frame) {
    const io::FrameDetections f = biased.frame(frame, image, t_wc);
    ASSERT_EQ(f.detections.size(), truth.detections.size());
    for (size_t i = 0; i < f.detections.size(); ++i) {
      const Detection &d = f.detections[i], &t = truth.detections[i];
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(d.center[size_t(a)], depth_factor[i] * t.center[size_t(a)], 1e-12);
        EXPECT_DOUBLE_EQ(d.size[size_t(a)], first.detections[i].size[size_t(a)]);
      }
      EXPECT_DOUBLE_EQ(d.yaw, first.detections[i].yaw);
      EXPECT_EQ(d.box, t.box);  // the boxes are untouched
    }
  }
  // Six objects, six different errors, of about the configured spread.
  std::sort(depth_factor.begin(), depth_factor.end());
  EXPECT_EQ(std::adjacent_find(depth_factor.begin(), depth_factor.end()), depth_factor.end());
  EXPECT_GT(depth_factor.back() - depth_factor.front(), 0.05);
  EXPECT_LT(depth_factor.back() - depth_factor.front(), 1.6);  // 8 sigmas
}

TEST(Oracle, CorrelatedErrorsAddToThePerFrameNoiseWithoutChangingItsDraws) {
  // With per-frame depth noise and a depth bias, the ratio to the per-frame-only detection is
  // the object's bias: the same in every frame.
  OracleOptions per_frame;
  per_frame.noise = {.depth_rel = 0.1, .seed = 5};
  OracleOptions both = per_frame;
  both.noise.depth_bias_rel = 0.2;
  const CameraModel cam = mapping::test::camera();
  const io::InstanceImage image = paint(640, 480, kRects);
  const Eigen::Matrix4d t_wc = camera_pose();
  Oracle a(objects(), per_frame, cam), b(objects(), both, cam);
  std::vector<double> ratio;
  for (uint32_t frame = 0; frame < 10; ++frame) {
    const io::FrameDetections fa = a.frame(frame, image, t_wc), fb = b.frame(frame, image, t_wc);
    ASSERT_EQ(fa.detections.size(), fb.detections.size());
    for (size_t i = 0; i < fa.detections.size(); ++i) {
      const double r = fb.detections[i].center[2] / fa.detections[i].center[2];
      if (frame == 0)
        ratio.push_back(r);
      else
        EXPECT_NEAR(r, ratio[i], 1e-12) << "object " << i << ", frame " << frame;
    }
  }
}

class OracleSequence : public test::ScratchDirTest {};

TEST_F(OracleSequence, ReadsInstancesAndGroundTruthFromTheSequence) {
  test::TinySequence s(dir() / "seq");
  Eigen::Matrix3d k;
  k << 50, 0, 32, 0, 50, 24, 0, 0, 1;
  s.intrinsics(k);
  // The aligned world is the raw one shifted by 5 along x: the camera-frame centres must come
  // from A * pose.
  s.text("axis_alignment.txt", "1 0 0 5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  Eigen::Matrix4d raw = mapping::test::look_at({0, 0, 1.5}, {3, 1, 1});
  for (int f = 0; f < 3; ++f) {
    const std::string stem = std::to_string(f);
    s.color(stem + ".png", 64, 48);
    raw(1, 3) = 0.1 * f;
    s.pose(stem, raw);
    cv::Mat ids(48, 64, CV_16UC1, cv::Scalar(0));
    ids(cv::Rect(10 + f, 5, 20, 30)).setTo(1);  // columns 10+f .. 29+f, rows 5 .. 34
    ids(cv::Rect(40, 20, 8, 10)).setTo(1000);
    s.instances(stem, ids);
  }
  s.objects(
      {{{"class", "chair"}, {"instance", 1}, {"center", {8, 0.5, 0.45}}, {"size", {0.5, 0.5, 0.9}}, {"yaw", 0.3}},
       {{"class", "display"}, {"instance", 1000}, {"center", {8.5, -0.5, 1}}, {"size", {0.1, 0.5, 0.3}}, {"yaw", 1}},
       {{"class", "lamp"}, {"instance", 2}, {"center", {0, 0, 0}}, {"size", {1, 1, 1}}, {"yaw", 0}},
       {{"class", "table"}, {"center", {0, 0, 0}}, {"size", {1, 1, 1}}, {"yaw", 0}}});
  const io::Sequence seq(s.dir());
  OracleOptions o;
  o.min_pixels = 10;
  const io::DetectionsFile dets = oracle_detections(seq, o);
  EXPECT_EQ(dets.width, 64u);
  EXPECT_TRUE(dets.has_3d && dets.has_instances);
  ASSERT_EQ(dets.frames.size(), 3u);
  for (uint32_t f = 0; f < 3; ++f) {
    const io::FrameDetections& fd = dets.frames[f];
    EXPECT_EQ(fd.frame, f);
    ASSERT_EQ(fd.instances, (std::vector<int>{1, 1000}));
    EXPECT_EQ(fd.detections[0].box, (std::array<double, 4>{10.0 + f, 5, 30.0 + f, 35}));
    EXPECT_EQ(fd.detections[1].box, (std::array<double, 4>{40, 20, 48, 30}));
    EXPECT_EQ(fd.detections[1].class_id, 0u);
    const auto w = mapping::to_world(fd.detections[0], seq.frames()[f].t_wc, f);
    EXPECT_NEAR(w.t_wo[0], 8, 1e-12);
    EXPECT_NEAR(w.t_wo[1], 0.5, 1e-12);
    EXPECT_NEAR(yaw_difference(w.yaw_wo, 0.3), 0, 1e-12);
    // In the raw (unaligned) frame the chair is 5 m nearer: 3 m ahead of the camera, not 8.
    EXPECT_NEAR(fd.detections[0].center[2], (Eigen::Vector3d(3, 0.5 - 0.1 * f, 0.45 - 1.5)).dot(raw.block<3, 1>(0, 2)),
                1e-12);
  }
  std::filesystem::remove(s.dir() / "gt/objects.json");
  EXPECT_EQ(error_of([&] { oracle_detections(io::Sequence(s.dir()), o); }),
            (s.dir() / "gt/objects.json").string() + ": no such file (oracle detections need the ground truth)");
}

TEST_F(OracleSequence, GroundTruthInstanceIdsAreChecked) {
  const auto bad = [&](const std::string& objects) {
    const auto path = write("objects.json", R"({"objects": [)" + objects + "]}");
    return error_of([&] { read_gt_instances(path); });
  };
  const std::string box = R"("center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0)";
  EXPECT_EQ(
      bad(R"({"class": "chair", "instance": 0, )" + box + "}"),
      (dir() / "objects.json").string() + ": objects[0].instance: expected an id in [1, 65535] (a 16-bit pixel value)");
  EXPECT_EQ(bad(R"({"class": "chair", "instance": 3, )" + box + R"(}, {"class": "lamp", "instance": 3, )" + box + "}"),
            (dir() / "objects.json").string() + ": objects[1].instance: instance 3 is used twice");
  EXPECT_EQ(bad(R"({"class": "chair", "instance": "a", )" + box + "}"),
            (dir() / "objects.json").string() + ": objects[0].instance: expected an integer");
  EXPECT_EQ(bad(R"({"class": "chair", "instance": 1, "center": [0, 0], "size": [1, 1, 1], "yaw": 0})"),
            (dir() / "objects.json").string() + ": objects[0].center: expected 3 numbers");
}

}  // namespace
}  // namespace odam::oracle
