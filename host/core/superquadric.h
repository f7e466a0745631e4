#pragma once
// An oriented super-quadric (Barr 1981): its parameters, implicit function and parametric
// surface. The surface functions are templates so that Ceres' automatic derivatives run through
// them (host/backend/box_cost.h); everything else works in double.
//
// Object frame: x is the object's depth (the direction it faces), y its width, z up; the
// semi-axes a1, a2, a3 lie along them. e1 shapes the z profile (latitude eta), e2 the xy
// cross-section (longitude omega):
//   x = a1 f(cos eta, e1) f(cos omega, e2),  y = a2 f(cos eta, e1) f(sin omega, e2),
//   z = a3 f(sin eta, e1),                   f(c, e) = sign(c) |c|^e,
// and the implicit function is F = (|x/a1|^(2/e2) + |y/a2|^(2/e2))^(e2/e1) + |z/a3|^(2/e1),
// which is 1 on the surface.
#include <Eigen/Core>
#include <cmath>

namespace odam {

// The exponent range of the released code (0.2 is close to a box, 1 an ellipsoid).
inline constexpr double kMinEpsilon = 0.2;
inline constexpr double kMaxEpsilon = 1.6;

struct SuperQuadric {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();          // world frame, metres
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();        // angle-axis, object to world; yaw only: (0, 0, yaw)
  Eigen::Vector3d axes = Eigen::Vector3d::Constant(0.5);     // semi-axes a1, a2, a3, metres
  Eigen::Vector2d epsilon = Eigen::Vector2d::Constant(0.9);  // e1, e2

  Eigen::Matrix3d r_wo() const;
  // The world yaw of the object's x axis (its heading about world +z).
  double yaw() const;
  // A point of the object frame in the world frame.
  Eigen::Vector3d to_world(const Eigen::Vector3d& p_o) const { return r_wo() * p_o + center; }
};

// An upright super-quadric turned by `yaw` about world +z.
SuperQuadric upright(const Eigen::Vector3d& center, double yaw, const Eigen::Vector3d& axes,
                     const Eigen::Vector2d& epsilon);

// The implicit function F at a point of the object frame (1 on the surface, < 1 inside).
double implicit(const Eigen::Vector3d& axes, const Eigen::Vector2d& epsilon, const Eigen::Vector3d& p_o);

// cos or sin of a fixed surface angle, stored so that f(c, e) = sign(c) |c|^e is cheap and
// differentiable in e alone: the angles stay fixed during a solve, only the exponents move.
struct SignedLog {
  double sign = 0;     // -1, 0 or +1; 0 for |c| below 1e-12 (cos of +-pi/2 in floating point)
  double log_abs = 0;  // log |c|
  static SignedLog of(double c);
  template <typename T>
  T pow(const T& e) const {
    using std::exp;
    return sign == 0 ? T(0) : T(sign) * exp(e * log_abs);
  }
};

// One point of the parametric surface, as the angles (eta, omega) and their cos/sin.
struct SurfaceAngle {
  double eta = 0, omega = 0;
  SignedLog cos_eta, sin_eta, cos_omega, sin_omega;
  static SurfaceAngle of(double eta, double omega);
};

// The point at `a` of the surface with semi-axes axes[0..2] and exponents epsilon[0..1], in the
// object frame.
template <typename T>
Eigen::Matrix<T, 3, 1> surface_point(const SurfaceAngle& a, const T* axes, const T* epsilon) {
  const T ring = a.cos_eta.pow(epsilon[0]);
  return {axes[0] * ring * a.cos_omega.pow(epsilon[1]), axes[1] * ring * a.sin_omega.pow(epsilon[1]),
          axes[2] * a.sin_eta.pow(epsilon[0])};
}

// The same in double, for a whole super-quadric (object frame).
Eigen::Vector3d surface_point(const SuperQuadric& q, const SurfaceAngle& a);

}  // namespace odam
