#include "host/backend/mesh.h"

#include "host/core/sampling.h"

namespace odam::backend {

Mesh mesh(const SuperQuadric& q, int rings, int segments) {
  const SurfaceGrid g = equal_distance_grid(q.axes, q.epsilon, rings, segments);
  Mesh m;
  m.vertices.push_back(q.to_world(surface_point(q, SurfaceAngle::of(g.etas.front(), 0))));  // south pole
  for (size_t i = 1; i + 1 < g.etas.size(); ++i)
    for (const double omega : g.omegas)
      m.vertices.push_back(q.to_world(surface_point(q, SurfaceAngle::of(g.etas[i], omega))));
  m.vertices.push_back(q.to_world(surface_point(q, SurfaceAngle::of(g.etas.back(), 0))));  // north pole

  const uint32_t s = uint32_t(segments), inner = uint32_t(rings - 1), north = uint32_t(m.vertices.size() - 1);
  auto at = [&](uint32_t ring, uint32_t seg) { return 1 + ring * s + seg % s; };
  // Longitude grows counter-clockwise about +z and latitude upwards, so (ring, seg) ->
  // (ring, seg + 1) -> (ring + 1, seg) winds counter-clockwise seen from outside.
  for (uint32_t j = 0; j < s; ++j) m.triangles.push_back({0, at(0, j + 1), at(0, j)});
  for (uint32_t i = 0; i + 1 < inner; ++i)
    for (uint32_t j = 0; j < s; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (uint32_t j = 0; j < s; ++j) m.triangles.push_back({at(inner - 1, j), at(inner - 1, j + 1), north});
  return m;
}

}  // namespace odam::backend
