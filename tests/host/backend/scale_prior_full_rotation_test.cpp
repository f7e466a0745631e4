// The committed scale prior read in place, its errors, and the full-rotation option on a tilted
// object.
#include <gtest/gtest.h>

#include <cmath>

#include "host/backend/fit.h"
#include "host/backend/scale_prior.h"
#include "host/core/error.h"
#include "host/io/assets.h"
#include "reference/scenes/backend.h"
#include "tests/support/scratch_dir.h"

namespace odam::backend {
namespace {

using namespace test;
using ScalePriorFile = odam::test::ScratchDirTest;

TEST_F(ScalePriorFile, TheAssetCoversTheEightClasses) {
  const ScalePrior p = read_scale_prior(io::asset_path("scale_prior.json"));
  EXPECT_EQ(p.size(), 8u);
  const ClassPrior* chair = p.find(5);
  ASSERT_NE(chair, nullptr);
  EXPECT_DOUBLE_EQ(chair->inverse_covariance(0, 0), 116.516804);  // assets/scale_prior.json
  EXPECT_DOUBLE_EQ(chair->inverse_covariance(1, 2), -16.785521);
  EXPECT_TRUE(
      (chair->sqrt_information.transpose() * chair->sqrt_information).isApprox(chair->inverse_covariance, 1e-12));
  EXPECT_EQ(p.find(12), nullptr);
}

TEST_F(ScalePriorFile, MalformedEntriesNameTheKey) {
  const auto path = write("prior.json", R"({"format": "odam-scale-prior/1", "classes": {"chair": {"class_id": 5,
      "inverse_covariance": [[1, 0, 0], [0, -1, 0], [0, 0, 1]]}}})");
  try {
    read_scale_prior(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": classes.chair.inverse_covariance: expected a symmetric positive definite 3x3 matrix");
  }
  const auto other = write("other.json", R"({"format": "odam-scale-prior/2", "classes": {}})");
  EXPECT_THROW(read_scale_prior(other), Error);
}

TEST(FullRotation, RecoversATilt) {
  // A 0.6 x 0.4 x 0.5 super-quadric tilted by 12 degrees about world x (a wedge-propped box), seen
  // in 50 exact boxes; the fit starts upright.
  const Eigen::Matrix3d r_wo =
      Eigen::AngleAxisd(12 * kPi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix() * yaw_rotation(0.3);
  const Eigen::Vector3d center(0.2, 0.1, 0.4), axes(0.3, 0.2, 0.25);
  const auto views =
      views_of(implicit_surface_points(center, r_wo, axes, 0.3, 0.3), scan(center, 50, 0, 2.6, 91), camera());
  const mapping::TrackEstimate average{{0.25, 0.05, 0.45}, {0.66, 0.36, 0.55}, 0.2};
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));
  FitOptions o;
  o.full_rotation = true;
  const FitResult r = fit_object(6, average, views, camera(), &prior, o);
  ASSERT_TRUE(r.optimised);
  const double error = Eigen::AngleAxisd(r.shape.r_wo().transpose() * r_wo).angle();
  // The shape is symmetric under turns by pi about its axes: compare with the nearest of those.
  double best = error;
  for (int a = 0; a < 3; ++a)
    best = std::min(
        best, Eigen::AngleAxisd(r.shape.r_wo().transpose() * r_wo * Eigen::AngleAxisd(kPi, Eigen::Vector3d::Unit(a)))
                  .angle());
  EXPECT_LT(best, 2 * kPi / 180);
  EXPECT_NEAR(r.shape.axes.x(), 0.3, 0.02);
  FitOptions upright_only;
  const FitResult u = fit_object(6, average, views, camera(), &prior, upright_only);
  const double upright_error = Eigen::AngleAxisd(u.shape.r_wo().transpose() * r_wo).angle();
  EXPECT_GT(upright_error, 10 * kPi / 180);  // yaw alone cannot tilt
}

}  // namespace
}  // namespace odam::backend
