#pragma once
// A CPU z-buffer rasterizer. Triangles are clipped against the near plane (and a guard band
// around the image) in camera space, so geometry behind the camera never reaches the screen;
// vertices are snapped to 1/4096 pixel and covered pixels found with exact integer edge
// functions and a tie rule, so triangles sharing an edge leave neither gaps nor double hits.
// A pixel is covered when its centre (see camera.h) is inside a triangle. Each pixel keeps the
// nearest triangle and its perspective-correct barycentric coordinates; shading happens later,
// once per visible pixel.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "host/synth/camera.h"
#include "host/synth/mesh.h"

namespace odam::synth {

inline constexpr float kNearPlane = 0.05f;  // metres

struct GBuffer {
  int width = 0, height = 0;
  std::vector<float> inv_depth;              // 1/z of the nearest surface, 0 where none
  std::vector<int32_t> triangle;             // its index in the mesh, -1 where none
  std::vector<Eigen::Vector2f> barycentric;  // weights of its vertices 1 and 2 (vertex 0: the rest)

  void reset(int w, int h);
};

// Draws every triangle of `mesh` (both sides) seen from the camera-to-world pose `t_wc`.
void rasterize(const Mesh& mesh, const Eigen::Matrix4d& t_wc, const Pinhole& camera, GBuffer& out);

}  // namespace odam::synth
