#include "host/synth/synth.h"

#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "host/core/error.h"
#include "host/io/file.h"
#include "host/io/json_fields.h"
#include "host/synth/layout.h"
#include "host/synth/mesh_area.h"
#include "host/synth/random.h"
#include "host/synth/room_area.h"
#include "host/synth/scan_bake.h"
#include "host/synth/scan_mesh.h"
#include "host/synth/scene.h"
#include "host/synth/trajectory.h"

namespace odam::synth {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Style parse_style(std::string_view s) {
  if (s == "procedural") return Style::Procedural;
  if (s == "scan") return Style::Scan;
  if (s == "photo") return Style::Photo;
  throw std::invalid_argument("--style expects procedural, scan or photo, got '" + std::string(s) + "'");
}

std::string room_scene_name(uint64_t seed, int index) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "synth%llu_%04d", static_cast<unsigned long long>(seed), index);
  return buf;
}

SceneReport write_room_scene(const std::filesystem::path& out, int index, const SynthOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const uint64_t seed = child_seed(o.seed, uint64_t(index));
  const RoomLayout room = generate_layout(seed, o.occlusion);
  Scene scene = build_room_scene(room);
  // The same poses in either style, so a room and its scan see the same views.
  const auto poses = scan_trajectory(room_scan_area(room, child_seed(seed, 1)), o.frames, child_seed(seed, 2));
  SceneReport r{room_scene_name(o.seed, index), o.frames, int(scene.objects.size()), 0};
  const std::string gt = ground_truth_json(r.name, scene.objects);
  if (o.style == Style::Scan) {
    const io::PlyMesh ply = bake_scan(scene, ScanStyle{}, child_seed(seed, 3));
    Scene scan;  // what --mesh makes of the file: unlit, the default sensor
    scan.mesh = scan_from_ply(ply, r.name + " (scan)").mesh;
    SequenceOptions so = o.sequence;
    so.extra_files.emplace_back(
        "mesh.ply", io::ply_contents(ply, io::PlyEncoding::Binary, "odam synth --style scan: " + r.name, "instance"));
    write_sequence(out / r.name, scan, poses, gt, so);
  } else if (o.style == Style::Photo) {
    SequenceOptions so = o.sequence;
    so.photo = random_photo_effects(child_seed(seed, 4), scene.sensor);
    write_sequence(out / r.name, scene, poses, gt, so);
  } else {
    write_sequence(out / r.name, scene, poses, gt, o.sequence);
  }
  r.seconds = seconds_since(t0);
  return r;
}

SceneReport write_mesh_scene(const std::filesystem::path& out, const std::filesystem::path& ply,
                             const std::optional<std::filesystem::path>& gt, const SynthOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string gt_text, name = ply.stem().string();
  int objects = 0;
  if (gt) {
    const auto bytes = io::read_file(*gt);
    gt_text.assign(bytes.begin(), bytes.end());
    nlohmann::json j = io::parse_json(gt_text, gt->string());
    if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array())
      throw Error(gt->string() + ": expected an object with an \"objects\" array (GT.json)");
    if (j.contains("scene")) {
      if (!j["scene"].is_string() || j["scene"].get<std::string>().empty())
        throw Error(gt->string() + ": \"scene\" must be a non-empty string");
      name = j["scene"].get<std::string>();
    }
    objects = int(j["objects"].size());
  }
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw std::invalid_argument("'" + name + "' cannot name a scene directory");
  ScanMesh ply_mesh = read_scan(ply);
  Scene scene;
  scene.mesh = std::move(ply_mesh.mesh);
  const uint64_t seed = child_seed(o.seed, 0);
  const auto poses = scan_trajectory(mesh_scan_area(scene.mesh, child_seed(seed, 1)), o.frames, child_seed(seed, 2));
  SequenceOptions so = o.sequence;
  so.instances = ply_mesh.has_instance;
  write_sequence(out / name, scene, poses, gt_text, so);
  return {name, o.frames, objects, seconds_since(t0)};
}

}  // namespace odam::synth
