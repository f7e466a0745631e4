#include "host/core/superquadric.h"

#include <Eigen/Geometry>

namespace odam {

Eigen::Matrix3d SuperQuadric::r_wo() const {
  const double angle = rotation.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
}

double SuperQuadric::yaw() const {
  const Eigen::Vector3d x = r_wo().col(0);
  return std::atan2(x.y(), x.x());
}

SuperQuadric upright(const Eigen::Vector3d& center, double yaw, const Eigen::Vector3d& axes,
                     const Eigen::Vector2d& epsilon) {
  SuperQuadric q;
  q.center = center;
  q.rotation = {0, 0, yaw};
  q.axes = axes;
  q.epsilon = epsilon;
  return q;
}

double implicit(const Eigen::Vector3d& axes, const Eigen::Vector2d& epsilon, const Eigen::Vector3d& p_o) {
  const double e1 = epsilon[0], e2 = epsilon[1];
  const double xy = std::pow(std::abs(p_o.x() / axes[0]), 2 / e2) + std::pow(std::abs(p_o.y() / axes[1]), 2 / e2);
  return std::pow(xy, e2 / e1) + std::pow(std::abs(p_o.z() / axes[2]), 2 / e1);
}

SignedLog SignedLog::of(double c) {
  SignedLog s;
  if (std::abs(c) < 1e-12) return s;
  s.sign = c > 0 ? 1 : -1;
  s.log_abs = std::log(std::abs(c));
  return s;
}

SurfaceAngle SurfaceAngle::of(double eta, double omega) {
  SurfaceAngle a;
  a.eta = eta;
  a.omega = omega;
  a.cos_eta = SignedLog::of(std::cos(eta));
  a.sin_eta = SignedLog::of(std::sin(eta));
  a.cos_omega = SignedLog::of(std::cos(omega));
  a.sin_omega = SignedLog::of(std::sin(omega));
  return a;
}

Eigen::Vector3d surface_point(const SuperQuadric& q, const SurfaceAngle& a) {
  return surface_point<double>(a, q.axes.data(), q.epsilon.data());
}

}  // namespace odam
