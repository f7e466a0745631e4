#include "host/io/arkit_capture.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>

#include "host/core/error.h"
#include "host/core/limits.h"
#include "host/io/matrix_text.h"
#include "host/io/number_text.h"

namespace odam::io {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kFramesSuffix = "_frames";
// Seconds: the capture device's clock counts from its boot, so a larger timestamp is corrupt
// (and would overflow a count of milliseconds).
constexpr double kMaxTimestamp = 1e9;
constexpr double kMaxImageSide = 1e5;

struct Layout {
  fs::path capture, frames;
  std::string video_id;
};

// The folder's own name, also for "a/b/" and "b".
fs::path named(const fs::path& dir) {
  const fs::path p = dir.lexically_normal();
  return p.has_filename() ? p : p.parent_path();
}

bool is_frames_name(const std::string& name) {
  return name.size() > kFramesSuffix.size() && name.ends_with(kFramesSuffix);
}

std::optional<Layout> layout_of(const fs::path& dir) {
  if (!fs::is_directory(dir) || fs::exists(dir / "color")) return std::nullopt;
  const fs::path self = named(dir);
  const std::string name = self.filename().string();
  if (fs::is_directory(dir / "lowres_wide")) {
    if (!is_frames_name(name)) return Layout{dir, dir, name};
    const fs::path parent = self.has_parent_path() ? self.parent_path() : fs::absolute(self).parent_path();
    return Layout{parent, dir, name.substr(0, name.size() - kFramesSuffix.size())};
  }
  std::optional<Layout> found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string sub = entry.path().filename().string();
    if (!entry.is_directory() || !is_frames_name(sub) || !fs::is_directory(entry.path() / "lowres_wide")) continue;
    if (found)
      throw Error(dir.string() + ": two capture folders (" + found->frames.filename().string() + " and " + sub +
                  "), expected one <video_id>_frames");
    found = Layout{dir, entry.path(), sub.substr(0, sub.size() - kFramesSuffix.size())};
  }
  return found;
}

// Seconds to whole milliseconds, or throws naming `where`.
int64_t to_ms(double seconds, const std::string& where) {
  if (!std::isfinite(seconds) || std::abs(seconds) > kMaxTimestamp)
    throw Error(where + ": timestamp " + std::to_string(seconds) +
                ", expected a finite number of seconds within +-1e9");
  return std::llround(seconds * 1000);
}

// The timestamp of "<video_id>_<t>", or none for a name of another form.
std::optional<int64_t> stem_timestamp(const fs::path& file) {
  const std::string stem = file.stem().string();
  const size_t cut = stem.rfind('_');
  if (cut == std::string::npos) return std::nullopt;
  const std::optional<double> t = parse_number(std::string_view(stem).substr(cut + 1));
  if (!t) return std::nullopt;
  return to_ms(*t, file.string());
}

// The files of `folder` with this extension by the timestamp in their names; two at one
// millisecond are an error.
std::map<int64_t, fs::path> files_by_timestamp(const fs::path& folder, const std::string& extension,
                                               const std::string& what) {
  if (!fs::is_directory(folder)) throw Error(folder.string() + ": no such directory (expected " + what + ")");
  std::map<int64_t, fs::path> out;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file() || entry.path().extension() != extension) continue;
    const std::optional<int64_t> ms = stem_timestamp(entry.path());
    if (!ms) continue;
    const auto [it, fresh] = out.emplace(*ms, entry.path());
    if (!fresh)
      throw Error(folder.string() + ": " + it->second.filename().string() + " and " + entry.path().filename().string() +
                  " have one timestamp, expected one file per frame");
  }
  return out;
}

Eigen::Matrix4d camera_to_world(const Eigen::Vector3d& axis_angle, const Eigen::Vector3d& translation) {
  const double angle = axis_angle.norm();
  const Eigen::Matrix3d r_cw =
      angle > 0 ? Eigen::AngleAxisd(angle, axis_angle / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  Eigen::Matrix4d t_wc = Eigen::Matrix4d::Identity();
  t_wc.block<3, 3>(0, 0) = r_cw.transpose();
  t_wc.block<3, 1>(0, 3) = -r_cw.transpose() * translation;
  return t_wc;
}

// The sample nearest to `ms`, if less than the tolerance away; the earlier one on a tie.
const TrajectorySample* nearest_sample(const std::vector<TrajectorySample>& samples, int64_t ms) {
  const auto after = std::lower_bound(samples.begin(), samples.end(), ms,
                                      [](const TrajectorySample& s, int64_t t) { return s.timestamp_ms < t; });
  const TrajectorySample* best = nullptr;
  if (after != samples.end()) best = &*after;
  if (after != samples.begin()) {
    const TrajectorySample* before = &*std::prev(after);
    if (!best || ms - before->timestamp_ms <= best->timestamp_ms - ms) best = before;
  }
  return best && std::abs(best->timestamp_ms - ms) < kTrajectoryToleranceMs ? best : nullptr;
}

// The frame's .pincam: at its timestamp, else one millisecond before or after it, as the released
// loader looks for it (the two files' names are rounded apart).
const fs::path* pincam_of(const std::map<int64_t, fs::path>& pincams, int64_t ms) {
  for (const int64_t t : {ms, ms - 1, ms + 1})
    if (const auto it = pincams.find(t); it != pincams.end()) return &it->second;
  return nullptr;
}

}  // namespace

bool is_arkit_capture(const fs::path& dir) { return layout_of(dir).has_value(); }

Pincam read_pincam(const fs::path& path) {
  const std::vector<double> v = read_numbers(path, ".pincam file");
  if (v.size() != 6)
    throw Error(path.string() + ": " + std::to_string(v.size()) + " numbers, expected 6 (width height fx fy cx cy)");
  if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    throw Error(path.string() + ": expected finite numbers (width height fx fy cx cy)");
  for (const double side : {v[0], v[1]})
    if (!(side >= 1 && side <= kMaxImageSide && side == std::floor(side)))
      throw Error(path.string() + ": image size " + std::to_string(v[0]) + " x " + std::to_string(v[1]) +
                  ", expected whole pixels from 1 to 100000");
  Pincam p;
  p.width = uint32_t(v[0]);
  p.height = uint32_t(v[1]);
  p.k << v[2], 0, v[4], 0, v[3], v[5], 0, 0, 1;
  return p;
}

std::vector<TrajectorySample> read_trajectory(const fs::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw Error(file + ": cannot open (expected the capture's trajectory, lowres_wide.traj)");
  std::vector<TrajectorySample> samples;
  std::string text;
  for (size_t line = 1; std::getline(in, text); ++line) {
    const std::vector<double> v = parse_numbers(text, file, line);
    if (v.empty()) continue;
    const std::string where = file + ": line " + std::to_string(line);
    if (v.size() != 7)
      throw Error(where + ": " + std::to_string(v.size()) +
                  " numbers, expected 7 (timestamp, axis-angle rotation, translation)");
    if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
      throw Error(where + ": expected finite numbers (timestamp, axis-angle rotation, translation)");
    const Eigen::Vector3d rotation(v[1], v[2], v[3]), translation(v[4], v[5], v[6]);
    if (rotation.norm() > kMaxAngle)
      throw Error(where + ": a rotation of " + std::to_string(rotation.norm()) + " rad, expected at most 1000");
    samples.push_back({to_ms(v[0], where), camera_to_world(rotation, translation), line});
  }
  if (samples.empty()) throw Error(file + ": no samples (expected lines of 7 numbers)");
  std::stable_sort(samples.begin(), samples.end(), [](const TrajectorySample& a, const TrajectorySample& b) {
    return a.timestamp_ms < b.timestamp_ms;
  });
  for (size_t i = 1; i < samples.size(); ++i)
    if (samples[i].timestamp_ms == samples[i - 1].timestamp_ms)
      throw Error(file + ": lines " + std::to_string(samples[i - 1].line) + " and " + std::to_string(samples[i].line) +
                  " have one timestamp, expected one sample per frame");
  return samples;
}

ArkitCapture read_arkit_capture(const fs::path& dir) {
  const std::optional<Layout> layout = layout_of(dir);
  if (!layout)
    throw Error(dir.string() +
                ": not an ARKitScenes capture (expected lowres_wide/, or a folder <video_id>_frames "
                "holding it)");
  ArkitCapture capture;
  capture.dir = layout->capture;
  capture.video_id = layout->video_id;
  capture.trajectory = layout->frames / "lowres_wide.traj";
  if (!fs::is_regular_file(capture.trajectory))
    throw Error(capture.trajectory.string() + ": no such file (expected the capture's trajectory)");
  if (const fs::path a = capture.dir / (capture.video_id + "_3dod_annotation.json"); fs::is_regular_file(a))
    capture.annotation = a;

  const std::vector<TrajectorySample> samples = read_trajectory(capture.trajectory);
  const fs::path intrinsics = layout->frames / "lowres_wide_intrinsics";
  const std::map<int64_t, fs::path> pincams = files_by_timestamp(intrinsics, ".pincam", "the frames' .pincam files");
  const std::map<int64_t, fs::path> colour =
      files_by_timestamp(layout->frames / "lowres_wide", ".png", "the colour frames <video_id>_<t>.png");
  if (colour.empty())
    throw Error((layout->frames / "lowres_wide").string() + ": no frames (expected files named <video_id>_<t>.png)");
  for (const auto& [ms, path] : colour) {
    ArkitFrame f;
    f.color = path;
    f.stem = path.stem().string();
    f.timestamp_ms = ms;
    const fs::path* pincam = pincam_of(pincams, ms);
    if (!pincam)
      throw Error((intrinsics / (f.stem + ".pincam")).string() +
                  ": no such file (every lowres_wide frame needs its intrinsics, named by its timestamp to 1 ms)");
    f.pincam = *pincam;
    f.intrinsics = read_pincam(*pincam);
    if (const TrajectorySample* s = nearest_sample(samples, ms)) {
      f.camera_to_world = s->camera_to_world;
      f.pose_source = capture.trajectory.string() + ": line " + std::to_string(s->line);
    }
    capture.frames.push_back(std::move(f));
  }
  return capture;
}

}  // namespace odam::io
