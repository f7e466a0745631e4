#pragma once
// Writes small sequences in the ScanNet export layout (docs/files.md) for the io tests: poses,
// intrinsics, colour frames and 16-bit instance images through OpenCV, and gt/objects.json.
#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

namespace odam::test {

// Row-major text of a 4x4 matrix, 4 lines of 4 numbers, as ScanNet writes poses.
inline std::string matrix_text(const Eigen::Matrix4d& m) {
  std::ostringstream out;
  out.precision(17);
  for (int r = 0; r < 4; ++r) out << m(r, 0) << " " << m(r, 1) << " " << m(r, 2) << " " << m(r, 3) << "\n";
  return out.str();
}

class TinySequence {
 public:
  explicit TinySequence(std::filesystem::path dir) : dir_(std::move(dir)) {
    for (const char* sub : {"color", "pose", "intrinsic"}) std::filesystem::create_directories(dir_ / sub);
  }
  const std::filesystem::path& dir() const { return dir_; }

  void text(const std::string& name, const std::string& contents) const {
    std::filesystem::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << contents;
  }
  void intrinsics(const Eigen::Matrix3d& k) const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 3>(0, 0) = k;
    text("intrinsic/intrinsic_color.txt", matrix_text(m));
  }
  void pose(const std::string& stem, const Eigen::Matrix4d& t_wc) const {
    text("pose/" + stem + ".txt", matrix_text(t_wc));
  }
  // A colour frame filled with one BGR colour (OpenCV's order on disk).
  void color(const std::string& name, int width, int height, cv::Scalar bgr = {40, 80, 120}) const {
    cv::imwrite((dir_ / "color" / name).string(), cv::Mat(height, width, CV_8UC3, bgr));
  }
  void instances(const std::string& stem, const cv::Mat& ids) const {
    std::filesystem::create_directories(dir_ / "gt" / "instances");
    cv::imwrite((dir_ / "gt" / "instances" / (stem + ".png")).string(), ids);
  }
  void objects(const nlohmann::json& objects) const {
    text("gt/objects.json", nlohmann::json{{"objects", objects}}.dump());
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace odam::test
