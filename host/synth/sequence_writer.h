#pragma once
// Writes a rendered sequence in the ScanNet export layout (docs/files.md): color/<i>.jpg|png,
// pose/<i>.txt, intrinsic/intrinsic_color.txt, gt/objects.json and gt/instances/<i>.png. The
// directory is built under a temporary name and renamed into place when complete, so a failed
// run never leaves a partial sequence behind. Frames render in parallel; each frame depends only
// on the scene and its pose, so the bytes do not depend on the number of threads.
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "host/synth/camera.h"
#include "host/synth/photo.h"
#include "host/synth/scene.h"

namespace odam::synth {

struct SequenceOptions {
  Pinhole camera;
  int supersample = 2;
  bool png_colour = false;  // else JPEG
  int jpeg_quality = 90;
  bool instances = true;  // write gt/instances/
  // A real camera's faults (host/synth/photo.h); its JPEG quality replaces jpeg_quality.
  std::optional<PhotoEffects> photo;
  // More files in the sequence folder, written with it (path relative to it, contents): a
  // scan-style room's mesh.ply.
  std::vector<std::pair<std::string, std::string>> extra_files;
  int threads = 1;
  // Called with 0 before the first frame and after each frame is written, one call at a time,
  // with the frames written so far and the sequence's total (a progress line: a scene of 100,000
  // frames takes hours).
  std::function<void(size_t done, size_t total)> on_frame;
};

// Replaces `dir` (if it exists) by the sequence. `gt_json`, when not empty, is gt/objects.json.
void write_sequence(const std::filesystem::path& dir, const Scene& scene, const std::vector<Eigen::Matrix4d>& poses,
                    const std::string& gt_json, const SequenceOptions& options);

// The text of a 4x4 matrix file: four rows of four numbers.
std::string matrix_text(const Eigen::Matrix4d& m);

}  // namespace odam::synth
