#include "host/synth/footprint.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace odam::synth {
namespace {

Eigen::Vector2f axis(float yaw) { return {std::cos(yaw), std::sin(yaw)}; }

// Half the extent of f's projection on the unit direction d.
float radius_along(const Footprint& f, const Eigen::Vector2f& d) {
  const Eigen::Vector2f ax = axis(f.yaw), ay(-ax.y(), ax.x());
  return f.half.x() * std::abs(ax.dot(d)) + f.half.y() * std::abs(ay.dot(d));
}

}  // namespace

Eigen::Vector2f Footprint::local(const Eigen::Vector2f& p) const {
  const Eigen::Vector2f d = p - centre, ax = axis(yaw);
  return {ax.dot(d), -ax.y() * d.x() + ax.x() * d.y()};
}

Eigen::Vector2f Footprint::world(const Eigen::Vector2f& q) const {
  const Eigen::Vector2f ax = axis(yaw), ay(-ax.y(), ax.x());
  return centre + q.x() * ax + q.y() * ay;
}

bool Footprint::near(const Eigen::Vector2f& p, float margin) const {
  const Eigen::Vector2f q = local(p);
  const float dx = std::max(std::abs(q.x()) - half.x(), 0.f), dy = std::max(std::abs(q.y()) - half.y(), 0.f);
  return dx * dx + dy * dy < margin * margin || (dx == 0 && dy == 0);
}

bool overlaps(const Footprint& a, const Footprint& b, float margin) {
  const Eigen::Vector2f d = b.centre - a.centre;
  const std::array<Eigen::Vector2f, 4> axes{axis(a.yaw), axis(a.yaw + 1.5707963f), axis(b.yaw),
                                            axis(b.yaw + 1.5707963f)};
  for (const auto& n : axes)
    if (std::abs(d.dot(n)) > radius_along(a, n) + radius_along(b, n) + 2 * margin) return false;
  return true;
}

bool inside(const Footprint& f, const Eigen::Vector2f& lo, const Eigen::Vector2f& hi) {
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2f c = f.world({(i & 1 ? 1.f : -1.f) * f.half.x(), (i & 2 ? 1.f : -1.f) * f.half.y()});
    if (c.x() < lo.x() || c.y() < lo.y() || c.x() > hi.x() || c.y() > hi.y()) return false;
  }
  return true;
}

}  // namespace odam::synth
