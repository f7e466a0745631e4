#include "host/synth/mesh_area.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include "host/synth/random.h"

namespace odam::synth {
namespace {

constexpr float kCell = 0.1f;

struct Grid {
  Eigen::Vector2f origin;
  int nx = 0, ny = 0;
  std::vector<uint8_t> floor, occupied;
  int index(int x, int y) const { return y * nx + x; }
};

}  // namespace

ScanArea mesh_scan_area(const Mesh& mesh, uint64_t seed) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  std::vector<float> zs;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v.position);
    hi = hi.cwiseMax(v.position);
    zs.push_back(v.position.z());
  }
  // The floor: the lowest percent of the vertices (robust to a few stray points below it).
  std::nth_element(zs.begin(), zs.begin() + long(zs.size() / 100), zs.end());
  const float floor_z = zs[zs.size() / 100];

  auto grid = std::make_shared<Grid>();
  grid->origin = lo.head<2>();
  grid->nx = std::max(1, int(std::ceil((hi.x() - lo.x()) / kCell)) + 1);
  grid->ny = std::max(1, int(std::ceil((hi.y() - lo.y()) / kCell)) + 1);
  grid->floor.assign(size_t(grid->nx) * size_t(grid->ny), 0);
  grid->occupied = grid->floor;
  // Sample every triangle about every 5 cm: low samples are floor, the rest up to head height
  // are things the camera must not enter.
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices[t.v[0]].position;
    const Eigen::Vector3f& b = mesh.vertices[t.v[1]].position;
    const Eigen::Vector3f& c = mesh.vertices[t.v[2]].position;
    const float longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::clamp(int(longest / 0.05f) + 1, 1, 400);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3f p = a + (b - a) * (float(i) / float(n)) + (c - a) * (float(j) / float(n));
        const int x = int((p.x() - grid->origin.x()) / kCell), y = int((p.y() - grid->origin.y()) / kCell);
        if (x < 0 || y < 0 || x >= grid->nx || y >= grid->ny) continue;
        if (p.z() < floor_z + 0.1f)
          grid->floor[size_t(grid->index(x, y))] = 1;
        else if (p.z() < floor_z + 2.0f)
          grid->occupied[size_t(grid->index(x, y))] = 1;
      }
  }
  ScanArea a;
  a.lo = lo.head<2>();
  a.hi = hi.head<2>();
  a.floor_z = floor_z;
  a.free = [grid](const Eigen::Vector2f& p, float margin) {
    const int x = int((p.x() - grid->origin.x()) / kCell), y = int((p.y() - grid->origin.y()) / kCell);
    if (x < 0 || y < 0 || x >= grid->nx || y >= grid->ny || !grid->floor[size_t(grid->index(x, y))]) return false;
    const int r = int(std::ceil(margin / kCell));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= grid->nx || v >= grid->ny) return false;  // the scan's edge
        if (float(dx * dx + dy * dy) * kCell * kCell > (margin + kCell) * (margin + kCell)) continue;
        if (grid->occupied[size_t(grid->index(u, v))]) return false;
      }
    return true;
  };
  // Look at the instances' centres when there are any, else at points of the mesh.
  std::map<uint16_t, std::pair<Eigen::Vector3f, int>> centres;
  for (const auto& t : mesh.triangles)
    if (t.instance) {
      auto& [sum, n] = centres[t.instance];
      if (n == 0) sum = Eigen::Vector3f::Zero();
      for (uint32_t v : t.v) sum += mesh.vertices[v].position;
      n += 3;
    }
  for (const auto& [id, c] : centres) a.targets.push_back(c.first / float(c.second));
  Rng rng(seed);
  for (int i = 0; i < 24; ++i) {
    const auto& v = mesh.vertices[size_t(rng.integer(0, int(mesh.vertices.size()) - 1))].position;
    a.backdrops.push_back(v);
    if (centres.empty()) a.targets.push_back(v);
  }
  return a;
}

}  // namespace odam::synth
