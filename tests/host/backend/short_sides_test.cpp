// Short sides (FitOptions::short_weight, backend/side_loss.h): a detected side that lies inside
// the object's projection costs less than one that overshoots it. The residual against its
// definition, and fits of objects that one occluder in front cuts at the bottom in most views
// (reference/scenes/backend.h: exact boxes, the truth known by construction).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "host/backend/fit.h"
#include "host/backend/side_loss.h"
#include "host/core/classes.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

TEST(ShortSides, ASideInsideTheProjectionCostsTheWeightTimesTheLoss) {
  SideLoss loss;
  loss.kind = LossKind::Gaussian;
  loss.sigma = 2;
  loss.short_weight = 0.25;
  // r = projected - detected. x1 and y1 fall short when the detection starts later (r < 0),
  // x2 and y2 when it ends earlier (r > 0). The loss 0.5 f^2 of a short side is 0.25 (r/2)^2 / 2.
  for (int s = 0; s < 4; ++s) {
    const double inside = s < 2 ? -3 : 3, outside = -inside;
    EXPECT_DOUBLE_EQ(0.5 * std::pow(loss.side_residual(inside, s), 2), 0.25 * 0.5 * std::pow(3.0 / 2, 2)) << s;
    EXPECT_DOUBLE_EQ(0.5 * std::pow(loss.side_residual(outside, s), 2), 0.5 * std::pow(3.0 / 2, 2)) << s;
  }
  loss.short_weight = 1;
  for (int s = 0; s < 4; ++s) EXPECT_DOUBLE_EQ(loss.side_residual(-3.0, s), loss.residual(-3.0));
}

TEST(ShortSides, AnOccluderInFrontNoLongerShrinksTheObject) {
  double symmetric = 0, weighted = 0;
  for (int cls = 0; cls < 8; ++cls) {
    Simulated c = simulate_class(cls, 40, 500 + uint32_t(cls));
    occlude_bottom(c.views, 0.8, 600 + uint32_t(cls));
    FitOptions o;
    const double before =
        odam::iou(fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box, c.truth);
    o.short_weight = 0.1;
    const double after =
        odam::iou(fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box, c.truth);
    std::printf("%-9s bottom cut in 80%% of the views: IoU %.3f symmetric, %.3f with short sides at 0.1\n",
                std::string(kClassNames[size_t(cls)]).c_str(), before, after);
    symmetric += before / 8;
    weighted += after / 8;
  }
  EXPECT_LT(symmetric, 0.7);  // the scene is hard for the symmetric loss
  EXPECT_GT(weighted, 0.9);
}

TEST(ShortSides, ExactUncutBoxesCostLittle) {
  // Nothing is short on exact boxes at the truth, but the fit starts 20% off and sees short sides
  // on the way, which then pull less: it ends a little short of the symmetric fit (the price,
  // docs/backend.md "Short sides").
  double symmetric = 0, weighted = 0;
  for (int cls = 0; cls < 8; ++cls) {
    const Simulated c = simulate_class(cls, 40, 700 + uint32_t(cls));
    FitOptions o;
    symmetric +=
        odam::iou(fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box, c.truth) / 8;
    o.short_weight = 0.1;
    weighted +=
        odam::iou(fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box, c.truth) / 8;
  }
  std::printf("exact boxes: mean IoU %.3f symmetric, %.3f with short sides at 0.1\n", symmetric, weighted);
  EXPECT_GT(symmetric, 0.98);
  EXPECT_GT(weighted, symmetric - 0.04);
}

}  // namespace
}  // namespace odam::backend
