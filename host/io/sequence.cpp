#include "host/io/sequence.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "host/core/error.h"
#include "host/core/limits.h"
#include "host/io/arkit_capture.h"
#include "host/io/axis_alignment.h"
#include "host/io/image.h"
#include "host/io/image_header.h"
#include "host/io/intrinsics.h"
#include "host/io/matrix_text.h"
#include "host/io/sens_file.h"

namespace odam::io {
namespace fs = std::filesystem;
namespace {

// "12" -> 12; anything but decimal digits (or a value beyond 32 bits) is not a frame.
bool frame_id(const std::string& stem, uint32_t& id) {
  if (stem.empty() || !std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  const auto [ptr, ec] = std::from_chars(stem.data(), stem.data() + stem.size(), id);
  return ec == std::errc() && ptr == stem.data() + stem.size();
}

bool is_colour_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

// The colour frames by id; two files with the same id are an error.
std::map<uint32_t, fs::path> colour_frames(const fs::path& dir) {
  const fs::path color = dir / "color";
  if (!fs::is_directory(color))
    throw Error(color.string() + ": no such directory (expected the colour frames color/<i>.jpg|png)");
  std::map<uint32_t, fs::path> frames;
  for (const auto& entry : fs::directory_iterator(color)) {
    uint32_t id = 0;
    if (!entry.is_regular_file() || !is_colour_file(entry.path()) || !frame_id(entry.path().stem().string(), id))
      continue;
    const auto [it, fresh] = frames.emplace(id, entry.path());
    if (!fresh)
      throw Error(color.string() + ": frame " + std::to_string(id) + " twice (" + it->second.filename().string() +
                  " and " + entry.path().filename().string() + ")");
  }
  if (frames.empty()) throw Error(color.string() + ": no frames (expected files named <i>.jpg or <i>.png)");
  return frames;
}

cv::Mat decode(const fs::path& path, int flags, const char* what) {
  if (!fs::is_regular_file(path)) throw Error(path.string() + ": no such " + std::string(what));
  read_image_header(path);  // refuses a huge declared size before OpenCV allocates it
  cv::Mat m = cv::imread(path.string(), flags);
  if (m.empty()) throw Error(path.string() + ": not an image OpenCV can decode");
  return m;
}

// A pinhole K that can project: finite, with focal lengths and a principal point of sane
// magnitude in pixels (NaN or 1e-300 gave an empty map and null centres).
void check_intrinsics(const Eigen::Matrix3d& k, const fs::path& file) {
  const auto fail = [&](const std::string& why) { throw Error(file.string() + ": " + why); };
  const auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  if (!k.allFinite()) fail("K holds inf or NaN, expected finite intrinsics");
  for (const auto& [name, f] : {std::pair{"fx", k(0, 0)}, std::pair{"fy", k(1, 1)}})
    if (!(f >= 1 && f <= 1e6)) fail(std::string(name) + " is " + text(f) + ", expected 1 to 1e6 pixels");
  for (const auto& [name, c] : {std::pair{"cx", k(0, 2)}, std::pair{"cy", k(1, 2)}, std::pair{"the skew", k(0, 1)}})
    if (std::abs(c) > 1e6) fail(std::string(name) + " is " + text(c) + ", expected at most 1e6 pixels");
}

// `p` itself when it is a .sens file; the one .sens in the folder `p` when it has no color/;
// else "".
fs::path sens_file_of(const fs::path& p) {
  if (fs::is_regular_file(p)) return p.extension() == ".sens" ? p : fs::path();
  if (!fs::is_directory(p) || fs::exists(p / "color")) return {};
  fs::path found;
  for (const auto& entry : fs::directory_iterator(p)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".sens") continue;
    if (!found.empty())
      throw Error(p.string() + ": two .sens files (" + found.filename().string() + " and " +
                  entry.path().filename().string() + "), expected one");
    found = entry.path();
  }
  return found;
}

io::RgbImage decode_sens_frame(const SensFile& sens, uint32_t index) {
  const cv::Mat bgr = cv::imdecode(sens.color_bytes(index), cv::IMREAD_COLOR);
  if (bgr.empty())
    throw Error(sens.path().string() + ": frame " + std::to_string(index) +
                "'s colour image is not one OpenCV can decode");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  io::RgbImage out;
  out.height = uint32_t(rgb.rows), out.width = uint32_t(rgb.cols);
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);  // cvtColor's output is continuous
  return out;
}

}  // namespace

bool Sequence::selected(size_t& usable, const SequenceOptions& options) const {
  const bool every_stride_th = usable++ % options.stride == 0;
  return every_stride_th && (options.max_frames == 0 || frames_.size() < options.max_frames);
}

bool Sequence::usable_pose(const Eigen::Matrix4d& pose, const std::string& where) {
  if (!pose.allFinite()) {
    ++skipped_;
    return false;
  }
  if (!is_rigid(pose))
    throw Error(where +
                ": not a rigid transform (expected a rotation, a translation and a last row 0 0 0 1, or inf/NaN for a "
                "lost pose)");
  if (pose.block<3, 1>(0, 3).norm() > kMaxDistance) {
    if (skipped_far_++ == 0) first_far_pose_ = where;
    return false;
  }
  return true;
}

void Sequence::check_any_frame(const fs::path& where) const {
  if (frames_.empty())
    throw Error(where.string() + ": no frame with a finite pose (" + std::to_string(skipped_) + " of " +
                std::to_string(total_) + " poses hold inf or NaN" +
                (skipped_far_ ? ", " + std::to_string(skipped_far_) + " lie farther than 1e5 m from the origin" : "") +
                ")");
}

Sequence::Sequence(const fs::path& dir, const SequenceOptions& options) : dir_(dir) {
  if (options.stride == 0) throw Error("sequence: stride must be at least 1");
  if (const fs::path sens = sens_file_of(dir); !sens.empty()) {
    read_sens(sens, options);
    return;
  }
  if (is_arkit_capture(dir)) {
    read_arkit(read_arkit_capture(dir), options);
    return;
  }
  if (!fs::is_directory(dir)) throw Error(dir.string() + ": no such sequence directory");
  const std::map<uint32_t, fs::path> colour = colour_frames(dir);
  total_ = colour.size();
  axis_alignment_file_ = find_axis_alignment(dir, name(), axis_alignment_);
  k_ = io::read_intrinsics(dir / "intrinsic" / "intrinsic_color.txt");
  check_intrinsics(k_, dir / "intrinsic" / "intrinsic_color.txt");

  size_t valid = 0;
  for (const auto& [id, path] : colour) {
    const std::string stem = path.stem().string();
    const fs::path pose_file = dir / "pose" / (stem + ".txt");
    if (!fs::is_regular_file(pose_file))
      throw Error(pose_file.string() + ": no such pose file (every color/<i> needs pose/<i>.txt)");
    const Eigen::Matrix4d pose = read_matrix_rows(pose_file);
    if (!usable_pose(pose, pose_file.string())) continue;
    if (!selected(valid, options)) continue;
    frames_.push_back({id, axis_alignment_ * pose, path, stem});
  }
  check_any_frame(dir);
  read_frame_sizes();
}

void Sequence::read_frame_sizes() {
  first_declared_ = read_image_header(frames_.front().color);
  const cv::Mat first = decode(frames_.front().color, cv::IMREAD_COLOR, "colour image");
  width_ = uint32_t(first.cols);
  height_ = uint32_t(first.rows);
  // Every frame's header now, so that a broken or odd-sized frame stops the run before it
  // starts rather than after its outputs are half made.
  for (const SequenceFrame& f : frames_) check_header(f.color);
}

namespace {
Error wrong_size(const fs::path& path, uint32_t w, uint32_t h, uint32_t want_w, uint32_t want_h) {
  return Error(path.string() + ": " + std::to_string(w) + "x" + std::to_string(h) + ", expected " +
               std::to_string(want_w) + "x" + std::to_string(want_h) + " like the first frame");
}
}  // namespace

void Sequence::check_header(const fs::path& color) const {
  const ImageSize declared = read_image_header(color);
  if (declared.width != first_declared_.width || declared.height != first_declared_.height)
    throw wrong_size(color, declared.width, declared.height, first_declared_.width, first_declared_.height);
}

std::string Sequence::name() const {
  const fs::path p = dir_.lexically_normal();
  return (p.has_filename() ? p.filename() : p.parent_path().filename()).string();
}

io::RgbImage Sequence::load_rgb(size_t k) const {
  if (sens_) {
    io::RgbImage image = decode_sens_frame(*sens_, frames_.at(k).id);
    if (image.width != width_ || image.height != height_)
      throw Error(sens_->path().string() + ": frame " + std::to_string(frames_.at(k).id) + " is " +
                  std::to_string(image.width) + "x" + std::to_string(image.height) + ", expected " +
                  std::to_string(width_) + "x" + std::to_string(height_) + " as the header says");
    return image;
  }
  const fs::path& path = frames_.at(k).color;
  check_header(path);  // again: the file may have changed since, and must not be decoded if huge
  io::RgbImage image = io::load_rgb(path);
  // The decoded size can differ from the header's, as OpenCV applies a JPEG's EXIF rotation.
  if (image.width != width_ || image.height != height_)
    throw wrong_size(path, image.width, image.height, width_, height_);
  return image;
}

bool Sequence::has_gt_objects() const { return fs::is_regular_file(gt_objects_path()); }

bool Sequence::has_instances() const { return fs::is_directory(dir_ / "gt" / "instances"); }

fs::path Sequence::instance_path(size_t k) const { return dir_ / "gt" / "instances" / (frames_.at(k).stem + ".png"); }

InstanceImage Sequence::load_instances(size_t k) const {
  const fs::path path = instance_path(k);
  const cv::Mat m = decode(path, cv::IMREAD_UNCHANGED, "instance image");
  if (m.channels() != 1 || (m.depth() != CV_16U && m.depth() != CV_8U))
    throw Error(path.string() + ": expected a single-channel 16-bit (or 8-bit) image of instance ids");
  if (uint32_t(m.cols) != width_ || uint32_t(m.rows) != height_)
    throw Error(path.string() + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + ", expected " +
                std::to_string(width_) + "x" + std::to_string(height_) + " like the colour frames");
  cv::Mat ids;
  m.convertTo(ids, CV_16U);
  InstanceImage out;
  out.width = width_;
  out.height = height_;
  out.ids.resize(size_t(width_) * height_);
  for (int y = 0; y < ids.rows; ++y)
    std::copy_n(ids.ptr<uint16_t>(y), ids.cols, out.ids.begin() + ptrdiff_t(y) * ids.cols);
  return out;
}

// The .sens counterpart of the constructor: the same frame selection, from the file's index.
void Sequence::read_sens(const fs::path& file, const SequenceOptions& options) {
  dir_ = file.has_parent_path() ? file.parent_path() : fs::path(".");
  sens_ = std::make_shared<const SensFile>(file);
  const SensHeader& h = sens_->header();
  k_ = h.intrinsic_color.topLeftCorner<3, 3>();
  axis_alignment_file_ = find_axis_alignment(dir_, name(), axis_alignment_);
  total_ = sens_->frames().size();
  size_t valid = 0;
  for (size_t i = 0; i < total_; ++i) {
    const Eigen::Matrix4d& pose = sens_->frames()[i].camera_to_world;
    if (!usable_pose(pose, file.string() + " frame " + std::to_string(i))) continue;
    if (!selected(valid, options)) continue;
    frames_.push_back({uint32_t(i), axis_alignment_ * pose, file, std::to_string(i)});
  }
  check_any_frame(file);
  width_ = h.color_width;
  height_ = h.color_height;
  load_rgb(0);  // the first frame decodes, at the header's size
}

namespace {

// Pixels: how far a frame's fx, fy, cx or cy may lie from the first selected frame's. ARKit
// reports intrinsics per frame (they may move as the lens focuses) and odam projects with one K;
// 2 px of a lowres_wide frame's focal length of about 212 px moves a point at the image's edge
// by about 1 px. A larger spread is another camera or resolution, which one K would misplace, so
// it is refused rather than averaged.
constexpr double kMaxIntrinsicsSpread = 2;

// The first frame's K, once every frame's .pincam agrees with it and with the frames' size.
Eigen::Matrix3d one_intrinsics(const std::vector<const ArkitFrame*>& frames, uint32_t width, uint32_t height) {
  const ArkitFrame& first = *frames.front();
  check_intrinsics(first.intrinsics.k, first.pincam);
  for (const ArkitFrame* f : frames) {
    const Pincam& p = f->intrinsics;
    if (p.width != width || p.height != height)
      throw Error(f->pincam.string() + ": intrinsics of a " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                  " image, the frames are " + std::to_string(width) + "x" + std::to_string(height));
    const double spread = (p.k - first.intrinsics.k).cwiseAbs().maxCoeff();
    if (spread > kMaxIntrinsicsSpread) {
      char text[96];
      std::snprintf(text, sizeof text, ": fx fy cx cy differ from the first frame's by %.3g px, more than %g", spread,
                    kMaxIntrinsicsSpread);
      throw Error(f->pincam.string() + text + " (" + first.pincam.filename().string() +
                  "); odam projects every frame with one K");
    }
  }
  return first.intrinsics.k;
}

}  // namespace

// The ARKitScenes counterpart of the constructor: the same frame selection, after the frames
// without a trajectory sample.
void Sequence::read_arkit(const ArkitCapture& capture, const SequenceOptions& options) {
  dir_ = capture.dir;
  arkit_annotation_ = capture.annotation;
  total_ = capture.frames.size();
  std::vector<const ArkitFrame*> kept;
  size_t valid = 0;
  for (size_t i = 0; i < total_; ++i) {
    const ArkitFrame& f = capture.frames[i];
    if (!f.camera_to_world) {
      ++skipped_unmatched_;
      continue;
    }
    if (!usable_pose(*f.camera_to_world, f.pose_source)) continue;
    if (!selected(valid, options)) continue;
    frames_.push_back({uint32_t(i), *f.camera_to_world, f.color, f.stem});
    kept.push_back(&f);
  }
  if (skipped_unmatched_ == total_)
    throw Error(capture.trajectory.string() + ": no sample within 5 ms of any of the " + std::to_string(total_) +
                " lowres_wide frames (expected these frames' trajectory)");
  check_any_frame(capture.trajectory);
  read_frame_sizes();
  k_ = one_intrinsics(kept, width_, height_);
}

}  // namespace odam::io
