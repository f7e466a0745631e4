#pragma once
// The independent answer for the renderer tests: rays through pixel centres, cast in double
// precision against boxes and triangles.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>

#include "host/core/box3d.h"
#include "host/synth/camera.h"
#include "host/synth/mesh.h"

namespace odam::synth::test {

struct Ray {
  Eigen::Vector3d origin, dir;  // dir: unit length, world frame
  double dir_z_camera = 1;      // the camera-frame z of dir: depth = t * dir_z_camera
};

// The ray through image point (u, v) (pixel centres are integers, as in camera.h).
inline Ray pixel_ray(const Eigen::Matrix4d& t_wc, const Pinhole& c, double u, double v) {
  const Eigen::Vector3d d_cam((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
  const Eigen::Vector3d d = t_wc.block<3, 3>(0, 0) * d_cam;
  return {t_wc.block<3, 1>(0, 3), d.normalized(), 1.0 / d.norm()};
}

// Entry distance of the ray into the yaw-turned box grown by `grow` metres, if it hits it (a ray
// starting inside also hits).
inline std::optional<double> hit_box(const Ray& r, const Box3D& b, double grow = 0) {
  const Eigen::AngleAxisd turn(-b.yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d o = turn * (r.origin - Eigen::Vector3d(b.center[0], b.center[1], b.center[2]));
  const Eigen::Vector3d d = turn * r.dir;
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double h = b.size[size_t(i)] / 2 + grow;
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > h) return std::nullopt;
      continue;
    }
    double t0 = (-h - o[i]) / d[i], t1 = (h - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (lo > hi) return std::nullopt;
  return lo;
}

// Distance along the ray to the triangle (Moller-Trumbore), if it hits it in front.
inline std::optional<double> hit_triangle(const Ray& r, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = r.dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const Eigen::Vector3d s = r.origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = r.dir.dot(q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = e2.dot(q) / det;
  if (t <= 0) return std::nullopt;
  return t;
}

// The nearest triangle the ray hits beyond the near plane (camera depth `near`): its index and
// distance, or index -1.
inline std::pair<int, double> nearest_triangle(const Ray& r, const Mesh& mesh, double near) {
  int best = -1;
  double best_t = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const auto hit =
        hit_triangle(r, mesh.vertices[t.v[0]].position.cast<double>(), mesh.vertices[t.v[1]].position.cast<double>(),
                     mesh.vertices[t.v[2]].position.cast<double>());
    if (hit && *hit < best_t && *hit * r.dir_z_camera >= near) {
      best_t = *hit;
      best = int(i);
    }
  }
  return {best, best_t};
}

}  // namespace odam::synth::test
