#include "host/synth/shading.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "host/synth/textures.h"

namespace odam::synth {
namespace {

// How much of the ambient light reaches floor point p with the footprints standing around it:
// a soft shadow under each one, fading over a few centimetres beyond its edges.
float contact_factor(const std::vector<Footprint>& contact, const Eigen::Vector3f& p) {
  float f = 1;
  for (const Footprint& c : contact) {
    const Eigen::Vector2f q = c.local(p.head<2>());
    const float dx = std::max(std::abs(q.x()) - c.half.x(), 0.f), dy = std::max(std::abs(q.y()) - c.half.y(), 0.f);
    f *= 1.f - 0.5f * std::exp(-std::sqrt(dx * dx + dy * dy) / 0.1f);  // full under it, fading outside
  }
  return f;
}

// Height above the floor (z = 0) darkens faintly near it: the crease where walls and objects meet
// the floor.
float crease_factor(const Eigen::Vector3f& p) { return 1.f - 0.25f * std::exp(-std::max(p.z(), 0.f) / 0.08f); }

std::array<uint8_t, 4096> srgb_table() {
  std::array<uint8_t, 4096> t{};
  for (int i = 0; i < 4096; ++i) {
    const double x = i / 4095.0;
    const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
    t[size_t(i)] = uint8_t(std::lround(std::clamp(s, 0.0, 1.0) * 255));
  }
  return t;
}

}  // namespace

void shade(const GBuffer& g, const Mesh& mesh, const Lighting& lighting, const Eigen::Vector3f& eye,
           LinearImage& out) {
  out.width = g.width;
  out.height = g.height;
  out.rgb.assign(g.triangle.size(), Eigen::Vector3f::Zero());
  for (size_t i = 0; i < g.triangle.size(); ++i) {
    if (g.triangle[i] < 0) continue;
    const Triangle& t = mesh.triangles[size_t(g.triangle[i])];
    const Vertex& a = mesh.vertices[t.v[0]];
    const Vertex& b = mesh.vertices[t.v[1]];
    const Vertex& c = mesh.vertices[t.v[2]];
    const float w1 = g.barycentric[i].x(), w2 = g.barycentric[i].y(), w0 = 1 - w1 - w2;
    const Material& m = mesh.materials[t.material];
    const Eigen::Vector3f colour = w0 * a.colour + w1 * b.colour + w2 * c.colour;
    if (m.pattern == Pattern::Unlit || m.pattern == Pattern::Emissive) {
      out.rgb[i] = colour;
      continue;
    }
    const Eigen::Vector3f p = w0 * a.position + w1 * b.position + w2 * c.position;
    const Eigen::Vector3f tex = w0 * a.tex + w1 * b.tex + w2 * c.tex;
    Eigen::Vector3f n = (w0 * a.normal + w1 * b.normal + w2 * c.normal).normalized();
    if (n.dot(eye - p) < 0) n = -n;  // surfaces are two-sided: light the side we see
    float ambient = (0.8f + 0.2f * n.z()) * crease_factor(p);
    if (n.z() > 0.9f && p.z() < 0.02f) ambient *= contact_factor(lighting.contact, p);
    Eigen::Vector3f light = lighting.ambient * ambient;
    for (const PointLight& l : lighting.lights) {
      const Eigen::Vector3f d = l.position - p;
      const float dist2 = d.squaredNorm();
      const float lambert = std::max(0.f, n.dot(d) / std::sqrt(dist2));
      light += l.colour * (lambert / (1.f + dist2 / (l.reach * l.reach)));
    }
    out.rgb[i] = albedo(m, colour, tex).cwiseProduct(light) * lighting.exposure;
  }
}

std::vector<uint8_t> resolve_srgb(const LinearImage& in, int factor) {
  static const std::array<uint8_t, 4096> table = srgb_table();
  const int w = in.width / factor, h = in.height / factor;
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 3);
  const float norm = 4095.f / float(factor * factor);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx) sum += in.rgb[size_t(y * factor + dy) * size_t(in.width) + size_t(x * factor + dx)];
      for (int ch = 0; ch < 3; ++ch) {
        const int q = int(std::clamp(sum[ch] * norm + 0.5f, 0.f, 4095.f));
        out[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(ch)] = table[size_t(q)];
      }
    }
  return out;
}

std::vector<uint16_t> instance_ids(const GBuffer& g, const Mesh& mesh) {
  std::vector<uint16_t> ids(g.triangle.size(), 0);
  for (size_t i = 0; i < ids.size(); ++i)
    if (g.triangle[i] >= 0) ids[i] = mesh.triangles[size_t(g.triangle[i])].instance;
  return ids;
}

}  // namespace odam::synth
