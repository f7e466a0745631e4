#pragma once
// A renderable scene: one mesh with instance ids, its lighting, and the ground-truth objects.
#include <string>
#include <vector>

#include "host/core/box3d.h"
#include "host/synth/layout.h"
#include "host/synth/mesh.h"
#include "host/synth/shading.h"

namespace odam::synth {

struct GtObject {
  int class_id = 0;
  int instance = 0;
  Box3D box;  // amodal, world frame
};

struct Scene {
  Mesh mesh;
  Lighting lighting;
  Sensor sensor;
  std::vector<GtObject> objects;
};

// The room's walls, floor, ceiling, lights, furniture and clutter.
Scene build_room_scene(const RoomLayout& room);

// gt/objects.json: {"scene", "objects": [{"class", "class_id", "instance", "center", "size", "yaw"}]}.
std::string ground_truth_json(const std::string& scene_name, const std::vector<GtObject>& objects);

}  // namespace odam::synth
