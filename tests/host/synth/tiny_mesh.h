#pragma once
// A handmade scan for the --mesh tests: a 4 m x 4 m grey floor and a red 0.6 m cube (instance 5)
// standing in its middle, written as ascii or binary little-endian PLY.
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace odam::synth::test {

struct TinyVertex {
  float x, y, z;
  uint8_t r, g, b;
  int32_t instance;
};

inline std::vector<TinyVertex> tiny_vertices() {
  std::vector<TinyVertex> v = {{0, 0, 0, 128, 128, 128, 0},
                               {4, 0, 0, 128, 128, 128, 0},
                               {4, 4, 0, 128, 128, 128, 0},
                               {0, 4, 0, 128, 128, 128, 0}};
  for (int i = 0; i < 8; ++i)
    v.push_back({(i & 1) ? 2.3f : 1.7f, (i & 2) ? 2.3f : 1.7f, (i & 4) ? 0.6f : 0.f, 200, 30, 20, 5});
  return v;
}

// The floor as one quad (a polygon of 4, split by the reader), the cube as 12 triangles.
inline std::vector<std::vector<int>> tiny_faces() {
  std::vector<std::vector<int>> f = {{0, 1, 2, 3}};
  const std::array<std::array<int, 4>, 6> quads{
      {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}}};
  for (const auto& q : quads) {
    f.push_back({4 + q[0], 4 + q[1], 4 + q[2]});
    f.push_back({4 + q[0], 4 + q[2], 4 + q[3]});
  }
  return f;
}

inline std::string tiny_ply(bool binary) {
  const auto v = tiny_vertices();
  const auto f = tiny_faces();
  std::string s = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                  " 1.0\ncomment handmade\nelement vertex " + std::to_string(v.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int instance\n"
                  "element face " +
                  std::to_string(f.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, size_t n) { s.append(static_cast<const char*>(p), n); };
  for (const auto& x : v) {
    if (binary) {
      put(&x.x, 4), put(&x.y, 4), put(&x.z, 4), put(&x.r, 1), put(&x.g, 1), put(&x.b, 1), put(&x.instance, 4);
    } else {
      s += std::to_string(x.x) + " " + std::to_string(x.y) + " " + std::to_string(x.z) + " " + std::to_string(x.r) +
           " " + std::to_string(x.g) + " " + std::to_string(x.b) + " " + std::to_string(x.instance) + "\n";
    }
  }
  for (const auto& face : f) {
    const uint8_t n = uint8_t(face.size());
    if (binary) {
      put(&n, 1);
      for (int i : face) {
        const int32_t k = i;
        put(&k, 4);
      }
    } else {
      s += std::to_string(int(n));
      for (int i : face) s += " " + std::to_string(i);
      s += "\n";
    }
  }
  return s;
}

}  // namespace odam::synth::test
