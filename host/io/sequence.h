#pragma once
// A posed RGB sequence in the ScanNet export layout (docs/files.md, docs/data.md):
// color/<i>.jpg|png, pose/<i>.txt (camera-to-world), intrinsic/intrinsic_color.txt, an optional
// axis alignment, and optional ground truth under gt/; or a ScanNet .sens file, or an
// ARKitScenes capture (below).
//
// Frame selection, in this order: the colour frames sorted by their integer id; frames whose
// pose holds inf or NaN dropped (counted by skipped_invalid()), and those whose camera lies
// farther than kMaxDistance (core/limits.h) from the origin (skipped_far()); every stride-th of the rest
// kept, starting with the first; then at most max_frames of those.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "host/io/image.h"
#include "host/io/image_header.h"

namespace odam::io {

class SensFile;
struct ArkitCapture;

struct SequenceOptions {
  uint32_t stride = 1;      // >= 1
  uint32_t max_frames = 0;  // 0: all
};

struct SequenceFrame {
  uint32_t id = 0;              // the integer of color/<i>
  Eigen::Matrix4d t_wc;         // camera-to-world in the aligned world: A * pose
  std::filesystem::path color;  // color/<i>.jpg or .png
  std::string stem;             // "<i>" as spelled in the file names
};

// A 16-bit (or 8-bit) instance-id image: 0 background, k the gt object with "instance": k.
struct InstanceImage {
  uint32_t width = 0, height = 0;
  std::vector<uint16_t> ids;  // row-major, height x width
};

class Sequence {
 public:
  // Reads the layout, every pose and the intrinsics, decodes the first selected colour image
  // for the image size, and reads every selected frame's header (io/image_header.h). Throws
  // Error naming the file (and line) on anything missing or malformed (non-finite or absurd
  // intrinsics, a frame that is not a PNG or JPEG, or whose header gives another size than the
  // first frame's), or when no frame is left.
  // `dir` may also be a ScanNet .sens file, or a folder holding one and no color/: its frames,
  // poses and colour intrinsics are read from it in place (io/sens_file.h), frame i of the
  // file being frame id i, and its folder holds the optional alignment and gt/ as above.
  // Or an ARKitScenes capture (io/arkit_capture.h): frame i of its lowres_wide frames in
  // timestamp order is frame id i, with the pose of the trajectory sample within 5 ms (frames
  // without one are skipped and counted by skipped_unmatched()), K from the selected frames'
  // .pincam files, no axis alignment (its world is z up already), and gt/ in the capture folder.
  explicit Sequence(const std::filesystem::path& dir, const SequenceOptions& options = {});

  const std::filesystem::path& dir() const { return dir_; }
  std::string name() const;  // the directory's name, e.g. scene0011_00
  const Eigen::Matrix3d& k() const { return k_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  const Eigen::Matrix4d& axis_alignment() const { return axis_alignment_; }
  // The file the alignment came from, or "" when there was none (identity).
  const std::filesystem::path& axis_alignment_file() const { return axis_alignment_file_; }

  std::span<const SequenceFrame> frames() const { return frames_; }
  size_t size() const { return frames_.size(); }
  size_t total_frames() const { return total_; }       // colour frames found
  size_t skipped_invalid() const { return skipped_; }  // of those, with an inf/NaN pose
  size_t skipped_far() const { return skipped_far_; }  // of those, beyond kMaxDistance
  // Of an ARKitScenes capture's frames, those without a trajectory sample within 5 ms.
  size_t skipped_unmatched() const { return skipped_unmatched_; }
  // The first far pose's file (or "<file.sens> frame k"), for the warning; "" when none.
  const std::string& first_far_pose() const { return first_far_pose_; }

  // Frame k's colour image in RGB order, as detector::preprocess takes it. Throws Error
  // when it cannot be decoded or its size differs from the first frame's (checked in the
  // header before decoding).
  io::RgbImage load_rgb(size_t k) const;

  bool has_gt_objects() const;  // gt/objects.json exists
  std::filesystem::path gt_objects_path() const { return dir_ / "gt" / "objects.json"; }
  // An ARKitScenes capture's <video_id>_3dod_annotation.json (io/arkit_annotation.h), or "" when
  // the capture has none or the sequence is not a capture.
  const std::filesystem::path& arkit_annotation() const { return arkit_annotation_; }
  bool has_instances() const;  // gt/instances/ exists
  std::filesystem::path instance_path(size_t k) const;
  // Frame k's gt/instances/<i>.png; throws Error when it is missing, not a single-channel
  // 8- or 16-bit image, or not of the sequence's size.
  InstanceImage load_instances(size_t k) const;

 private:
  // Throws unless the header of `color` gives the first frame's size.
  void check_header(const std::filesystem::path& color) const;

  std::filesystem::path dir_;
  Eigen::Matrix3d k_;
  uint32_t width_ = 0, height_ = 0;
  ImageSize first_declared_;  // the first frame's size as its header gives it
  Eigen::Matrix4d axis_alignment_ = Eigen::Matrix4d::Identity();
  std::filesystem::path axis_alignment_file_;
  std::vector<SequenceFrame> frames_;
  size_t total_ = 0, skipped_ = 0, skipped_far_ = 0, skipped_unmatched_ = 0;
  std::string first_far_pose_;
  std::filesystem::path arkit_annotation_;
  std::shared_ptr<const SensFile> sens_;  // the .sens the frames are in; null for the export layout
  void read_sens(const std::filesystem::path& file, const SequenceOptions& options);
  void read_arkit(const ArkitCapture& capture, const SequenceOptions& options);
  // The image size from the first frame's file, and every frame's header checked against it.
  void read_frame_sizes();
  // Whether a frame with this pose is used: false (and counted) for a lost or far pose; throws
  // naming `where` when the pose is not rigid.
  bool usable_pose(const Eigen::Matrix4d& pose, const std::string& where);
  // Whether the next usable frame is selected: every stride-th one (counted in `usable`, which
  // it advances), while fewer than max_frames are.
  bool selected(size_t& usable, const SequenceOptions& options) const;
  // Throws when every pose was lost or far.
  void check_any_frame(const std::filesystem::path& where) const;
};

}  // namespace odam::io
