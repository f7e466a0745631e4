// Recovery of each evaluation class's object from simulated scans (reference/scenes/backend.h):
// exact boxes, noisy boxes and occluded boxes, starting 20% off in size, 0.3 m off in position
// and 30 degrees off in yaw. The true shapes are super-quadrics, rendered through their own
// implicit function, and their true boxes the 2a boxes around them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "host/backend/fit.h"
#include "host/core/classes.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

// `may_be_refused`: a fit without the prior can lose an occluded object; the guard rails then
// keep its start (host/backend/fit.h), whose IoU counts.
double fit_iou(int class_id, const Simulated& c, const FitOptions& o, bool may_be_refused = false) {
  const FitResult r = fit_object(uint32_t(class_id), c.average, c.views, camera(), &bundled_prior(), o);
  if (!may_be_refused) {
    EXPECT_TRUE(r.optimised) << name(r.rejected);
  }
  return odam::iou(r.box, c.truth);
}

std::string class_name(int c) { return std::string(kClassNames[size_t(c)]); }

class Recovery : public ::testing::TestWithParam<int> {};

TEST_P(Recovery, ExactBoxes) {
  const int cls = GetParam();
  const Simulated c = simulate_class(cls, 20 + 5 * cls, 11 + uint32_t(cls));  // 20 to 55 views
  const double iou = fit_iou(cls, c, {});
  std::printf("%-9s exact boxes, %zu views: IoU %.3f (start %.3f)\n", class_name(cls).c_str(), c.views.size(), iou,
              odam::iou(mapping::to_box(c.average), c.truth));
  EXPECT_GE(iou, 0.9);
}

TEST_P(Recovery, NoisyBoxes) {
  const int cls = GetParam();
  Simulated c = simulate_class(cls, 60 - 5 * cls, 21 + uint32_t(cls));  // 60 to 25 views: thin objects get more
  add_box_noise(c.views, 10, camera(), 31 + uint32_t(cls));
  const double iou = fit_iou(cls, c, {});
  std::printf("%-9s 10 px noise, %zu views: IoU %.3f\n", class_name(cls).c_str(), c.views.size(), iou);
  EXPECT_GE(iou, 0.75);
}

INSTANTIATE_TEST_SUITE_P(EightClasses, Recovery, ::testing::Range(0, 8),
                         [](const auto& info) { return class_name(info.param); });

// With 30% of the boxes cut by occluders, on a short pass-by scan (14 degrees of azimuth, where
// the views barely fix an object's depth), the prior keeps every class's fit sane: over the 8
// classes it raises both the mean and the worst IoU. (On classes the views do determine, it
// costs a little: it pulls towards the 20%-off average; docs/backend.md has the table.)
TEST(Recovery, PriorBeatsNoPriorUnderOcclusion) {
  FitOptions none;
  none.prior = PriorKind::None;
  double mean_prior = 0, mean_none = 0, worst_prior = 1, worst_none = 1;
  for (int cls = 0; cls < 8; ++cls) {
    Simulated c = simulate_class(cls, 30, 41 + uint32_t(cls), 0.25);
    occlude(c.views, 0.3, 51 + uint32_t(cls));
    const double with_prior = fit_iou(cls, c, {}), without = fit_iou(cls, c, none, true);
    std::printf("%-9s 30%% occluded, pass-by scan: IoU %.3f with the prior, %.3f without\n", class_name(cls).c_str(),
                with_prior, without);
    mean_prior += with_prior / 8;
    mean_none += without / 8;
    worst_prior = std::min(worst_prior, with_prior);
    worst_none = std::min(worst_none, without);
  }
  std::printf("mean IoU %.3f with the prior, %.3f without; worst %.3f and %.3f\n", mean_prior, mean_none, worst_prior,
              worst_none);
  EXPECT_GT(mean_prior, mean_none);
  EXPECT_GT(worst_prior, worst_none);
}

}  // namespace
}  // namespace odam::backend
