// Equal-distance surface sampling: the points lie on the surface (checked with the implicit
// function written out here) and are evenly spread, unlike a uniform angle grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "host/core/sampling.h"

namespace odam::backend {
namespace {

// F(p) = (|x/a1|^(2/e2) + |y/a2|^(2/e2))^(e2/e1) + |z/a3|^(2/e1), Barr's implicit function.
double barr(const Eigen::Vector3d& a, double e1, double e2, const Eigen::Vector3d& p) {
  return std::pow(std::pow(std::abs(p.x() / a.x()), 2 / e2) + std::pow(std::abs(p.y() / a.y()), 2 / e2), e2 / e1) +
         std::pow(std::abs(p.z() / a.z()), 2 / e1);
}

// max / min over the points of the distance to the nearest other point.
double spacing_ratio(const std::vector<Eigen::Vector3d>& p) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < p.size(); ++j)
      if (j != i) nearest = std::min(nearest, (p[i] - p[j]).squaredNorm());
    lo = std::min(lo, nearest);
    hi = std::max(hi, nearest);
  }
  return std::sqrt(hi / lo);
}

std::vector<Eigen::Vector3d> points(const std::vector<SurfaceAngle>& angles, const Eigen::Vector3d& a, double e1,
                                    double e2) {
  const Eigen::Vector2d e(e1, e2);
  std::vector<Eigen::Vector3d> p;
  for (const SurfaceAngle& s : angles) p.push_back(surface_point<double>(s, a.data(), e.data()));
  return p;
}

TEST(Sampling, PointsLieOnTheSurfaceAndAreEvenlySpread) {
  const Eigen::Vector3d a(0.5, 0.3, 0.4);
  double worst = 0;
  for (const double e1 : {0.2, 0.5, 0.9, 1.3, 1.6})
    for (const double e2 : {0.2, 0.5, 0.9, 1.3, 1.6}) {
      const std::vector<SurfaceAngle> angles = sample_surface(a, {e1, e2}, 1000);
      ASSERT_EQ(angles.size(), 1000u);
      const std::vector<Eigen::Vector3d> p = points(angles, a, e1, e2);
      for (const Eigen::Vector3d& q : p) ASSERT_LT(std::abs(barr(a, e1, e2, q) - 1), 1e-4) << e1 << " " << e2;
      const double ratio = spacing_ratio(p);
      worst = std::max(worst, ratio);
      EXPECT_LT(ratio, 2.5) << "e1 " << e1 << " e2 " << e2;
    }
  // The uniform angle grid the equal-distance sampling replaces crowds points at the poles
  // and edges: its ratio is orders of magnitude larger.
  std::vector<SurfaceAngle> grid;
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 40; ++j)
      grid.push_back(
          SurfaceAngle::of(-std::numbers::pi / 2 + std::numbers::pi * (i + 0.5) / 25, 2 * std::numbers::pi * j / 40));
  const double grid_ratio = spacing_ratio(points(grid, a, 0.2, 0.2));
  std::printf("nearest-neighbour spacing ratio: at most %.2f equal-distance, %.0f on a uniform angle grid\n", worst,
              grid_ratio);
  EXPECT_GT(grid_ratio, 10 * worst);
}

TEST(Sampling, ArcLengthOfACircle) {
  // e = 1 and a = b: a circle, whose arc length from angle 0 is r t.
  const SuperellipseArc arc(2.0, 2.0, 1.0, 0, std::numbers::pi);
  EXPECT_NEAR(arc.length(), 2 * std::numbers::pi, 1e-5);
  for (const double t : {0.1, 1.0, 2.5}) EXPECT_NEAR(arc.angle_at(2 * t), t, 1e-6);
}

TEST(Sampling, RejectsBadShapes) {
  EXPECT_THROW(sample_surface({0.5, 0, 0.4}, {1, 1}, 100), std::invalid_argument);
  EXPECT_THROW(sample_surface({0.5, 0.3, 0.4}, {std::nan(""), 1}, 100), std::invalid_argument);
  EXPECT_THROW(sample_surface({0.5, 0.3, 0.4}, {1, 1}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace odam::backend
