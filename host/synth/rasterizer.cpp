#include "host/synth/rasterizer.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace odam::synth {
namespace {

constexpr int kSubpixelBits = 12;
constexpr double kSubpixel = 1 << kSubpixelBits;
// The guard band: clipped triangles stay within this many image sizes of the image, which
// bounds the fixed-point coordinates (and so the edge functions) well inside 64 bits.
constexpr double kGuardBand = 2.0;

// A vertex of a clipped polygon: its camera-space position and its barycentric coordinates in
// the original triangle (for the attributes).
struct ClipVertex {
  Eigen::Vector3f p;
  Eigen::Vector3f b;
};

// A clipping plane n . p + d >= 0 in camera space.
struct Plane {
  Eigen::Vector3f n;
  float d;
  float distance(const Eigen::Vector3f& p) const { return n.dot(p) + d; }
};

std::array<Plane, 5> clip_planes(const Pinhole& c) {
  const double gx = kGuardBand * c.width, gy = kGuardBand * c.height;
  // u >= -gx:  fx x + (cx + gx) z >= 0, and so on for the other three sides.
  return {Plane{{0, 0, 1}, -kNearPlane}, Plane{{float(c.fx), 0, float(c.cx + gx)}, 0},
          Plane{{float(-c.fx), 0, float(c.width - 1 + gx - c.cx)}, 0}, Plane{{0, float(c.fy), float(c.cy + gy)}, 0},
          Plane{{0, float(-c.fy), float(c.height - 1 + gy - c.cy)}, 0}};
}

// Sutherland-Hodgman against one plane; `out` gets the clipped polygon (at most in.size() + 1).
int clip(const ClipVertex* in, int n, const Plane& plane, ClipVertex* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const float da = plane.distance(a.p), db = plane.distance(b.p);
    if (da >= 0) out[m++] = a;
    if ((da >= 0) != (db >= 0)) {
      const float t = da / (da - db);
      out[m++] = {a.p + t * (b.p - a.p), a.b + t * (b.b - a.b)};
    }
  }
  return m;
}

struct ScreenVertex {
  int64_t x, y;  // pixel coordinates in 1/256 pixel
  float inv_z;
  Eigen::Vector3f b;  // barycentric coordinates in the original triangle
};

// Twice the signed area of (a, b, p) in fixed point: > 0 when p is left of a->b in y-down pixels.
inline int64_t edge(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px, int64_t py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// A pixel centre exactly on an edge belongs to only one of the two triangles sharing it: the one
// in which the edge runs down (or, if horizontal, left). The bias makes "on the edge" fail.
inline int64_t tie_bias(const ScreenVertex& a, const ScreenVertex& b) {
  const int64_t dx = b.x - a.x, dy = b.y - a.y;
  return (dy > 0 || (dy == 0 && dx < 0)) ? 0 : -1;
}

// floor(a / b) and ceil(a / b) for b > 0, any sign of a.
inline int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline int64_t ceil_div(int64_t a, int64_t b) { return a >= 0 ? (a + b - 1) / b : -(-a / b); }

// Narrows [lo, hi] to the offsets t with w + t * step >= 0.
inline void narrow_span(int64_t w, int64_t step, int64_t& lo, int64_t& hi) {
  if (step > 0)
    lo = std::max(lo, ceil_div(-w, step));
  else if (step < 0)
    hi = std::min(hi, floor_div(w, -step));
  else if (w < 0)
    hi = lo - 1;
}

void draw(ScreenVertex v0, ScreenVertex v1, ScreenVertex v2, int32_t triangle, GBuffer& g) {
  int64_t area = edge(v0.x, v0.y, v1.x, v1.y, v2.x, v2.y);
  if (area == 0) return;
  if (area < 0) {  // both sides are drawn: make the winding positive
    std::swap(v1, v2);
    area = -area;
  }
  const int64_t s = int64_t(kSubpixel);
  const int64_t lo_x = std::min({v0.x, v1.x, v2.x}), hi_x = std::max({v0.x, v1.x, v2.x});
  const int64_t lo_y = std::min({v0.y, v1.y, v2.y}), hi_y = std::max({v0.y, v1.y, v2.y});
  // Pixel centres (i * s, j * s) inside the bounding box, clamped to the image.
  const int x0 = int(std::max<int64_t>(0, (lo_x + s - 1) >> kSubpixelBits));
  const int x1 = int(std::min<int64_t>(g.width - 1, hi_x >> kSubpixelBits));
  const int y0 = int(std::max<int64_t>(0, (lo_y + s - 1) >> kSubpixelBits));
  const int y1 = int(std::min<int64_t>(g.height - 1, hi_y >> kSubpixelBits));
  if (x0 > x1 || y0 > y1) return;

  const int64_t bias0 = tie_bias(v1, v2), bias1 = tie_bias(v2, v0), bias2 = tie_bias(v0, v1);
  // Edge-function steps per pixel in x and y.
  const int64_t dx0 = -(v2.y - v1.y) * s, dy0 = (v2.x - v1.x) * s;
  const int64_t dx1 = -(v0.y - v2.y) * s, dy1 = (v0.x - v2.x) * s;
  const int64_t dx2 = -(v1.y - v0.y) * s, dy2 = (v1.x - v0.x) * s;
  const int64_t px = int64_t(x0) * s, py = int64_t(y0) * s;
  int64_t row0 = edge(v1.x, v1.y, v2.x, v2.y, px, py);
  int64_t row1 = edge(v2.x, v2.y, v0.x, v0.y, px, py);
  int64_t row2 = edge(v0.x, v0.y, v1.x, v1.y, px, py);
  const double inv_area = 1.0 / double(area);
  // 1/z is affine in the image: its value at the first pixel and its steps along x and y.
  const double iz0 = v0.inv_z * inv_area, iz1 = v1.inv_z * inv_area, iz2 = v2.inv_z * inv_area;
  const double iz_dx = double(dx0) * iz0 + double(dx1) * iz1 + double(dx2) * iz2;
  const double iz_dy = double(dy0) * iz0 + double(dy1) * iz1 + double(dy2) * iz2;
  double iz_row = double(row0) * iz0 + double(row1) * iz1 + double(row2) * iz2;
  const int64_t width = x1 - x0;
  for (int y = y0; y <= y1; ++y, row0 += dy0, row1 += dy1, row2 += dy2, iz_row += iz_dy) {
    // The row's covered span, from the three edge inequalities w + t * dx + bias >= 0 in the
    // pixel offset t (exact integer arithmetic, so no per-pixel edge tests are needed).
    int64_t lo = 0, hi = width;
    narrow_span(row0 + bias0, dx0, lo, hi);
    narrow_span(row1 + bias1, dx1, lo, hi);
    narrow_span(row2 + bias2, dx2, lo, hi);
    if (lo > hi) continue;
    const size_t base = size_t(y) * size_t(g.width) + size_t(x0);
    double iz = iz_row + double(lo) * iz_dx;
    for (int64_t t = lo; t <= hi; ++t, iz += iz_dx) {
      const size_t i = base + size_t(t);
      const float inv_z = float(iz);
      if (!(inv_z > g.inv_depth[i])) continue;
      g.inv_depth[i] = inv_z;
      g.triangle[i] = triangle;
      // Perspective-correct weights: the screen-space ones divided by z, normalised.
      const double q0 = double(row0 + t * dx0) * iz0, q1 = double(row1 + t * dx1) * iz1,
                   q2 = double(row2 + t * dx2) * iz2;
      const double sum = q0 + q1 + q2;
      const Eigen::Vector3d b = (q0 * v0.b.cast<double>() + q1 * v1.b.cast<double>() + q2 * v2.b.cast<double>()) / sum;
      g.barycentric[i] = {float(b.y()), float(b.z())};
    }
  }
}

}  // namespace

void GBuffer::reset(int w, int h) {
  width = w;
  height = h;
  const size_t n = size_t(w) * size_t(h);
  inv_depth.assign(n, 0.f);
  triangle.assign(n, -1);
  barycentric.assign(n, Eigen::Vector2f::Zero());
}

void rasterize(const Mesh& mesh, const Eigen::Matrix4d& t_wc, const Pinhole& camera, GBuffer& out) {
  out.reset(camera.width, camera.height);
  const Eigen::Matrix4d t_cw = t_wc.inverse();
  const Eigen::Matrix3f r = t_cw.block<3, 3>(0, 0).cast<float>();
  const Eigen::Vector3f t = t_cw.block<3, 1>(0, 3).cast<float>();
  std::vector<Eigen::Vector3f> cam(mesh.vertices.size());
  for (size_t i = 0; i < cam.size(); ++i) cam[i] = r * mesh.vertices[i].position + t;

  const auto planes = clip_planes(camera);
  auto project = [&](const ClipVertex& c) {
    const double iz = 1.0 / double(c.p.z());
    const double u = camera.fx * double(c.p.x()) * iz + camera.cx;
    const double v = camera.fy * double(c.p.y()) * iz + camera.cy;
    return ScreenVertex{std::llround(u * kSubpixel), std::llround(v * kSubpixel), float(iz), c.b};
  };
  const Eigen::Vector3f e0(1, 0, 0), e1(0, 1, 0), e2(0, 0, 1);
  ClipVertex poly[2][8];
  for (size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
    const auto& tri = mesh.triangles[ti];
    const Eigen::Vector3f& a = cam[tri.v[0]];
    const Eigen::Vector3f& b = cam[tri.v[1]];
    const Eigen::Vector3f& c = cam[tri.v[2]];
    // Outside one plane entirely: invisible. Inside all: no clipping needed.
    bool outside = false, inside = true;
    for (const Plane& p : planes) {
      const float da = p.distance(a), db = p.distance(b), dc = p.distance(c);
      if (da < 0 && db < 0 && dc < 0) {
        outside = true;
        break;
      }
      inside = inside && da >= 0 && db >= 0 && dc >= 0;
    }
    if (outside) continue;
    poly[0][0] = {a, e0};
    poly[0][1] = {b, e1};
    poly[0][2] = {c, e2};
    int n = 3, cur = 0;
    if (!inside) {
      for (const Plane& p : planes) {
        n = clip(poly[cur], n, p, poly[1 - cur]);
        cur = 1 - cur;
        if (n < 3) break;
      }
      if (n < 3) continue;
    }
    const ScreenVertex s0 = project(poly[cur][0]);
    ScreenVertex prev = project(poly[cur][1]);
    for (int k = 2; k < n; ++k) {  // a fan over the convex clipped polygon
      const ScreenVertex next = project(poly[cur][k]);
      draw(s0, prev, next, int32_t(ti), out);
      prev = next;
    }
  }
}

}  // namespace odam::synth
