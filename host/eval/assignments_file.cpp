#include "host/eval/assignments_file.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <set>
#include <string>

#include "host/io/atomic_file.h"
#include "host/io/json_fields.h"

namespace odam::eval {
namespace {

using nlohmann::json;
using Where = io::JsonWhere;

constexpr std::int64_t kMaxId = std::numeric_limits<int32_t>::max();

// An array of integers in [lo, kMaxId], of exactly `n` entries when n >= 0.
std::vector<int> integers(const json& v, std::int64_t lo, std::int64_t n, const std::string& why, const Where& w) {
  const std::string expected = "expected " + (n >= 0 ? std::to_string(n) + " " : std::string()) + "integers in [" +
                               std::to_string(lo) + ", " + std::to_string(kMaxId) + "]" + why;
  if (!v.is_array() || (n >= 0 && std::int64_t(v.size()) != n)) w.fail(expected);
  std::vector<int> out;
  for (const json& x : v) {
    if (!x.is_number_integer()) w.fail(expected);
    const std::int64_t i = x.get<std::int64_t>();
    if (i < lo || i > kMaxId) w.fail(expected);
    out.push_back(int(i));
  }
  return out;
}

}  // namespace

std::vector<AssignedDetection> read_assignments(const std::filesystem::path& path) {
  const Where file{path.string(), ""};
  const json root = io::parse_json_file(path);
  io::json_object(root, file);
  const json& frames = io::json_array(io::json_member(root, "frames", file), file / "frames");
  std::vector<AssignedDetection> out;
  std::set<std::int64_t> seen;
  for (size_t f = 0; f < frames.size(); ++f) {
    const Where w = (file / "frames")[f];
    io::json_object(frames[f], w);
    const std::int64_t frame = io::json_integer(io::json_member(frames[f], "frame", w), w / "frame");
    if (frame < 0 || frame > std::numeric_limits<uint32_t>::max()) (w / "frame").fail("expected a frame id >= 0");
    if (!seen.insert(frame).second) (w / "frame").fail("frame " + std::to_string(frame) + " is listed twice");
    const auto tracks = integers(io::json_member(frames[f], "tracks", w), -1, -1, "", w / "tracks");
    const auto instances = integers(io::json_member(frames[f], "instances", w), 0, std::int64_t(tracks.size()),
                                    ", as many as \"tracks\"", w / "instances");
    for (size_t i = 0; i < tracks.size(); ++i)
      out.push_back({tracks[i], instances[i] > 0 ? instances[i] : kNoInstance, uint32_t(frame)});
  }
  return out;
}

void write_assignments(const std::filesystem::path& path, std::span<const AssignedDetection> detections,
                       const nlohmann::json& meta) {
  std::vector<AssignedDetection> sorted(detections.begin(), detections.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const AssignedDetection& a, const AssignedDetection& b) { return a.frame < b.frame; });
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (const AssignedDetection& d : sorted) {
    if (frames.empty() || frames.back()["frame"] != d.frame)
      frames.push_back({{"frame", d.frame}, {"tracks", json::array()}, {"instances", json::array()}});
    frames.back()["tracks"].push_back(d.track < 0 ? -1 : d.track);
    frames.back()["instances"].push_back(d.instance < 0 ? 0 : d.instance);
  }
  // One frame a line: a long run stays readable.
  std::string text = "{\"frames\": [";
  for (size_t i = 0; i < frames.size(); ++i) text += (i ? ",\n  " : "\n  ") + frames[i].dump();
  text += "\n]";
  if (!meta.is_null()) text += ",\n\"meta\": " + meta.dump();
  io::write_file_atomically(path, text + "}\n");
}

}  // namespace odam::eval
