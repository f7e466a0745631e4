#pragma once
// The triangle soup the renderer draws: per-vertex position, normal, colour and solid-texture
// coordinate; per-triangle material and instance id (0 = background).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace odam::synth {

// How a surface's colour varies across it. Textures are solid (evaluated at the 3D texture
// coordinate), so primitives need no UV layout.
enum class Pattern : uint8_t {
  Plain,     // the vertex colour
  Wood,      // grain rings along the texture y axis
  Fabric,    // fine weave noise
  Planks,    // floor boards along x, staggered joints
  Tiles,     // square tiles with grout of colour2
  Plaster,   // low-contrast blotchy noise
  Carpet,    // speckled noise
  Screen,    // dark glossy panel with a faint gradient
  Emissive,  // unlit, bright (windows, ceiling lamps)
  Unlit,     // the vertex colour as is (scanned meshes carry baked lighting)
};

struct Material {
  Pattern pattern = Pattern::Plain;
  float scale = 1;                            // metres per pattern period (boards, tiles, grain)
  Eigen::Vector3f colour2{0.5f, 0.5f, 0.5f};  // grout, joints, secondary tone
};

struct Vertex {
  Eigen::Vector3f position;
  Eigen::Vector3f normal;
  Eigen::Vector3f colour;  // linear RGB in [0, 1]
  Eigen::Vector3f tex;     // solid-texture coordinate (object frame for objects)
};

struct Triangle {
  std::array<uint32_t, 3> v;
  uint16_t material = 0;
  uint16_t instance = 0;
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<Triangle> triangles;
  std::vector<Material> materials;

  // Adds `m` moved by `pose` (rotation and translation; normals turned, texture kept). Its
  // materials are appended and its triangles take `instance` unless that is negative.
  void append(const Mesh& m, const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity(), int instance = -1);
  uint16_t add_material(const Material& m);
};

}  // namespace odam::synth
