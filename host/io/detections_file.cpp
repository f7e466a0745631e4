#include "host/io/detections_file.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "host/core/classes.h"
#include "host/core/detection.h"
#include "host/core/error.h"
#include "host/core/limits.h"
#include "host/io/atomic_file.h"
#include "host/io/json_fields.h"

namespace odam::io {
namespace {

using nlohmann::json;

constexpr std::int64_t kMaxId = std::numeric_limits<int32_t>::max();

std::int64_t integer_in(const json& v, std::int64_t lo, std::int64_t hi, const JsonWhere& w) {
  const std::int64_t n = json_integer(v, w);
  if (n < lo || n > hi) w.fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return n;
}

// An evaluation class name, or "class_<id>" as odam::class_name spells the others.
int64_t class_of_name(const std::string& name, const JsonWhere& w) {
  if (const int id = odam::class_id_of(name); id >= 0) return id;
  const std::string prefix = "class_";
  if (name.rfind(prefix, 0) == 0 && name.size() > prefix.size() && name.size() < prefix.size() + 10 &&
      std::all_of(name.begin() + ptrdiff_t(prefix.size()), name.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::stoll(name.substr(prefix.size()));
  std::string known;
  for (const auto& n : kClassNames) known += std::string(n) + ", ";
  w.fail("unknown class '" + name + "' (expected one of " + known + "or class_<id>)");
}

uint32_t class_of(const json& d, const JsonWhere& w) {
  const json* name = json_optional(d, "class");
  const json* id = json_optional(d, "class_id");
  if (!name && !id) w.fail("expected \"class\" or \"class_id\"");
  std::optional<int64_t> by_name, by_id;
  if (name) by_name = class_of_name(json_text(*name, w / "class"), w / "class");
  if (id) by_id = integer_in(*id, 0, kMaxId, w / "class_id");
  if (by_name && by_id && *by_name != *by_id)
    w.fail("\"class\" '" + name->get<std::string>() + "' and \"class_id\" " + std::to_string(*by_id) + " disagree");
  return uint32_t(by_id ? *by_id : *by_name);
}

// Whether all detections so far had the attribute; the first detection of the file decides.
void same_as_before(std::optional<bool>& before, bool now, const char* what, const JsonWhere& w) {
  if (!before) before = now;
  if (*before != now)
    w.fail(std::string(now ? "has " : "has no ") + what + " but earlier detections " + (now ? "do not" : "do") +
           " (give it for every detection or for none)");
}

struct Reading {
  std::optional<bool> has_3d, has_instances;
};

Detection read_detection(const json& d, uint32_t query, const JsonWhere& w, Reading& r, int& instance) {
  json_object(d, w);
  Detection det;
  det.query = query;
  det.class_id = class_of(d, w);
  det.score = json_number(json_member(d, "score", w), w / "score");
  if (det.score < 0 || det.score > 1) (w / "score").fail("expected a number in [0, 1]");
  det.box = json_bounded<4>(json_member(d, "box", w), w / "box", kMaxPixelCoordinate, "px");
  if (det.box[2] < det.box[0] || det.box[3] < det.box[1]) (w / "box").fail("expected x1 <= x2 and y1 <= y2");

  const json* center = json_optional(d, "center");
  const json* size = json_optional(d, "size");
  const json* yaw = json_optional(d, "yaw");
  const int given = int(center != nullptr) + int(size != nullptr) + int(yaw != nullptr);
  if (given != 0 && given != 3) w.fail("expected \"center\", \"size\" and \"yaw\" together or none of them");
  same_as_before(r.has_3d, given == 3, "center/size/yaw", w);
  if (given == 3) {
    det.center = json_bounded<3>(*center, w / "center", kMaxDistance, "m");
    det.size = json_bounded<3>(*size, w / "size", kMaxObjectSize, "m");
    if (std::any_of(det.size.begin(), det.size.end(), [](double s) { return s < 0; }))
      (w / "size").fail("expected sizes >= 0");
    det.yaw = json_angle(*yaw, w / "yaw");
    det.depth = det.center[2];
  }

  const json* id = json_optional(d, "instance");
  same_as_before(r.has_instances, id != nullptr, "\"instance\"", w);
  instance = kNoInstance;
  if (id)
    if (const auto v = integer_in(*id, 0, kMaxId, w / "instance"); v > 0) instance = int(v);
  return det;
}

// Into ascending frame order, once: inserting each frame in place was quadratic (177k frames
// in descending order took a minute). A repeated frame is named at its second listing.
void sort_frames(std::vector<FrameDetections>& frames, const JsonWhere& where) {
  std::vector<size_t> order(frames.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return frames[a].frame < frames[b].frame; });
  size_t twice = frames.size();
  for (size_t i = 1; i < order.size(); ++i)
    if (frames[order[i]].frame == frames[order[i - 1]].frame) twice = std::min(twice, order[i]);
  if (twice < frames.size())
    (where[twice] / "frame").fail("frame " + std::to_string(frames[twice].frame) + " is listed twice");
  std::vector<FrameDetections> sorted;
  sorted.reserve(frames.size());
  for (const size_t i : order) sorted.push_back(std::move(frames[i]));
  frames = std::move(sorted);
}

}  // namespace

const FrameDetections* DetectionsFile::find(uint32_t frame) const {
  const auto it = std::lower_bound(frames.begin(), frames.end(), frame,
                                   [](const FrameDetections& f, uint32_t id) { return f.frame < id; });
  return it != frames.end() && it->frame == frame ? &*it : nullptr;
}

DetectionsFile read_detections(const std::filesystem::path& path) {
  const JsonWhere top{path.string(), ""};
  const json root = parse_json_file(path);
  json_object(root, top);
  DetectionsFile out;
  out.width = uint32_t(integer_in(json_member(root, "width", top), 1, kMaxId, top / "width"));
  out.height = uint32_t(integer_in(json_member(root, "height", top), 1, kMaxId, top / "height"));
  const json& frames = json_array(json_member(root, "frames", top), top / "frames");
  Reading reading;
  for (size_t f = 0; f < frames.size(); ++f) {
    const JsonWhere wf = (top / "frames")[f];
    json_object(frames[f], wf);
    FrameDetections fd;
    fd.frame = uint32_t(
        integer_in(json_member(frames[f], "frame", wf), 0, std::numeric_limits<uint32_t>::max(), wf / "frame"));
    const json& list = json_array(json_member(frames[f], "detections", wf), wf / "detections");
    for (size_t i = 0; i < list.size(); ++i) {
      int instance = kNoInstance;
      fd.detections.push_back(read_detection(list[i], uint32_t(i), (wf / "detections")[i], reading, instance));
      fd.instances.push_back(instance);
    }
    out.frames.push_back(std::move(fd));
  }
  sort_frames(out.frames, top / "frames");
  out.has_3d = reading.has_3d.value_or(false);
  out.has_instances = reading.has_instances.value_or(false);
  // Yaws written before odam took the released camera azimuth are a quarter turn off; read as
  // they are, every elongated object would swap its length and width in the world.
  if (out.has_3d) {
    const json* azimuth = json_optional(root, "azimuth");
    if (!azimuth || !azimuth->is_string() || azimuth->get<std::string>() != kAzimuth)
      (top / "azimuth")
          .fail(std::string(azimuth ? "is " + azimuth->dump() : "is missing") + ", expected \"" + kAzimuth +
                "\" (the yaws' camera azimuth, docs/files.md); a file from an older odam measured them from the "
                "camera's right axis: make it again with this odam");
  }
  return out;
}

void write_detections(const std::filesystem::path& path, const DetectionsFile& file, const nlohmann::json& meta) {
  // One frame per line: readable, and diffs of two runs line up by frame.
  std::string text = "{\"width\": " + std::to_string(file.width) + ", \"height\": " + std::to_string(file.height);
  if (file.has_3d) text += std::string(", \"azimuth\": \"") + kAzimuth + "\"";
  if (!meta.is_null()) text += ", \"meta\": " + meta.dump();
  text += ",\n \"frames\": [";
  for (size_t n = 0; n < file.frames.size(); ++n) {
    const FrameDetections& f = file.frames[n];
    if (file.has_instances && f.instances.size() != f.detections.size())
      throw Error(path.string() + ": frame " + std::to_string(f.frame) + " has " + std::to_string(f.detections.size()) +
                  " detections but " + std::to_string(f.instances.size()) + " instance ids");
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (size_t i = 0; i < f.detections.size(); ++i) {
      const Detection& d = f.detections[i];
      nlohmann::ordered_json j = {
          {"class", odam::class_name(d.class_id)}, {"class_id", d.class_id}, {"score", d.score}, {"box", d.box}};
      if (file.has_3d) {
        j["center"] = d.center;
        j["size"] = d.size;
        j["yaw"] = d.yaw;
      }
      if (file.has_instances) j["instance"] = std::max(f.instances[i], 0);
      list.push_back(std::move(j));
    }
    const nlohmann::ordered_json frame = {{"frame", f.frame}, {"detections", std::move(list)}};
    text += (n == 0 ? "\n  " : ",\n  ") + frame.dump();
  }
  text += "]}\n";
  write_file_atomically(path, text);
}

}  // namespace odam::io
