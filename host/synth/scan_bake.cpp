#include "host/synth/scan_bake.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "host/core/error.h"
#include "host/synth/random.h"
#include "host/synth/shading.h"

namespace odam::synth {
namespace {

struct Hole {
  Eigen::Vector3f centre;
  float radius2;
};

// The points a scan keeps: clusters of samples on a grid, each the mean of its samples with the
// instance most of them have.
class Clusters {
 public:
  explicit Clusters(float cell) : cell_(cell) {}

  uint32_t add(const Eigen::Vector3f& p, const Eigen::Vector3f& colour, uint16_t instance) {
    const auto [it, inserted] = index_.try_emplace(key(p), uint32_t(points_.size()));
    if (inserted) {
      if (points_.size() >= (1u << 21)) throw Error("scan bake: more than 2^21 scan points; raise the cell size");
      points_.emplace_back();
    }
    Point& c = points_[it->second];
    c.position += p.cast<double>();
    c.colour += colour.cast<double>();
    ++c.samples;
    auto vote = std::find_if(c.votes.begin(), c.votes.end(), [&](const auto& v) { return v.first == instance; });
    if (vote == c.votes.end())
      c.votes.emplace_back(instance, 1);
    else
      ++vote->second;
    return it->second;
  }

  // The scan's vertices, jittered by `jitter` metres (standard deviation) per axis.
  io::PlyMesh vertices(float jitter, Rng& rng) const {
    io::PlyMesh out;
    for (const Point& c : points_) {
      Eigen::Vector3d p = c.position / double(c.samples);
      for (int a = 0; a < 3; ++a) p[a] += rng.normal(0, jitter);
      out.positions.push_back(p);
      Eigen::Vector3f srgb;
      for (int ch = 0; ch < 3; ++ch) srgb[ch] = to_srgb8(c.colour[ch] / double(c.samples));
      out.colours.push_back(srgb);
      const auto best = std::max_element(c.votes.begin(), c.votes.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
      out.labels.push_back(best->first);
    }
    return out;
  }

 private:
  struct Point {
    Eigen::Vector3d position = Eigen::Vector3d::Zero(), colour = Eigen::Vector3d::Zero();
    uint32_t samples = 0;
    std::vector<std::pair<uint16_t, uint32_t>> votes;  // instance, samples
  };

  // 21 bits per axis around the origin: +-36 km at 3.5 cm.
  uint64_t key(const Eigen::Vector3f& p) const {
    uint64_t k = 0;
    for (int a = 0; a < 3; ++a)
      k = (k << 21) | (uint64_t(int64_t(std::floor(p[a] / cell_)) + (1 << 20)) & ((1u << 21) - 1));
    return k;
  }

  // Linear light to sRGB in [0, 1], rounded to 8 bits as a PLY's uchar colours are.
  static float to_srgb8(double linear) {
    return float(std::round(srgb_from_linear(std::clamp(linear, 0.0, 1.0)) * 255) / 255);
  }

  float cell_;
  std::unordered_map<uint64_t, uint32_t> index_;
  std::vector<Point> points_;
};

Eigen::Vector3f corner(const Mesh& m, const Triangle& t, int k) { return m.vertices[t.v[size_t(k)]].position; }

float area(const Mesh& m, const Triangle& t) {
  return 0.5f * (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0)).norm();
}

Eigen::Vector3f mean_normal(const Mesh& m, const Triangle& t) {
  return (m.vertices[t.v[0]].normal + m.vertices[t.v[1]].normal + m.vertices[t.v[2]].normal).normalized();
}

// Holes at points drawn uniformly over the kept surfaces.
std::vector<Hole> draw_holes(const Mesh& mesh, const std::vector<uint32_t>& kept, const ScanStyle& style, Rng& rng) {
  std::vector<double> cumulative;
  double total = 0;
  for (uint32_t t : kept) cumulative.push_back(total += area(mesh, mesh.triangles[t]));
  std::vector<Hole> holes;
  if (total <= 0) return holes;
  const int count = int(std::lround(style.holes_per_m2 * total));
  for (int h = 0; h < count; ++h) {
    const double at = rng.uniform(0, total);
    const size_t i = size_t(std::upper_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin());
    const Triangle& t = mesh.triangles[kept[std::min(i, kept.size() - 1)]];
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3f p = corner(mesh, t, 0) + float(u) * (corner(mesh, t, 1) - corner(mesh, t, 0)) +
                              float(v) * (corner(mesh, t, 2) - corner(mesh, t, 0));
    const float r = float(rng.uniform(style.hole_radius_min, style.hole_radius_max));
    holes.push_back({p, r * r});
  }
  return holes;
}

bool in_hole(const std::vector<Hole>& holes, const Eigen::Vector3f& p) {
  return std::any_of(holes.begin(), holes.end(),
                     [&](const Hole& h) { return (p - h.centre).squaredNorm() < h.radius2; });
}

}  // namespace

io::PlyMesh bake_scan(const Scene& scene, const ScanStyle& style, uint64_t seed) {
  if (!(style.sample_spacing > 0) || !(style.cell > 0) || !(style.jitter >= 0))
    throw Error("scan bake: the sample spacing and cell must be positive and the jitter not negative");
  const Mesh& mesh = scene.mesh;
  Rng rng(seed);
  std::vector<uint32_t> kept;  // triangles a scan sees: not facing down
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    if (mean_normal(mesh, mesh.triangles[t]).z() >= style.facing_down) kept.push_back(t);
  const std::vector<Hole> holes = draw_holes(mesh, kept, style, rng);

  Clusters clusters(style.cell);
  std::vector<std::array<uint32_t, 3>> triangles;
  std::unordered_set<uint64_t> seen;  // each scan triangle once, whatever its winding started at
  std::vector<int64_t> grid;          // the cluster of each sample of one triangle, -1 in a hole
  for (uint32_t ti : kept) {
    const Triangle& t = mesh.triangles[ti];
    const Vertex &a = mesh.vertices[t.v[0]], &b = mesh.vertices[t.v[1]], &c = mesh.vertices[t.v[2]];
    const float longest = std::max(
        {(b.position - a.position).norm(), (c.position - b.position).norm(), (a.position - c.position).norm()});
    const int n = std::max(1, int(std::ceil(longest / style.sample_spacing)));
    auto at = [n](int i, int j) { return size_t(i) * size_t(n + 1) + size_t(j); };
    grid.assign(size_t(n + 1) * size_t(n + 1), -1);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const float w1 = float(i) / float(n), w2 = float(j) / float(n), w0 = 1 - w1 - w2;
        const Eigen::Vector3f p = w0 * a.position + w1 * b.position + w2 * c.position;
        if (in_hole(holes, p)) continue;
        const Eigen::Vector3f normal = (w0 * a.normal + w1 * b.normal + w2 * c.normal).normalized();
        // Lit from the side its normal faces: outwards on furniture, into the room on the shell.
        const Eigen::Vector3f colour = shade_point(mesh, scene.lighting, p + normal, int32_t(ti), w1, w2);
        grid[at(i, j)] = clusters.add(p, colour, t.instance);
      }
    auto emit = [&](size_t x, size_t y, size_t z) {
      const int64_t p = grid[x], q = grid[y], r = grid[z];
      if (p < 0 || q < 0 || r < 0 || p == q || q == r || p == r) return;
      // The same three points, rotated so the smallest comes first, keep their winding.
      std::array<uint32_t, 3> tri{uint32_t(p), uint32_t(q), uint32_t(r)};
      std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
      if (seen.insert((uint64_t(tri[0]) << 42) | (uint64_t(tri[1]) << 21) | tri[2]).second) triangles.push_back(tri);
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        emit(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n) emit(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  io::PlyMesh out = clusters.vertices(style.jitter, rng);
  out.triangles = std::move(triangles);
  return out;
}

}  // namespace odam::synth
