// The pieces of the objective: the side losses and priors against their formulas, the box term
// against the analytic projection of a sphere, and its automatic derivatives against finite
// differences.
#include <gtest/gtest.h>

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "host/backend/box_cost.h"
#include "host/backend/prior_cost.h"
#include "host/core/sampling.h"

namespace odam::backend {
namespace {

TEST(SideLoss, HalfSquareIsTheLoss) {
  const double sigma = std::sqrt(20.0), r = 7.0;
  SideLoss g{LossKind::Gaussian, sigma};
  EXPECT_NEAR(0.5 * std::pow(g.residual(r), 2), r * r / 40, 1e-12);
  SideLoss l1{LossKind::L1, sigma, 0.25};
  EXPECT_NEAR(0.5 * std::pow(l1.residual(r), 2), 0.25 * (std::sqrt(r * r + 0.25) - 0.5), 1e-12);
  EXPECT_EQ(l1.residual(0.0), 0.0);
  SideLoss cauchy{LossKind::Robust, sigma, 1, 3};
  // In units of sigma, as the Gaussian: (c^2 / 2) log(1 + (r / (c sigma))^2) with c = 3.
  EXPECT_NEAR(0.5 * std::pow(cauchy.residual(r), 2), 0.5 * 9 * std::log(1 + r * r / (9 * 20)), 1e-12);
  EXPECT_NEAR(cauchy.residual(1e-9), 1e-9 / sigma, 1e-18);  // Gaussian near zero
  EXPECT_LT(cauchy.residual(-r), 0);
}

TEST(PriorCost, HalfSquareIsTheQuadraticForm) {
  Eigen::Matrix3d inv;
  inv << 4, 1, 0, 1, 3, 0.5, 0, 0.5, 2;
  const Eigen::Matrix3d upper = inv.llt().matrixU();
  const double axes[3] = {0.3, 0.5, 0.2};
  const Eigen::Vector3d mean(0.5, 1.2, 0.3);
  double f[3];
  PaperPriorCost{upper, mean}(axes, f);
  const Eigen::Vector3d d(0.6 - 0.5, 1.0 - 1.2, 0.4 - 0.3);
  EXPECT_NEAR(0.5 * Eigen::Vector3d(f[0], f[1], f[2]).squaredNorm(), 0.5 * d.dot(inv * d), 1e-12);
  const Eigen::Vector3d s0 = (mean / 2).cwiseSqrt();
  ReleasedPriorCost{upper, s0}(axes, f);
  const Eigen::Vector3d ds = s0 - Eigen::Vector3d(std::sqrt(0.3), std::sqrt(0.5), std::sqrt(0.2));
  EXPECT_NEAR(0.5 * Eigen::Vector3d(f[0], f[1], f[2]).squaredNorm(), 20 * ds.dot(inv * ds), 1e-12);
}

TEST(PriorCost, SizeAnchorIsLogNormalAroundTheAverage) {
  const double axes[3] = {0.3, 0.5, 0.2}, rel = 0.05;
  const Eigen::Vector3d mean(0.5, 1.2, 0.3);
  double f[3];
  SizeAnchorCost{mean, rel}(axes, f);
  double expected = 0;
  for (int i = 0; i < 3; ++i) expected += 0.5 * std::pow(std::log(2 * axes[i] / mean[i]) / rel, 2);
  EXPECT_NEAR(0.5 * Eigen::Vector3d(f[0], f[1], f[2]).squaredNorm(), expected, 1e-12);
  const double at_mean[3] = {0.25, 0.6, 0.15};
  SizeAnchorCost{mean, rel}(at_mean, f);
  EXPECT_NEAR(Eigen::Vector3d(f[0], f[1], f[2]).norm(), 0, 1e-15);
}

// A camera at the origin looking along +z (the OpenCV frame is the world frame).
ViewGeometry view_along_z(const std::array<double, 4>& box) {
  ViewGeometry v;
  v.box = box;
  v.kept = {true, true, true, true};
  return v;
}

TEST(BoxCost, SphereProjectsToItsTangentCone) {
  // A sphere of radius r at distance d on the optical axis: its outline is the circle of the
  // tangent cone, of half-width f r / sqrt(d^2 - r^2) in the image.
  const double f = 500, r = 0.5, d = 3, cx = 320, cy = 240;
  Eigen::Matrix3d k;
  k << f, 0, cx, 0, f, cy, 0, 0, 1;
  const double half = f * r / std::sqrt(d * d - r * r);
  const BoxSidesCost<1> cost(sample_surface(Eigen::Vector3d::Constant(r), {1, 1}, 4000),
                             {view_along_z({cx - half, cy - half, cx + half, cy + half})}, k,
                             SideLoss{LossKind::Gaussian, 1.0}, 0.5);
  const double center[3] = {0, 0, d}, yaw = 0.3, axes[3] = {r, r, r}, eps[2] = {1, 1};
  double res[4];
  ASSERT_TRUE(cost(center, &yaw, axes, eps, res));
  // The samples lie on the sphere, so their box is at most a fraction of a pixel inside.
  EXPECT_GT(res[0], 0);
  EXPECT_LT(res[0], 0.5);
  EXPECT_GT(res[1], 0);
  EXPECT_LT(res[1], 0.5);
  EXPECT_LT(res[2], 0);
  EXPECT_GT(res[2], -0.5);
  EXPECT_LT(res[3], 0);
  EXPECT_GT(res[3], -0.5);
}

TEST(BoxCost, PointsNearerThanTheDepthCutAreNotProjected) {
  Eigen::Matrix3d k;
  k << 500, 0, 320, 0, 500, 240, 0, 0, 1;
  // A 0.2 x 0.2 x 2 m bar along the optical axis from z = 0 to 2: only its part beyond 0.5 m
  // counts, whose nearest cross-section (+-0.1 m at 0.5 m) spans v = 240 +- 100. The points
  // nearer than the cut would reach far beyond.
  const BoxSidesCost<1> cost(sample_surface({0.1, 0.1, 1}, {0.2, 0.2}, 4000), {view_along_z({0, 0, 640, 480})}, k,
                             SideLoss{LossKind::Gaussian, 1.0}, 0.5);
  const double center[3] = {0, 0, 1}, yaw = 0, axes[3] = {0.1, 0.1, 1}, eps[2] = {0.2, 0.2};
  double res[4];
  ASSERT_TRUE(cost(center, &yaw, axes, eps, res));
  const double v_min = res[1], v_max = res[3] + 480;  // residual = pixel - detected side
  EXPECT_GE(v_min, 140 - 1e-6);
  EXPECT_LT(v_min, 150);
  EXPECT_LE(v_max, 340 + 1e-6);
  EXPECT_GT(v_max, 330);
  // Behind the cut entirely: no residual.
  const double behind[3] = {0, 0, -3};
  ASSERT_TRUE(cost(behind, &yaw, axes, eps, res));
  for (const double r : res) EXPECT_EQ(r, 0);
}

TEST(BoxCost, AutomaticDerivativesMatchFiniteDifferences) {
  Eigen::Matrix3d k;
  k << 600, 0, 320, 0, 600, 240, 0, 0, 1;
  ViewGeometry a = view_along_z({200, 150, 420, 330});
  ViewGeometry b;
  b.r_cw = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  b.t_cw = {0.3, -0.1, 0.5};
  b.box = {180, 160, 400, 350};
  b.kept = {true, false, true, true};
  const SideLoss loss{LossKind::Robust, std::sqrt(20.0), 1, 3};
  auto* functor = new BoxSidesCost<1>(sample_surface({0.4, 0.3, 0.35}, {0.5, 0.7}, 500), {a, b}, k, loss, 0.5);
  ceres::AutoDiffCostFunction<BoxSidesCost<1>, ceres::DYNAMIC, 3, 1, 3, 2> cost(functor, 8);
  double center[3] = {0.05, -0.02, 3.1}, yaw = 0.37, axes[3] = {0.41, 0.29, 0.36}, eps[2] = {0.55, 0.68};
  double* params[4] = {center, &yaw, axes, eps};
  const int sizes[4] = {3, 1, 3, 2};
  double res[8], jac_storage[4][8 * 3];
  double* jac[4] = {jac_storage[0], jac_storage[1], jac_storage[2], jac_storage[3]};
  ASSERT_TRUE(cost.Evaluate(params, res, jac));
  const double h = 1e-7;
  for (int block = 0; block < 4; ++block)
    for (int i = 0; i < sizes[block]; ++i) {
      double plus[8], minus[8];
      const double keep = params[block][i];
      params[block][i] = keep + h;
      cost.Evaluate(params, plus, nullptr);
      params[block][i] = keep - h;
      cost.Evaluate(params, minus, nullptr);
      params[block][i] = keep;
      for (int r = 0; r < 8; ++r)
        EXPECT_NEAR(jac[block][r * sizes[block] + i], (plus[r] - minus[r]) / (2 * h),
                    1e-3 * (1 + std::abs(jac[block][r * sizes[block] + i])))
            << "block " << block << " param " << i << " residual " << r;
    }
  EXPECT_EQ(res[5], 0);  // view b's y1 side is not kept
}

}  // namespace
}  // namespace odam::backend
