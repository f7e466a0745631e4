// Degenerate views never crash the fit or hand back NaN: an object behind the camera, a single
// view, zero-area boxes, boxes truncated on every side, non-finite poses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "host/backend/fit.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

const Box3D kChair{{0.4, -0.2, 0.45}, {0.55, 0.5, 0.9}, 0.4};

bool finite(const FitResult& r) {
  bool ok = r.shape.center.allFinite() && r.shape.rotation.allFinite() && r.shape.axes.allFinite() &&
            r.shape.epsilon.allFinite() && std::isfinite(r.box.yaw);
  for (int a = 0; a < 3; ++a) ok = ok && std::isfinite(r.box.center[size_t(a)]) && std::isfinite(r.box.size[size_t(a)]);
  return ok;
}

FitResult fit(const std::vector<View>& views, FitOptions o = {}) {
  return fit_object(5, mapping::estimate({0, {{5, 0.9, {}, {0.5, 0.5, 0.8}, {0.5, -0.1, 0.5}, 0.2, 0}}}), views,
                    camera(), &bundled_prior(), o);
}

// The start a fit keeps when it cannot optimise: the detector average.
void expect_average_kept(const FitResult& r) {
  EXPECT_FALSE(r.optimised);
  EXPECT_NEAR(r.shape.center.x(), 0.5, 1e-12);
  EXPECT_NEAR(r.shape.axes.z(), 0.4, 1e-12);
  EXPECT_NEAR(r.shape.yaw(), 0.2, 1e-12);
  EXPECT_TRUE(finite(r));
}

std::vector<View> chair_views(int n) {
  return views_of(box_points(kChair), scan(vec(kChair.center), n, 0, 2.6, 3), camera());
}

TEST(Degenerate, ObjectBehindTheCamera) {
  std::vector<View> views = chair_views(20);
  for (View& v : views) {  // turn each camera around: the object is now behind it
    v.t_wc.block<3, 1>(0, 0) *= -1;
    v.t_wc.block<3, 1>(0, 2) *= -1;
  }
  const FitResult r = fit(views);
  EXPECT_TRUE(r.optimised);  // the boxes are usable, but no surface point projects
  EXPECT_TRUE(finite(r));
  EXPECT_NEAR(r.shape.center.x(), 0.5, 1e-9);  // nothing moves the object
}

TEST(Degenerate, SingleView) {
  expect_average_kept(fit(chair_views(1)));
  FitOptions forced;
  forced.min_views = 1;
  const FitResult r = fit(chair_views(1), forced);
  EXPECT_TRUE(finite(r));
  // One view leaves the depth free: a fit that slides the object behind the camera is refused
  // and the object keeps its start (the guard rails, host/backend/fit.h).
  if (!r.optimised) {
    EXPECT_EQ(r.rejected, Rejection::BehindCamera);
  }
}

TEST(Degenerate, ZeroAreaBoxes) {
  std::vector<View> views = chair_views(20);
  for (View& v : views) v.box = {300, 200, 300, 260};
  const FitResult r = fit(views);
  EXPECT_EQ(r.usable_views, 0);
  expect_average_kept(r);
}

TEST(Degenerate, AllSidesTruncated) {
  std::vector<View> views = chair_views(20);
  for (View& v : views) v.box = {5, 10, 1290, 960};  // within 20 px of every border
  const FitResult r = fit(views);
  EXPECT_EQ(r.usable_views, 0);
  expect_average_kept(r);
}

TEST(Degenerate, NonFinitePosesAndBoxesAreSkipped) {
  std::vector<View> views = chair_views(12);
  views[0].t_wc(0, 3) = std::numeric_limits<double>::quiet_NaN();
  views[1].box[2] = std::numeric_limits<double>::infinity();
  views[2].box = {400, 300, 350, 200};  // inverted
  const FitResult r = fit(views);
  EXPECT_EQ(r.usable_views, 9);
  expect_average_kept(r);  // 9 < 10 usable views
  FitOptions forced;
  forced.min_views = 9;
  EXPECT_TRUE(finite(fit(views, forced)));
}

}  // namespace
}  // namespace odam::backend
