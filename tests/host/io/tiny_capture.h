#pragma once
// Writes small ARKitScenes 3DOD captures (docs/files.md, "ARKitScenes capture") for the io tests:
// <root>/<id>/<id>_frames/{lowres_wide/, lowres_wide_intrinsics/, lowres_wide.traj} and
// <root>/<id>/<id>_3dod_annotation.json, every file as text or a PNG through OpenCV.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace odam::test {

class TinyCapture {
 public:
  TinyCapture(const std::filesystem::path& root, std::string video_id)
      : id_(std::move(video_id)), dir_(root / id_), frames_(dir_ / (id_ + "_frames")) {
    for (const char* sub : {"lowres_wide", "lowres_wide_intrinsics"})
      std::filesystem::create_directories(frames_ / sub);
  }
  const std::filesystem::path& dir() const { return dir_; }            // <id>/
  const std::filesystem::path& frames_dir() const { return frames_; }  // <id>/<id>_frames/
  std::filesystem::path traj_path() const { return frames_ / "lowres_wide.traj"; }
  std::filesystem::path annotation_path() const { return dir_ / (id_ + "_3dod_annotation.json"); }
  std::filesystem::path frame_path(const std::string& t) const {
    return frames_ / "lowres_wide" / (id_ + "_" + t + ".png");
  }
  std::filesystem::path pincam_path(const std::string& t) const {
    return frames_ / "lowres_wide_intrinsics" / (id_ + "_" + t + ".pincam");
  }

  static void text(const std::filesystem::path& path, const std::string& contents) { std::ofstream(path) << contents; }

  // A frame at timestamp t (as spelled in its name) and its .pincam "w h fx fy cx cy".
  void frame(const std::string& t, int width, int height, const std::string& intrinsics) const {
    cv::imwrite(frame_path(t).string(), cv::Mat(height, width, CV_8UC3, cv::Scalar(40, 80, 120)));
    text(pincam_path(t), intrinsics + "\n");
  }
  void traj(const std::string& lines) const { text(traj_path(), lines); }
  void annotation(const nlohmann::json& data) const { text(annotation_path(), nlohmann::json{{"data", data}}.dump()); }

  // One annotated box as the dataset writes it.
  static nlohmann::json box(const std::string& label, const nlohmann::json& centroid, const nlohmann::json& lengths,
                            const nlohmann::json& axes) {
    return {
        {"label", label},
        {"uid", label + "-1"},
        {"segments", {{"obbAligned", {{"centroid", centroid}, {"axesLengths", lengths}, {"normalizedAxes", axes}}}}}};
  }

 private:
  std::string id_;
  std::filesystem::path dir_, frames_;
};

}  // namespace odam::test
