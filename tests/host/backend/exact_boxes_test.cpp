// Exact boxes of known cuboids (issue 20): one per class, 40 views each, the fit started 15 cm,
// 0.25 rad and 20 % off. The exact cuboid must recover them at mean 3D IoU >= 0.97. (The free
// super-quadric reaches 0.78 here, below the 0.85: its corners are rounded even at
// e = 0.2, docs/backend.md.) The boxes come from the reference scenes' own projection of the 8
// corners; the IoU is odam::iou, itself checked against hand-computed overlaps (box3d_test).
#include <gtest/gtest.h>

#include <cstdio>

#include "host/backend/fit.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

double mean_iou(Representation r) {
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const ClassObject& o = kClassObjects[size_t(c)];
    const Box3D truth{{0.4, -0.2, o.center_z}, o.size, 0.4};
    const auto views =
        views_of(box_points(truth), scan(vec(truth.center), 40, -0.3 + 0.5 * c, 2.6, 11 + uint32_t(c)), camera());
    FitOptions options;
    options.representation = r;
    const FitResult fit =
        fit_object(uint32_t(c), perturbed(truth, 0.2, 0.15, 0.25), views, camera(), &bundled_prior(), options);
    EXPECT_TRUE(fit.optimised) << "class " << c;
    const double iou = odam::iou(fit.box, truth);
    std::printf("%s class %d: 3D IoU %.3f\n", std::string(name(r)).c_str(), c, iou);
    sum += iou;
  }
  return sum / 8;
}

TEST(ExactBoxes, TheExactCuboidRecoversKnownCuboids) { EXPECT_GE(mean_iou(Representation::Cuboid), 0.97); }

// Guard rails: boxes of a sofa given to an object the detector measured as a 0.3 m cube. With
// no prior term and no anchor the fit would grow it to a sofa, more than twice the detections'
// average: it is refused and the object keeps its start.
TEST(GuardRails, AFitMoreThanTwiceTheAverageKeepsItsStart) {
  const ClassObject& sofa = kClassObjects[4];
  const Box3D truth{{0.4, -0.2, sofa.center_z}, sofa.size, 0.4};
  const auto views = views_of(box_points(truth), scan(vec(truth.center), 40, 0.0, 2.6, 3), camera());
  mapping::TrackEstimate cube;
  cube.t_wo = truth.center;
  cube.dims = {0.3, 0.3, 0.3};
  cube.yaw_wo = truth.yaw;
  FitOptions options;
  options.representation = Representation::Cuboid;
  options.prior = PriorKind::None;
  const FitResult fit = fit_object(4, cube, views, camera(), &bundled_prior(), options);
  EXPECT_EQ(fit.rejected, Rejection::ImplausibleSize);
  EXPECT_FALSE(fit.optimised);
  EXPECT_EQ(fit.shape.axes, Eigen::Vector3d(0.15, 0.15, 0.15));
  // The same views with the prior's class average for a start: accepted, near the truth.
  const FitResult ok = fit_object(4, perturbed(truth, 0.1, 0.1, 0.1), views, camera(), &bundled_prior(), options);
  EXPECT_EQ(ok.rejected, Rejection::None);
  EXPECT_GT(odam::iou(ok.box, truth), 0.95);
}

}  // namespace
}  // namespace odam::backend
