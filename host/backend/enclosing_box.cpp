#include "host/backend/enclosing_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "host/backend/mesh.h"
#include "host/core/sampling.h"

namespace odam::backend {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

struct Rectangle {
  double yaw = 0, area = std::numeric_limits<double>::infinity();
  Eigen::Vector2d center = Eigen::Vector2d::Zero(), size = Eigen::Vector2d::Zero();
};

// The rectangle of the points with sides along (cos yaw, sin yaw) and its normal.
Rectangle rectangle_at(std::span<const Eigen::Vector2d> points, double yaw) {
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q(p.dot(u), p.dot(v));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  Rectangle r;
  r.yaw = yaw;
  r.size = hi - lo;
  r.area = r.size.x() * r.size.y();
  const Eigen::Vector2d mid = (lo + hi) / 2;
  r.center = mid.x() * u + mid.y() * v;
  return r;
}

// The smallest of the rectangles with a side along one of the hull's edges. Rotating calipers:
// as the edge turns, the points extreme along it and along its normal only move forward, so
// this is O(n), not O(n^2) (an upright super-quadric's footprint is 4096 hull points, which
// took 25 ms an object). The sides are rectangle_at's, from the same extreme points.
Rectangle smallest_edge_rectangle(std::span<const Eigen::Vector2d> hull) {
  const size_t n = hull.size();
  Rectangle best;
  const auto next = [n](size_t k) { return (k + 1) % n; };
  std::array<size_t, 4> extreme{};  // the farthest along +u, +v, -u, -v
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d edge = hull[next(i)] - hull[i];
    const double yaw = std::atan2(edge.y(), edge.x());
    const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
    const std::array<Eigen::Vector2d, 4> axes = {u, v, -u, -v};
    for (size_t k = 0; k < 4; ++k) {
      size_t& e = extreme[k];
      if (i == 0) {
        for (size_t j = 1; j < n; ++j)
          if (hull[j].dot(axes[k]) > hull[e].dot(axes[k])) e = j;
      } else {
        for (size_t steps = 0; steps < n && hull[next(e)].dot(axes[k]) >= hull[e].dot(axes[k]); ++steps) e = next(e);
      }
    }
    const std::array<Eigen::Vector2d, 4> extremes = {hull[extreme[0]], hull[extreme[1]], hull[extreme[2]],
                                                     hull[extreme[3]]};
    const Rectangle r = rectangle_at(extremes, yaw);
    if (r.area < best.area) best = r;
  }
  return best;
}

// Rectangles within 1% of the hint's area count as ties, which the hint wins: the footprint of
// a round object has nearly the same area at every turn, and its own axes are the meaningful one.
constexpr double kTie = 0.01;

}  // namespace

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (const Eigen::Vector2d& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

Box3D enclosing_box(std::span<const Eigen::Vector3d> points, double yaw_hint) {
  std::vector<Eigen::Vector2d> xy;
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (const Eigen::Vector3d& p : points) {
    xy.emplace_back(p.x(), p.y());
    z_lo = std::min(z_lo, p.z());
    z_hi = std::max(z_hi, p.z());
  }
  const std::vector<Eigen::Vector2d> hull = convex_hull(std::move(xy));
  Rectangle best = smallest_edge_rectangle(hull);
  if (const Rectangle hinted = rectangle_at(hull, yaw_hint); !(hinted.area > best.area * (1 + kTie))) best = hinted;
  // The rectangle turned by k * 90 degrees is the same one with its sides swapped: take the
  // turn nearest the hint.
  const double quarter = std::numbers::pi / 2;
  const double turns = std::round(std::remainder(yaw_hint - best.yaw, 2 * std::numbers::pi) / quarter);
  const bool swapped = std::abs(std::fmod(turns, 2.0)) == 1;
  Box3D b;
  b.center = {best.center.x(), best.center.y(), (z_lo + z_hi) / 2};
  b.size = {swapped ? best.size.y() : best.size.x(), swapped ? best.size.x() : best.size.y(), z_hi - z_lo};
  b.yaw = std::remainder(best.yaw + turns * quarter, 2 * std::numbers::pi);
  return b;
}

Box3D enclosing_box(const SuperQuadric& q) {
  std::vector<Eigen::Vector3d> points;
  if (std::abs(q.rotation.x()) < 1e-12 && std::abs(q.rotation.y()) < 1e-12) {
    // Upright: every latitude's section is the equator's shrunk by |f(cos eta, e1)| <= 1, so the
    // footprint is the equator's, sampled densely; the z range is +-a3.
    for (const double omega : equal_distance_grid(q.axes, q.epsilon, 2, 4096).omegas)
      points.push_back(q.to_world(surface_point(q, SurfaceAngle::of(0, omega))));
  } else {
    points = mesh(q, 64, 256).vertices;
  }
  for (int a = 0; a < 3; ++a)
    for (const double s : {-1.0, 1.0}) {
      Eigen::Vector3d tip = Eigen::Vector3d::Zero();
      tip[a] = s * q.axes[a];
      points.push_back(q.to_world(tip));
    }
  return enclosing_box(points, q.yaw());
}

}  // namespace odam::backend
