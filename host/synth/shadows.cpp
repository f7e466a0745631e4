#include "host/synth/shadows.h"

#include <algorithm>
#include <cmath>

#include "host/synth/rasterizer.h"

namespace odam::synth {
namespace {

// Face f looks along +-axis (f / 2) of the world; its camera's x and y axes.
struct FaceAxes {
  Eigen::Vector3f forward, right, down;
};

FaceAxes make_face_axes(int f) {
  const int axis = f / 2;
  const float sign = (f % 2) ? -1.f : 1.f;
  Eigen::Vector3f forward = Eigen::Vector3f::Zero();
  forward[axis] = sign;
  // Any right-handed frame does: up is +z for the side faces and +y for the top and bottom.
  const Eigen::Vector3f up = axis == 2 ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f right = forward.cross(up).normalized();
  return {forward, right, forward.cross(right)};
}

const std::array<FaceAxes, 6>& face_axes() {
  static const std::array<FaceAxes, 6> axes = {make_face_axes(0), make_face_axes(1), make_face_axes(2),
                                               make_face_axes(3), make_face_axes(4), make_face_axes(5)};
  return axes;
}

}  // namespace

ShadowCube render_shadow_cube(const Mesh& mesh, const Eigen::Vector3f& light, int size) {
  Mesh casters;
  casters.vertices = mesh.vertices;
  casters.materials = mesh.materials;
  for (const auto& t : mesh.triangles)
    if (mesh.materials[t.material].pattern != Pattern::Emissive) casters.triangles.push_back(t);
  ShadowCube cube;
  cube.centre = light;
  cube.size = size;
  const Pinhole face{size / 2.0, size / 2.0, (size - 1) / 2.0, (size - 1) / 2.0, size, size};
  GBuffer g;
  for (int f = 0; f < 6; ++f) {
    const FaceAxes& a = face_axes()[size_t(f)];
    Eigen::Matrix4d t_wc = Eigen::Matrix4d::Identity();
    t_wc.block<3, 1>(0, 0) = a.right.cast<double>();
    t_wc.block<3, 1>(0, 1) = a.down.cast<double>();
    t_wc.block<3, 1>(0, 2) = a.forward.cast<double>();
    t_wc.block<3, 1>(0, 3) = light.cast<double>();
    rasterize(casters, t_wc, face, g);
    cube.depth[size_t(f)].resize(g.inv_depth.size());
    for (size_t i = 0; i < g.inv_depth.size(); ++i)
      cube.depth[size_t(f)][i] = g.inv_depth[i] > 0 ? 1.f / g.inv_depth[i] : INFINITY;
  }
  return cube;
}

float ShadowCube::light_reaching(const Eigen::Vector3f& p, const Eigen::Vector3f& normal) const {
  const Eigen::Vector3f d = p + 0.02f * normal - centre;
  int axis = 0;
  d.cwiseAbs().maxCoeff(&axis);
  const int f = 2 * axis + (d[axis] < 0 ? 1 : 0);
  const FaceAxes& a = face_axes()[size_t(f)];
  const float z = d.dot(a.forward);
  if (!(z > 1e-4f)) return 1;
  const float half = float(size) / 2;
  const float u = half * d.dot(a.right) / z + (float(size) - 1) / 2;
  const float v = half * d.dot(a.down) / z + (float(size) - 1) / 2;
  // Bilinear over the four nearest texels of the comparison (lit 1, shadowed 0).
  const int u0 = std::clamp(int(std::floor(u)), 0, size - 2), v0 = std::clamp(int(std::floor(v)), 0, size - 2);
  const float fu = std::clamp(u - float(u0), 0.f, 1.f), fv = std::clamp(v - float(v0), 0.f, 1.f);
  const std::vector<float>& map = depth[size_t(f)];
  const float bias = 0.01f + 0.01f * z;
  auto lit = [&](int x, int y) { return z <= map[size_t(y * size + x)] + bias ? 1.f : 0.f; };
  const float top = lit(u0, v0) * (1 - fu) + lit(u0 + 1, v0) * fu;
  const float bottom = lit(u0, v0 + 1) * (1 - fu) + lit(u0 + 1, v0 + 1) * fu;
  return top * (1 - fv) + bottom * fv;
}

}  // namespace odam::synth
