// The detections anchor (FitOptions::anchor): the fit keeps the detector average's yaw, keeps the
// sizes near the average's, and lets the boxes move the centre. Scenes of reference/scenes/backend.h,
// exact boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "host/backend/fit.h"
#include "host/core/classes.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

FitOptions anchored(double size_rel = 0.05) {
  FitOptions o;
  o.anchor = Anchor::Detections;
  o.anchor_size_rel = size_rel;
  return o;
}

// The average has the true size and yaw but sits 0.3 m off: the boxes bring the centre back.
TEST(Anchor, BoxesMoveTheCentreWhileTheYawStaysTheAverages) {
  for (int cls = 0; cls < 8; ++cls) {
    Simulated c = simulate_class(cls, 40, 61 + uint32_t(cls));
    c.average = perturbed(c.truth, 0, 0.3, 0);
    const FitResult r = fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), anchored());
    ASSERT_TRUE(r.optimised);
    const double miss = (r.shape.center - vec(c.truth.center)).norm();
    const double iou = odam::iou(r.box, c.truth);
    std::printf("%-9s anchored, centre 0.3 m off: centre error %.3f m, IoU %.3f\n",
                std::string(kClassNames[size_t(cls)]).c_str(), miss, iou);
    EXPECT_EQ(r.shape.yaw(), std::remainder(c.average.yaw_wo, 2 * kPi));
    EXPECT_LT(miss, 0.05);
    EXPECT_GE(iou, 0.85);
  }
}

// Whatever yaw the fit starts from (here the online fit's, 30 degrees off), the anchor holds the
// average's.
TEST(Anchor, HoldsTheAverageYawNotTheStartYaw) {
  Simulated c = simulate_class(5, 30, 71);
  c.average = perturbed(c.truth, 0, 0.1, 0);
  SuperQuadric start = initial_shape(c.average, Representation::SuperQuadric);
  start.rotation = {0, 0, c.average.yaw_wo + kPi / 6};
  const FitResult r = fit_object(5, c.average, c.views, camera(), &bundled_prior(), anchored(), &start);
  EXPECT_EQ(r.shape.yaw(), std::remainder(c.average.yaw_wo, 2 * kPi));
}

// The size term's sigma decides how far the boxes may pull the sizes away from the average (20%
// off here): a tight anchor keeps the average's sizes, and the looser it is, the closer exact
// boxes bring each size to the truth.
TEST(Anchor, SizeSigmaSetsHowFarTheBoxesPullTheSize) {
  Simulated c = simulate_class(5, 40, 81);
  c.average = perturbed(c.truth, 0.2, 0, 0);
  double previous_error = 1e9;
  for (const double rel : {1e-3, 1e-2, 0.05}) {
    const FitResult r = fit_object(5, c.average, c.views, camera(), &bundled_prior(), anchored(rel));
    double error = 0;  // sum over the axes of |log(size / true size)|
    for (size_t a = 0; a < 3; ++a) {
      const double size = 2 * r.shape.axes[Eigen::Index(a)];
      error += std::abs(std::log(size / c.truth.size[a]));
      if (rel == 1e-3) {
        EXPECT_NEAR(size / c.average.dims[a], 1, 0.01);
      }
    }
    std::printf("anchor sigma %.3f: sum |log size error| %.3f\n", rel, error);
    EXPECT_LT(error, previous_error);
    previous_error = error;
  }
  EXPECT_LT(previous_error, 0.1);  // the default anchor: within a few % per axis (the average is 20% off)
}

}  // namespace
}  // namespace odam::backend
