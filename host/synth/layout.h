#pragma once
// A room's layout: its size and finish, the objects of the 8 classes (the ground truth) and the
// clutter that is not (background). Objects come in the groups real rooms have: chairs around a
// table, a desk with displays and a chair, sofas around a coffee table, rows of identical
// bookshelves or cabinets against a wall, a bathtub, bins.
#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

#include "host/synth/footprint.h"

namespace odam::synth {

struct PlacedObject {
  int class_id = 0;
  int instance = 0;  // 1..n, the value of its pixels in the instance images
  Eigen::Vector3f size{1, 1, 1};
  Eigen::Vector3f base{0, 0, 0};  // centre of the bottom face: footprint centre, height it stands at
  float yaw = 0;
  uint64_t style = 0;  // mesh style; members of a repetitive set share it (and the size)

  Footprint footprint() const { return {base.head<2>(), size.head<2>() / 2, yaw}; }
};

enum class ClutterKind { Plant, FloorLamp, Rug, Picture, Door, Window, TableItem, Carton };

// Clutter that stands solid on the floor: the camera keeps clear of it and it casts contact
// shadows (plants, floor lamps, cartons; not rugs, wall items or table items).
bool solid_on_floor(ClutterKind k);

// Background things that occlude, distract and dress the room (instance 0).
struct Clutter {
  ClutterKind kind = ClutterKind::Plant;
  Eigen::Vector3f size{1, 1, 1};  // the same axes as an object's; wall items: x is the thickness
  Eigen::Vector3f base{0, 0, 0};
  float yaw = 0;
  uint64_t style = 0;

  Footprint footprint() const { return {base.head<2>(), size.head<2>() / 2, yaw}; }
};

struct RoomLayout {
  Eigen::Vector3f extent{5, 4, 2.7f};  // the room is [0, x] x [0, y] x [0, z]
  std::vector<PlacedObject> objects;
  std::vector<Clutter> clutter;
  uint64_t finish = 0;  // seed of the floor, wall and lighting choices
};

// How much the objects hide each other. Heavy rooms are the real-world case the back-end must
// survive (docs/synth.md, "Heavy occlusion"): chairs pushed under their tables, pieces packed
// against each other and the walls, cartons on the floor in front of objects, crowded tables.
enum class Occlusion { Normal, Heavy };

// The layout of one room; the same seed (and occlusion) gives the same room. A room always has at
// least 4 objects and 1 m^2 of floor where the camera can walk (rooms that do not are drawn again).
RoomLayout generate_layout(uint64_t seed, Occlusion occlusion = Occlusion::Normal);

Occlusion parse_occlusion(std::string_view s);  // throws std::invalid_argument listing the choices

// Everything standing on the floor that the camera must keep clear of.
std::vector<Footprint> floor_obstacles(const RoomLayout& room);

// Whether the camera may stand at p: `margin` metres from the walls and from every obstacle.
bool camera_can_stand(const RoomLayout& room, const std::vector<Footprint>& obstacles, const Eigen::Vector2f& p,
                      float margin);

}  // namespace odam::synth
