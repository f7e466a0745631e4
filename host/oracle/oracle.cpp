#include "host/oracle/oracle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "host/core/camera.h"
#include "host/core/classes.h"
#include "host/core/error.h"
#include "host/eval/association.h"
#include "host/eval/files.h"
#include "host/io/box_yaw.h"
#include "host/io/json_fields.h"
#include "host/oracle/amodal_box.h"
#include "host/oracle/instance_boxes.h"
#include "host/oracle/noise_stream.h"

namespace odam::oracle {
namespace {

constexpr double kPi = std::numbers::pi;

// The kinds of noise, each drawing from its own stream.
enum Kind : uint64_t { kDrop = 1, kBox, kDepth, kSize, kYaw, kFlip, kSpurious, kDepthBias, kSizeBias, kYawBias };

// Where a frame id goes in the key of a per-frame stream, the per-object streams have this, which
// no frame id (32 bits) can be.
constexpr uint64_t kEveryFrame = uint64_t(1) << 40;

// A factor 1 + sigma * N(0, 1), kept above 0.1 so a box never collapses or turns inside out.
double relative(NoiseStream& s, double sigma) { return std::max(0.1, 1 + sigma * s.normal()); }

// The 3D errors of one detection: its depth (the centre along its ray), each size and the yaw,
// of sigmas {relative, relative, degrees}, each drawn from the stream of its kind.
template <typename Stream>
void perturb_3d(Detection& d, const std::array<double, 3>& sigma, const std::array<Kind, 3>& kinds,
                const Stream& stream) {
  if (sigma[0] > 0) {
    NoiseStream s = stream(kinds[0]);
    const double f = relative(s, sigma[0]);
    for (double& c : d.center) c *= f;
  }
  if (sigma[1] > 0) {
    NoiseStream s = stream(kinds[1]);
    for (double& size : d.size) size *= relative(s, sigma[1]);
  }
  if (sigma[2] > 0) {
    NoiseStream s = stream(kinds[2]);
    d.yaw = io::box_yaw(d.yaw + sigma[2] * kPi / 180 * s.normal());
  }
}

void perturb(Detection& d, const OracleNoise& n, const CameraModel& cam, uint64_t frame, int instance,
             OracleStats& stats) {
  const auto stream = [&](Kind kind) { return NoiseStream({n.seed, frame, uint64_t(instance), kind}); };
  const auto object_stream = [&](Kind kind) { return NoiseStream({n.seed, kEveryFrame, uint64_t(instance), kind}); };
  if (n.box_px > 0) {
    NoiseStream s = stream(kBox);
    for (double& side : d.box) side += n.box_px * s.normal();
    const double w = cam.width, h = cam.height;
    d.box = {std::clamp(std::min(d.box[0], d.box[2]), 0.0, w), std::clamp(std::min(d.box[1], d.box[3]), 0.0, h),
             std::clamp(std::max(d.box[0], d.box[2]), 0.0, w), std::clamp(std::max(d.box[1], d.box[3]), 0.0, h)};
  }
  perturb_3d(d, {n.depth_rel, n.size_rel, n.yaw_deg}, {kDepth, kSize, kYaw}, stream);
  perturb_3d(d, {n.depth_bias_rel, n.size_bias_rel, n.yaw_bias_deg}, {kDepthBias, kSizeBias, kYawBias}, object_stream);
  if (n.flip_prob > 0) {
    NoiseStream s = stream(kFlip);
    if (s.uniform() < n.flip_prob) {
      const auto other = uint32_t(s.uniform() * (kNumClasses - 1));
      d.class_id = other >= d.class_id ? other + 1 : other;
      ++stats.flipped;
    }
  }
  d.depth = d.center[2];
}

// A detection of nothing: a random box, class, depth, size and yaw.
Detection spurious(NoiseStream& s, const CameraModel& cam) {
  Detection d;
  d.class_id = uint32_t(s.uniform() * kNumClasses);
  d.score = 1;
  const double w = cam.width * (0.05 + 0.35 * s.uniform()), h = cam.height * (0.05 + 0.35 * s.uniform());
  const double x = (cam.width - w) * s.uniform(), y = (cam.height - h) * s.uniform();
  d.box = {x, y, x + w, y + h};
  const double depth = 1 + 3 * s.uniform();
  d.center = detector::unproject(cam.k, x + w / 2, y + h / 2, depth);
  for (double& size : d.size) size = 0.3 + 0.9 * s.uniform();
  d.yaw = kPi * s.uniform();
  d.depth = d.center[2];
  return d;
}

}  // namespace

std::map<int, OracleObject> read_gt_instances(const std::filesystem::path& path) {
  // The boxes and classes as odam eval reads them; the instance ids beside them, by index.
  const std::vector<eval::GroundTruth> gt = eval::read_ground_truth(path);
  const io::JsonWhere top{path.string(), ""};
  const nlohmann::json objects = io::json_member(io::parse_json_file(path), "objects", top);
  std::map<int, OracleObject> out;
  std::set<std::int64_t> seen;
  for (size_t i = 0; i < gt.size(); ++i) {
    const io::JsonWhere w = (top / "objects")[i];
    const nlohmann::json* id = io::json_optional(objects[i], "instance");
    if (!id) continue;
    const std::int64_t instance = io::json_integer(*id, w / "instance");
    if (instance < 1 || instance > 65535) (w / "instance").fail("expected an id in [1, 65535] (a 16-bit pixel value)");
    if (!seen.insert(instance).second) (w / "instance").fail("instance " + std::to_string(instance) + " is used twice");
    if (gt[i].class_id >= 0) out[int(instance)] = {gt[i].class_id, gt[i].box};
  }
  return out;
}

Oracle::Oracle(std::map<int, OracleObject> objects, const OracleOptions& options, const CameraModel& camera)
    : objects_(std::move(objects)), options_(options), camera_(camera) {}

io::FrameDetections Oracle::frame(uint32_t frame_id, const io::InstanceImage& instances, const Eigen::Matrix4d& t_wc) {
  const OracleNoise& noise = options_.noise;
  const double azimuth = odam::camera_azimuth(t_wc);
  io::FrameDetections out;
  out.frame = frame_id;
  ++stats_.frames;
  for (const InstanceBox& ib : instance_boxes(instances)) {
    const auto object = objects_.find(ib.instance);
    if (object == objects_.end()) {
      ++stats_.unknown;
      continue;
    }
    if (ib.pixels < options_.min_pixels) {
      ++stats_.small;
      continue;
    }
    if (noise.drop_prob > 0 &&
        NoiseStream({noise.seed, frame_id, uint64_t(ib.instance), kDrop}).uniform() < noise.drop_prob) {
      ++stats_.dropped;
      continue;
    }
    Detection d;
    d.class_id = uint32_t(object->second.class_id);
    d.score = 1;
    d.box = ib.box;
    if (options_.amodal) {
      const auto amodal = amodal_box(object->second.box, t_wc, camera_);
      if (!amodal) {
        ++stats_.small;  // visible pixels, but the box's projection is off the image: not detected
        continue;
      }
      d.box = *amodal;
    }
    d.center = odam::world_to_camera(t_wc, object->second.box.center);
    d.size = object->second.box.size;
    d.yaw = io::box_yaw(object->second.box.yaw - azimuth);
    perturb(d, noise, camera_, frame_id, ib.instance, stats_);
    out.detections.push_back(d);
    out.instances.push_back(ib.instance);
  }
  if (noise.spurious_rate > 0) {
    NoiseStream s({noise.seed, frame_id, 0, kSpurious});
    for (int n = s.poisson(noise.spurious_rate); n > 0; --n) {
      out.detections.push_back(spurious(s, camera_));
      out.instances.push_back(kNoInstance);
      ++stats_.spurious;
    }
  }
  for (size_t q = 0; q < out.detections.size(); ++q) out.detections[q].query = uint32_t(q);
  stats_.detections += out.detections.size();
  return out;
}

io::DetectionsFile oracle_detections(const io::Sequence& sequence, const OracleOptions& options, OracleStats* stats) {
  if (!sequence.has_gt_objects())
    throw Error(sequence.gt_objects_path().string() + ": no such file (oracle detections need the ground truth)");
  if (!sequence.has_instances())
    throw Error((sequence.dir() / "gt" / "instances").string() +
                ": no such directory (oracle detections need the instance images gt/instances/<i>.png)");
  CameraModel camera;
  camera.k = sequence.k();
  camera.width = sequence.width();
  camera.height = sequence.height();
  Oracle oracle(read_gt_instances(sequence.gt_objects_path()), options, camera);
  io::DetectionsFile out;
  out.width = sequence.width();
  out.height = sequence.height();
  out.has_3d = out.has_instances = true;
  for (size_t k = 0; k < sequence.size(); ++k) {
    const io::SequenceFrame& f = sequence.frames()[k];
    out.frames.push_back(oracle.frame(f.id, sequence.load_instances(k), f.t_wc));
  }
  if (stats) *stats = oracle.stats();
  return out;
}

}  // namespace odam::oracle
