#include "host/synth/sequence_writer.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "host/core/error.h"
#include "host/io/atomic_file.h"
#include "host/io/file.h"
#include "host/io/interrupt_cleanup.h"
#include "host/synth/render.h"

namespace odam::synth {
namespace {

std::string encode(const std::string& ext, const cv::Mat& image, const std::vector<int>& params,
                   const std::filesystem::path& path) {
  std::vector<uchar> bytes;
  if (!cv::imencode(ext, image, bytes, params)) throw Error(path.string() + ": image encoding failed");
  return {bytes.begin(), bytes.end()};
}

void write_frame(const std::filesystem::path& dir, int i, const Scene& scene, const Eigen::Matrix4d& pose,
                 const Eigen::Matrix4d& previous, const SequenceOptions& o) {
  const Frame f = o.photo ? render_photo(scene, pose, previous, o.camera, o.supersample, i, *o.photo)
                          : render_frame(scene, pose, o.camera, o.supersample, i);
  const int quality = o.photo ? o.photo->jpeg_quality : o.jpeg_quality;
  const int w = o.camera.width, h = o.camera.height;
  const std::string id = std::to_string(i);
  cv::Mat bgr(h, w, CV_8UC3);
  for (int p = 0; p < w * h; ++p) {
    uchar* d = bgr.data + 3 * p;
    d[0] = f.rgb[size_t(3 * p + 2)];
    d[1] = f.rgb[size_t(3 * p + 1)];
    d[2] = f.rgb[size_t(3 * p)];
  }
  const auto colour = dir / "color" / (id + (o.png_colour ? ".png" : ".jpg"));
  io::write_file_atomically(colour, o.png_colour ? encode(".png", bgr, {cv::IMWRITE_PNG_COMPRESSION, 3}, colour)
                                                 : encode(".jpg", bgr, {cv::IMWRITE_JPEG_QUALITY, quality}, colour));
  if (o.instances) {
    const cv::Mat ids(h, w, CV_16UC1, const_cast<uint16_t*>(f.instance.data()));
    const auto path = dir / "gt" / "instances" / (id + ".png");
    io::write_file_atomically(path, encode(".png", ids, {cv::IMWRITE_PNG_COMPRESSION, 3}, path));
  }
  io::write_file_atomically(dir / "pose" / (id + ".txt"), matrix_text(pose));
}

}  // namespace

std::string matrix_text(const Eigen::Matrix4d& m) {
  std::string s;
  char buf[64];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof buf, "%.9g%c", m(r, c), c == 3 ? '\n' : ' ');
      s += buf;
    }
  return s;
}

void write_sequence(const std::filesystem::path& dir, const Scene& scene, const std::vector<Eigen::Matrix4d>& poses,
                    const std::string& gt_json, const SequenceOptions& o) {
  std::filesystem::path tmp = dir;
  tmp += ".tmp." + std::to_string(::getpid());
  const io::RemoveOnInterrupt cleanup(tmp);  // a killed synth leaves no staging folder behind
  std::error_code ec;
  std::filesystem::remove_all(tmp, ec);
  for (const char* sub : {"color", "pose", "intrinsic", "gt/instances"}) {
    if (!o.instances && std::string(sub) == "gt/instances") continue;
    io::create_folder(tmp / sub);
  }
  if (!gt_json.empty()) {
    io::create_folder(tmp / "gt");
    io::write_file_atomically(tmp / "gt" / "objects.json", gt_json);
  }
  for (const auto& [name, contents] : o.extra_files) io::write_file_atomically(tmp / name, contents);
  Eigen::Matrix4d k = Eigen::Matrix4d::Identity();
  k.block<3, 3>(0, 0) = o.camera.k();
  io::write_file_atomically(tmp / "intrinsic" / "intrinsic_color.txt", matrix_text(k));

  // Frames in parallel; the first failure stops the others and is rethrown.
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex, progress_mutex;
  size_t written = 0;
  if (o.on_frame) o.on_frame(0, poses.size());
  auto work = [&] {
    for (int i; !failed && (i = next++) < int(poses.size());) {
      try {
        write_frame(tmp, i, scene, poses[size_t(i)], poses[size_t(std::max(i - 1, 0))], o);
        if (o.on_frame) {
          std::lock_guard lock(progress_mutex);
          o.on_frame(++written, poses.size());
        }
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < std::max(1, o.threads); ++t) workers.emplace_back(work);
  work();
  for (auto& t : workers) t.join();
  if (error) {
    std::filesystem::remove_all(tmp, ec);
    std::rethrow_exception(error);
  }
  const io::DeferInterrupts hold;  // never the old scene removed and the new one not yet in place
  std::filesystem::remove_all(dir, ec);
  std::filesystem::rename(tmp, dir, ec);
  if (ec) throw Error(dir.string() + ": cannot move the finished sequence into place: " + ec.message());
}

}  // namespace odam::synth
