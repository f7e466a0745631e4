#include "host/synth/shading.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "host/synth/noise.h"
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
    t[size_t(i)] = uint8_t(std::lround(std::clamp(srgb_from_linear(i / 4095.0), 0.0, 1.0) * 255));
  }
  return t;
}

}  // namespace

double srgb_from_linear(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055; }

Eigen::Vector3f shade_point(const Mesh& mesh, const Lighting& lighting, const Eigen::Vector3f& eye, int32_t tri,
                            float w1, float w2) {
  const Triangle& t = mesh.triangles[size_t(tri)];
  const Vertex& a = mesh.vertices[t.v[0]];
  const Vertex& b = mesh.vertices[t.v[1]];
  const Vertex& c = mesh.vertices[t.v[2]];
  const float w0 = 1 - w1 - w2;
  const Material& m = mesh.materials[t.material];
  const Eigen::Vector3f colour = w0 * a.colour + w1 * b.colour + w2 * c.colour;
  if (m.pattern == Pattern::Unlit || m.pattern == Pattern::Emissive) return colour;
  const Eigen::Vector3f p = w0 * a.position + w1 * b.position + w2 * c.position;
  const Eigen::Vector3f tex = w0 * a.tex + w1 * b.tex + w2 * c.tex;
  Eigen::Vector3f n = (w0 * a.normal + w1 * b.normal + w2 * c.normal).normalized();
  if (n.dot(eye - p) < 0) n = -n;  // surfaces are two-sided: light the side we see
  float ambient = (0.8f + 0.2f * n.z()) * crease_factor(p);
  if (n.z() > 0.9f && p.z() < 0.02f) ambient *= contact_factor(lighting.contact, p);
  Eigen::Vector3f light = lighting.ambient * ambient;
  for (size_t k = 0; k < lighting.lights.size(); ++k) {
    const PointLight& l = lighting.lights[k];
    const Eigen::Vector3f d = l.position - p;
    const float dist2 = d.squaredNorm();
    const float lambert = std::max(0.f, n.dot(d) / std::sqrt(dist2));
    if (lambert == 0) continue;
    const float reach = k < lighting.shadows.size() ? lighting.shadows[k].light_reaching(p, n) : 1.f;
    light += l.colour * (reach * lambert / (1.f + dist2 / (l.reach * l.reach)));
  }
  return albedo(m, colour, tex).cwiseProduct(light);
}

std::vector<uint8_t> shade_srgb(const GBuffer& g, int factor, const Mesh& mesh, const Lighting& lighting,
                                const Sensor& sensor, int frame, const Eigen::Vector3f& eye) {
  static const std::array<uint8_t, 4096> table = srgb_table();
  const int w = g.width / factor, h = g.height / factor, n = factor * factor;
  const float exposure =
      sensor.exposure *
      (1 + sensor.drift * std::sin(6.2831853f * float(frame) / sensor.drift_period + sensor.drift_phase));
  const Eigen::Vector3f gain = sensor.white_balance * (exposure * 4095.f / float(n));
  const float cx = 0.5f * float(w - 1), cy = 0.5f * float(h - 1), corner2 = cx * cx + cy * cy;
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 3);
  std::vector<size_t> samples(static_cast<size_t>(n));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool uniform = true;
      for (int k = 0; k < n; ++k) {
        samples[size_t(k)] = size_t(y * factor + k / factor) * size_t(g.width) + size_t(x * factor + k % factor);
        uniform = uniform && g.triangle[samples[size_t(k)]] == g.triangle[samples[0]];
      }
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      const int32_t tri = g.triangle[samples[0]];
      if (uniform) {
        // One triangle under the whole pixel: shade once, where the samples' mean is.
        if (tri >= 0) {
          Eigen::Vector2f b = Eigen::Vector2f::Zero();
          for (size_t s : samples) b += g.barycentric[s];
          sum = float(n) * shade_point(mesh, lighting, eye, tri, b.x() / float(n), b.y() / float(n));
        }
      } else {
        // An edge: every sample, averaged (anti-aliasing).
        for (size_t s : samples)
          if (g.triangle[s] >= 0)
            sum += shade_point(mesh, lighting, eye, g.triangle[s], g.barycentric[s].x(), g.barycentric[s].y());
      }
      const float r2 = ((float(x) - cx) * (float(x) - cx) + (float(y) - cy) * (float(y) - cy)) / corner2;
      const float falloff = 1 - sensor.vignetting * r2 * r2;
      for (int ch = 0; ch < 3; ++ch) {
        const int q = int(std::clamp(sum[ch] * gain[ch] * falloff + 0.5f, 0.f, 4095.f));
        const float noise = sensor.noise * (2 * lattice_hash(x, y, frame, uint32_t(ch)) - 1);
        out[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(ch)] =
            uint8_t(std::clamp(std::lround(float(table[size_t(q)]) + noise), 0l, 255l));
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
