#pragma once
// The index of an ARKitScenes 3DOD capture (docs/files.md, "ARKitScenes capture"; docs/data.md,
// "ARKitScenes"): its colour frames by timestamp, each frame's intrinsics and its pose from the
// trajectory, and where its annotation is. No image is decoded. Layout, as the dataset's
// download unpacks it:
//   <video_id>/<video_id>_3dod_annotation.json           boxes (io/arkit_annotation.h), optional
//   <video_id>/<video_id>_frames/lowres_wide/<video_id>_<t>.png                colour frames
//   <video_id>/<video_id>_frames/lowres_wide_intrinsics/<video_id>_<t>.pincam  w h fx fy cx cy
//   <video_id>/<video_id>_frames/lowres_wide.traj        per line: t, axis-angle, translation
// t is in seconds. The folder given may also be <video_id>_frames itself (the annotation then
// lies beside it), or a folder holding lowres_wide/ and the rest directly with the annotation (the
// raw dataset's layout).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace odam::io {

// A frame takes the trajectory sample nearest to it when they are less than 5 ms apart, as the
// released loader (threedod/benchmark_scripts/utils/tenFpsDataLoader.py) matches them; frames
// without one are left without a pose.
inline constexpr int64_t kTrajectoryToleranceMs = 5;

// A .pincam file: one line "width height fx fy cx cy".
struct Pincam {
  uint32_t width = 0, height = 0;
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
};

struct TrajectorySample {
  int64_t timestamp_ms = 0;  // the line's timestamp rounded to a millisecond
  Eigen::Matrix4d camera_to_world;
  size_t line = 0;
};

struct ArkitFrame {
  std::filesystem::path color;  // lowres_wide/<video_id>_<t>.png
  std::string stem;             // "<video_id>_<t>"
  int64_t timestamp_ms = 0;
  std::filesystem::path pincam;
  Pincam intrinsics;
  std::optional<Eigen::Matrix4d> camera_to_world;  // none: no trajectory sample within 5 ms
  std::string pose_source;                         // "<traj>: line <n>", for messages
};

struct ArkitCapture {
  std::filesystem::path dir;         // the capture folder: <video_id>/, or the raw layout's folder
  std::string video_id;              // from the folder names
  std::filesystem::path trajectory;  // lowres_wide.traj
  std::filesystem::path annotation;  // <video_id>_3dod_annotation.json, or "" when there is none
  std::vector<ArkitFrame> frames;    // ascending timestamp
};

// Whether `dir` is a capture in one of the layouts above: it holds lowres_wide/, or one folder
// <name>_frames that does, and no color/. Throws when it holds two such folders.
bool is_arkit_capture(const std::filesystem::path& dir);

// The capture's index. Throws Error naming the file (and line) on a missing trajectory or
// .pincam, malformed or non-finite numbers, an absurd timestamp, rotation or image size, two
// frames or samples at one millisecond, or a capture without frames.
ArkitCapture read_arkit_capture(const std::filesystem::path& dir);

// A .pincam file; the size must be whole pixels, the rest finite.
Pincam read_pincam(const std::filesystem::path& path);

// lowres_wide.traj: per line "t rx ry rz tx ty tz", the rotation an axis-angle vector in radians.
// [R(r) | t] maps the world into the camera (the released TrajStringToMatrix inverts it into the
// pose); camera_to_world is that inverse. Sorted by timestamp.
std::vector<TrajectorySample> read_trajectory(const std::filesystem::path& path);

}  // namespace odam::io
