// The schedule while the sequence runs: a track is refitted after every 50 observations, and the
// association step then projects the fitted super-quadric instead of the detector mean.
#include <gtest/gtest.h>

#include <cstdio>

#include "host/backend/online.h"
#include "host/backend/scale_prior.h"
#include "host/io/assets.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

TEST(OnlineFitter, RefitsEveryFiftyObservationsAndImprovesTheEstimate) {
  const Simulated chair = simulate_class(5, 120, 61);
  const mapping::MapTrack source = track_of(chair.views, chair.average, 5, 0, 62);
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));
  mapping::TrackStore store;
  OnlineFitter online(store, camera(), &prior);
  std::vector<size_t> refit_frames;
  for (size_t f = 0; f < source.observations.size(); ++f) {
    if (f == 0)
      store.start(source.observations[0]);
    else
      store.attach(0, source.observations[f]);
    if (!online.after_frame(uint32_t(f), chair.views[f].t_wc).empty()) refit_frames.push_back(f);
    if (f + 1 < 50) {  // before the first refit: the detector mean, epsilon 0.9
      EXPECT_EQ(online.fitted(0), nullptr);
      EXPECT_EQ(online.estimate(0).epsilon[0], 0.9);
      EXPECT_NEAR(online.estimate(0).t_wo[0], mapping::estimate(store.tracks()[0]).t_wo[0], 1e-12);
    }
  }
  EXPECT_EQ(refit_frames, (std::vector<size_t>{49, 99}));  // at 50 and 100 observations
  ASSERT_NE(online.fitted(0), nullptr);

  const double mean_iou = odam::iou(mapping::to_box(mapping::estimate(store.tracks()[0])), chair.truth);
  const mapping::TrackEstimate fitted = online.estimate(0);
  const double fitted_iou = odam::iou(online.fitted(0)->box, chair.truth);
  std::printf("online estimate after 100 observations: IoU %.3f (detector mean %.3f)\n", fitted_iou, mean_iou);
  EXPECT_GT(fitted_iou, 0.8);
  EXPECT_GT(fitted_iou, mean_iou + 0.3);
  EXPECT_NE(fitted.epsilon[0], 0.9);

  // The association sees the fitted shape: its projection is close to the (exact) detected box.
  const View& last = chair.views.back();
  const std::array<double, 4> from_fit = mapping::project_estimate(fitted, last.t_wc, camera());
  const std::array<double, 4> from_mean =
      mapping::project_estimate(mapping::estimate(store.tracks()[0]), last.t_wc, camera());
  double fit_error = 0, mean_error = 0;
  for (size_t s = 0; s < 4; ++s) {
    fit_error += std::abs(from_fit[s] - last.box[s]);
    mean_error += std::abs(from_mean[s] - last.box[s]);
  }
  EXPECT_LT(fit_error, 0.25 * mean_error);
  const associator::Track rows = mapping::reexpress(store.tracks()[0], fitted, last.t_wc, camera());
  EXPECT_NEAR(rows.back()[2], std::clamp(from_fit[0] / camera().width, -1.0, 2.0), 1e-6);
}

}  // namespace
}  // namespace odam::backend
