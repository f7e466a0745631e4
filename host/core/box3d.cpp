#include "host/core/box3d.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace odam {
namespace {

using Point = std::array<double, 2>;
using Polygon = std::vector<Point>;

// Corners in counter-clockwise order, relative to `origin` so that far-from-zero scenes keep
// their precision.
Polygon footprint(const Box3D& b, const Point& origin) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double hx = b.size[0] / 2, hy = b.size[1] / 2;
  const double cx = b.center[0] - origin[0], cy = b.center[1] - origin[1];
  Polygon p;
  for (const auto& [x, y] : {Point{hx, hy}, Point{-hx, hy}, Point{-hx, -hy}, Point{hx, -hy}})
    p.push_back({cx + c * x - s * y, cy + s * x + c * y});
  return p;
}

// > 0 left of the directed line a->b, 0 on it.
double side(const Point& a, const Point& b, const Point& p) {
  return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
}

// Sutherland-Hodgman: keeps the part of `subject` left of every edge of the convex,
// counter-clockwise `clip`. Points on an edge count as inside, and an intersection is only
// computed between points strictly on opposite sides, so the division never is by zero.
Polygon clip(Polygon subject, const Polygon& clip) {
  for (size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Point& a = clip[e];
    const Point& b = clip[(e + 1) % clip.size()];
    Polygon out;
    Point prev = subject.back();
    double s_prev = side(a, b, prev);
    for (const Point& cur : subject) {
      const double s_cur = side(a, b, cur);
      const bool cur_in = s_cur >= 0, prev_in = s_prev >= 0;
      if (cur_in != prev_in) {
        const double t = s_prev / (s_prev - s_cur);
        out.push_back({prev[0] + t * (cur[0] - prev[0]), prev[1] + t * (cur[1] - prev[1])});
      }
      if (cur_in) out.push_back(cur);
      prev = cur;
      s_prev = s_cur;
    }
    subject = std::move(out);
  }
  return subject;
}

double area(const Polygon& p) {
  double twice = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % p.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return std::max(0.0, twice / 2);
}

}  // namespace

double volume(const Box3D& b) { return b.size[0] * b.size[1] * b.size[2]; }

double footprint_overlap(const Box3D& a, const Box3D& b) {
  const Point origin{a.center[0], a.center[1]};
  return area(clip(footprint(a, origin), footprint(b, origin)));
}

double iou(const Box3D& a, const Box3D& b) {
  const double va = volume(a), vb = volume(b);
  if (!(va > 0) || !(vb > 0) || !std::isfinite(va) || !std::isfinite(vb)) return 0;
  const double z_overlap = std::min(a.center[2] + a.size[2] / 2, b.center[2] + b.size[2] / 2) -
                           std::max(a.center[2] - a.size[2] / 2, b.center[2] - b.size[2] / 2);
  if (!(z_overlap > 0)) return 0;
  const double inter = footprint_overlap(a, b) * z_overlap;
  // Rounding can push the ratio of identical boxes a few ulp past 1.
  return std::clamp(inter / (va + vb - inter), 0.0, 1.0);
}

}  // namespace odam
