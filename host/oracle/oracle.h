#pragma once
// Oracle detections (docs/data.md, "Oracle detections"): per frame, one detection per
// ground-truth instance visible in gt/instances/<i>.png, with its modal (or amodal) 2D box, its class, score
// 1, its instance id and the ground-truth box in the camera frame (centre, size, yaw_co, the
// convention of host/mapping/tracks.h, so mapping::to_world gives the world box back, its yaw
// modulo pi). Optional seeded noise on each part. The noise of a detection depends only on the
// seed, the frame id, the instance id and the kind of noise (a correlated error on the seed, the
// instance id and its kind), so changing one noise setting, the stride or the frame range leaves
// the other draws as they were.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>

#include "host/core/box3d.h"
#include "host/core/camera.h"
#include "host/io/detections_file.h"
#include "host/io/sequence.h"
#include "host/mapping/tracks.h"

namespace odam::oracle {

// All off by default: the exact oracle.
struct OracleNoise {
  double box_px = 0;         // sigma (pixels) of a Gaussian added to each box side
  double depth_rel = 0;      // sigma of the relative depth error; the centre moves along its ray
  double size_rel = 0;       // sigma of the relative error of each size
  double yaw_deg = 0;        // sigma (degrees) of the yaw error
  double flip_prob = 0;      // chance of a flip to a uniformly drawn other evaluation class
  double drop_prob = 0;      // chance that a detection is dropped
  double spurious_rate = 0;  // mean number (Poisson, <= 30) of spurious detections per frame
  // Correlated errors, as a trained detector makes them: its error on an object is much the same
  // from every view. Each is drawn once per instance (the same in every frame) and applied on
  // top of the per-frame noise above.
  double depth_bias_rel = 0;  // sigma of the object's relative depth error
  double size_bias_rel = 0;   // sigma of the object's relative error of each size
  double yaw_bias_deg = 0;    // sigma (degrees) of the object's yaw error
  uint64_t seed = 0;
};

struct OracleOptions {
  uint32_t min_pixels = 50;  // instances covering fewer pixels of a frame are not detected
  // The box of each detection: false, the modal box of the instance's pixels; true, the amodal
  // box of its ground-truth 3D box's projection (host/oracle/amodal_box.h), clipped to the image.
  bool amodal = false;
  OracleNoise noise;
};

struct OracleObject {
  int class_id = 0;  // an evaluation class
  Box3D box;         // world frame
};

// gt/objects.json's objects of the 8 evaluation classes that have an "instance" id (>= 1), by
// that id. Throws Error naming the file and key on malformed entries or a repeated id.
std::map<int, OracleObject> read_gt_instances(const std::filesystem::path& path);

struct OracleStats {
  size_t frames = 0;
  size_t detections = 0;  // written, spurious included
  size_t small = 0;       // instances under min_pixels
  size_t unknown = 0;     // ids in the images that name no object of read_gt_instances
  size_t dropped = 0, flipped = 0, spurious = 0;
};

class Oracle {
 public:
  Oracle(std::map<int, OracleObject> objects, const OracleOptions& options, const CameraModel& camera);

  // The detections of one frame: instances in ascending id, then the spurious ones.
  io::FrameDetections frame(uint32_t frame_id, const io::InstanceImage& instances, const Eigen::Matrix4d& t_wc);
  const OracleStats& stats() const { return stats_; }

 private:
  std::map<int, OracleObject> objects_;
  OracleOptions options_;
  CameraModel camera_;
  OracleStats stats_;
};

// Every frame of the sequence (as selected by its options). Throws Error when the sequence
// has no gt/objects.json or gt/instances/, or an instance image is missing or malformed.
io::DetectionsFile oracle_detections(const io::Sequence& sequence, const OracleOptions& options,
                                     OracleStats* stats = nullptr);

}  // namespace odam::oracle
