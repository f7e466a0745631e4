// The three representations on objects whose shape favours one of them: a true box (cuboid and
// super-quadric beat ellipsoid) and a cylindrical bin (super-quadric at least as good as cuboid).
#include <gtest/gtest.h>

#include <cstdio>

#include "host/backend/fit.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

double fit_iou(uint32_t class_id, const std::vector<View>& views, const mapping::TrackEstimate& average,
               Representation r, const Box3D* truth, double cylinder_radius = 0, double cylinder_height = 0) {
  FitOptions o;
  o.representation = r;
  const FitResult fit = fit_object(class_id, average, views, camera(), &bundled_prior(), o);
  EXPECT_TRUE(fit.optimised);
  if (truth) return odam::iou(fit.box, *truth);
  // A cylinder has no yaw: its true box is the 2r x 2r x h box at whatever yaw the fit's box has.
  const Box3D cylinder{fit.box.center, {2 * cylinder_radius, 2 * cylinder_radius, cylinder_height}, fit.box.yaw};
  Box3D centred = cylinder;
  centred.center = {0.2, 0.5, cylinder_height / 2};
  return odam::iou(fit.box, centred);
}

TEST(Representations, BoxShapedObjectsFavourCuboidAndSuperQuadric) {
  const Box3D cabinet{{0.4, -0.2, 0.5}, {0.5, 1.0, 1.0}, 0.3};
  const std::vector<View> views = views_of(box_points(cabinet), scan(vec(cabinet.center), 40, 0.2, 2.6, 5), camera());
  const mapping::TrackEstimate average = perturbed(cabinet, 0.2, 0.3, kPi / 6);
  const double sq = fit_iou(6, views, average, Representation::SuperQuadric, &cabinet);
  const double cuboid = fit_iou(6, views, average, Representation::Cuboid, &cabinet);
  const double ellipsoid = fit_iou(6, views, average, Representation::Ellipsoid, &cabinet);
  std::printf("box-shaped cabinet: IoU super-quadric %.3f, cuboid %.3f, ellipsoid %.3f\n", sq, cuboid, ellipsoid);
  EXPECT_GT(cuboid, ellipsoid);
  EXPECT_GT(sq, ellipsoid);
}

TEST(Representations, CylindricalBinFavoursSuperQuadric) {
  const double radius = 0.18, height = 0.5;
  const Eigen::Vector3d center(0.2, 0.5, height / 2);
  const std::vector<View> views =
      views_of(cylinder_points(center, radius, height), scan(center, 40, 1.0, 2.6, 6), camera());
  const Box3D truth{{center.x(), center.y(), center.z()}, {2 * radius, 2 * radius, height}, 0.0};
  const mapping::TrackEstimate average = perturbed(truth, 0.2, 0.3, kPi / 6);
  const double sq = fit_iou(3, views, average, Representation::SuperQuadric, nullptr, radius, height);
  const double cuboid = fit_iou(3, views, average, Representation::Cuboid, nullptr, radius, height);
  const double ellipsoid = fit_iou(3, views, average, Representation::Ellipsoid, nullptr, radius, height);
  std::printf("cylindrical bin: IoU super-quadric %.3f, cuboid %.3f, ellipsoid %.3f\n", sq, cuboid, ellipsoid);
  EXPECT_GE(sq, cuboid);
}

}  // namespace
}  // namespace odam::backend
