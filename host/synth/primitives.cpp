#include "host/synth/primitives.h"

#include <cmath>
#include <numbers>

namespace odam::synth {
namespace {

constexpr float kTwoPi = 2 * std::numbers::pi_v<float>;

uint32_t push(Mesh& mesh, const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Surface& s,
              const Eigen::Isometry3f& pose) {
  const Eigen::Vector3f q = pose * p;
  mesh.vertices.push_back({q, (pose.linear() * n).normalized(), s.colour, q});
  return uint32_t(mesh.vertices.size() - 1);
}

void quad(Mesh& mesh, uint32_t a, uint32_t b, uint32_t c, uint32_t d, uint16_t material) {
  mesh.triangles.push_back({{a, b, c}, material, 0});
  mesh.triangles.push_back({{a, c, d}, material, 0});
}

// sign(v) |v|^e: the super-quadric's signed power.
float spow(float v, float e) { return std::copysign(std::pow(std::abs(v), e), v); }

}  // namespace

void add_box(Mesh& mesh, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Surface& s,
             const Eigen::Isometry3f& pose) {
  // Each face: its normal axis, and its two in-plane axes in an order that winds outwards.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = side ? 1.f : -1.f;
      Eigen::Vector3f corner[4];
      const float cu[4] = {lo[u], hi[u], hi[u], lo[u]}, cv[4] = {lo[v], lo[v], hi[v], hi[v]};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = side ? hi[axis] : lo[axis];
        corner[k][u] = cu[k];
        corner[k][v] = cv[k];
      }
      uint32_t id[4];
      for (int k = 0; k < 4; ++k) id[k] = push(mesh, corner[k], n, s, pose);
      if (side)
        quad(mesh, id[0], id[1], id[2], id[3], s.material);
      else
        quad(mesh, id[0], id[3], id[2], id[1], s.material);
    }
  }
}

void add_quad(Mesh& mesh, const std::array<Eigen::Vector3f, 4>& corners, const Eigen::Vector3f& normal,
              const Surface& s) {
  uint32_t id[4];
  for (int k = 0; k < 4; ++k) id[k] = push(mesh, corners[size_t(k)], normal, s, Eigen::Isometry3f::Identity());
  quad(mesh, id[0], id[1], id[2], id[3], s.material);
}

void add_cylinder(Mesh& mesh, float radius, float height, const Surface& s, const Eigen::Isometry3f& pose,
                  int segments) {
  const uint32_t first = uint32_t(mesh.vertices.size());
  for (int i = 0; i <= segments; ++i) {
    const float a = kTwoPi * float(i % segments) / float(segments);
    const Eigen::Vector3f n(std::cos(a), std::sin(a), 0);
    push(mesh, radius * n, n, s, pose);
    push(mesh, radius * n + Eigen::Vector3f(0, 0, height), n, s, pose);
  }
  for (int i = 0; i < segments; ++i) {
    const uint32_t b = first + 2 * uint32_t(i);
    quad(mesh, b, b + 2, b + 3, b + 1, s.material);
  }
  // The caps: a fan around a centre vertex each.
  for (int cap = 0; cap < 2; ++cap) {
    const float z = cap ? height : 0.f;
    const Eigen::Vector3f n(0, 0, cap ? 1.f : -1.f);
    const uint32_t centre = push(mesh, Eigen::Vector3f(0, 0, z), n, s, pose);
    const uint32_t ring = uint32_t(mesh.vertices.size());
    for (int i = 0; i < segments; ++i) {
      const float a = kTwoPi * float(i) / float(segments);
      push(mesh, Eigen::Vector3f(radius * std::cos(a), radius * std::sin(a), z), n, s, pose);
    }
    for (int i = 0; i < segments; ++i) {
      const uint32_t p = ring + uint32_t(i), q = ring + uint32_t((i + 1) % segments);
      mesh.triangles.push_back(
          {cap ? std::array<uint32_t, 3>{centre, p, q} : std::array<uint32_t, 3>{centre, q, p}, s.material, 0});
    }
  }
}

void add_superquadric(Mesh& mesh, const Eigen::Vector3f& a, float e1, float e2, const Surface& s,
                      const Eigen::Isometry3f& pose, int rings, int segments) {
  const uint32_t first = uint32_t(mesh.vertices.size());
  const float pi = std::numbers::pi_v<float>;
  for (int r = 0; r <= rings; ++r) {
    const float eta = -pi / 2 + pi * float(r) / float(rings);
    const float ce = std::cos(eta), se = std::sin(eta);
    for (int k = 0; k <= segments; ++k) {
      const float w = kTwoPi * float(k % segments) / float(segments);
      const float cw = std::cos(w), sw = std::sin(w);
      const Eigen::Vector3f p(a.x() * spow(ce, e1) * spow(cw, e2), a.y() * spow(ce, e1) * spow(sw, e2),
                              a.z() * spow(se, e1));
      // The gradient of the implicit function, written in the angles (finite at the poles).
      Eigen::Vector3f n(spow(ce, 2 - e1) * spow(cw, 2 - e2) / a.x(), spow(ce, 2 - e1) * spow(sw, 2 - e2) / a.y(),
                        spow(se, 2 - e1) / a.z());
      if (n.squaredNorm() < 1e-12f) n = Eigen::Vector3f(0, 0, se < 0 ? -1.f : 1.f);
      push(mesh, p, n.normalized(), s, pose);
    }
  }
  const uint32_t row = uint32_t(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const uint32_t b = first + uint32_t(r) * row + uint32_t(k);
      quad(mesh, b, b + 1, b + row + 1, b + row, s.material);
    }
}

}  // namespace odam::synth
