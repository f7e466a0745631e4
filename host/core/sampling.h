#pragma once
// Equal-distance sampling of a super-quadric's surface, after Pilu & Fisher (BMVC 1995): the
// parametric angles are chosen so that neighbouring surface points are about the same distance
// apart, instead of crowding at the edges and poles as a uniform angle grid does when e is small.
//
// The surface is laid out in rings of constant latitude eta. Rings are spaced at equal arc length
// along the z profile; each ring holds a number of points in proportion to its circumference, at
// equal arc length along the ring's superellipse, every other ring shifted by half a step. The
// angles depend on the shape they were sampled for and stay fixed while a solve moves the shape.
#include <Eigen/Core>
#include <vector>

#include "host/core/superquadric.h"

namespace odam {

// The superellipse arc (a f(cos t, e), b f(sin t, e)), t in [t0, t1], tabulated by arc length
// (adaptively, so that no tabulated chord is longer than 1e-3 max(a, b)).
class SuperellipseArc {
 public:
  SuperellipseArc(double a, double b, double e, double t0, double t1);
  double length() const { return s_.back(); }
  // The angle t at arc length s from t0 (s is clamped to [0, length()]).
  double angle_at(double s) const;

 private:
  std::vector<double> t_, s_;
};

// Exactly `count` (>= 4) surface angles at nearly equal spacing for the given shape.
std::vector<SurfaceAngle> sample_surface(const Eigen::Vector3d& axes, const Eigen::Vector2d& epsilon, int count);

// A latitude-longitude grid at equal distances: `rings` + 1 latitudes from the south pole to the
// north pole along the z profile, and `segments` longitudes from -pi along the xy section.
struct SurfaceGrid {
  std::vector<double> etas, omegas;
};
SurfaceGrid equal_distance_grid(const Eigen::Vector3d& axes, const Eigen::Vector2d& epsilon, int rings, int segments);

}  // namespace odam
