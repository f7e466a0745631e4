#pragma once
// A triangle mesh of a super-quadric for export (objects.ply): the equal-distance latitude-
// longitude grid of sampling.h, closed by one vertex at each pole. Triangles wind counter-
// clockwise seen from outside.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "host/core/superquadric.h"

namespace odam::backend {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;  // world frame
  std::vector<std::array<uint32_t, 3>> triangles;
};

// (rings - 1) x segments grid vertices plus the two poles.
Mesh mesh(const SuperQuadric& q, int rings = 24, int segments = 48);

}  // namespace odam::backend
