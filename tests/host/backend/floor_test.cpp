// The floor prior (host/backend/floor.h, FitOptions::floor): the floor estimate is the median
// bottom of the floor-standing objects, and the floor term pulls an object's lowest point onto
// the floor, harder the smaller its sigma. Scenes of reference/scenes/backend.h, exact boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "host/backend/fit.h"
#include "host/backend/floor.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

MappedObject object(uint32_t class_id, double bottom, double height = 0.8) {
  MappedObject o;
  o.class_id = class_id;
  o.fit.box = {{1, 2, bottom + height / 2}, {0.5, 0.5, height}, 0};
  return o;
}

TEST(Floor, ClassesThatStandOnIt) {
  EXPECT_FALSE(stands_on_floor(0));  // display
  for (uint32_t c = 1; c < 8; ++c) EXPECT_TRUE(stands_on_floor(c)) << c;
  EXPECT_FALSE(stands_on_floor(8));  // not an evaluation class
}

TEST(Floor, EstimateIsTheMedianBottomOfFloorStandingObjects) {
  // Bottoms 0.02, -0.01, 0.30 and 0.05 among chairs and tables; the display at 0.7 and the class
  // 9 object at 2.0 do not count. The median of four is the mean of the middle two.
  std::vector<MappedObject> map = {object(5, 0.02), object(0, 0.7), object(1, -0.01),
                                   object(5, 0.30), object(9, 2.0), object(6, 0.05)};
  const std::optional<double> floor = estimate_floor(map, 3);
  ASSERT_TRUE(floor);
  EXPECT_NEAR(*floor, (0.02 + 0.05) / 2, 1e-12);
  map.pop_back();  // three left: the middle one
  EXPECT_NEAR(*estimate_floor(map, 3), 0.02, 1e-12);
  EXPECT_FALSE(estimate_floor(map, 4));  // too few floor-standing objects for an estimate
  EXPECT_FALSE(estimate_floor({}, 1));
}

TEST(Floor, GateLeavesFarObjectsAndDisplaysFree) {
  EXPECT_TRUE(near_floor(object(5, 0.39), 0, 0.4));
  EXPECT_TRUE(near_floor(object(5, -0.39), 0, 0.4));
  EXPECT_FALSE(near_floor(object(6, 1.4), 0, 0.4));  // a wall cabinet
  EXPECT_FALSE(near_floor(object(0, 0.1), 0, 0.4));  // a display
}

TEST(Floor, NamesParse) {
  EXPECT_EQ(parse_floor_prior(name(FloorPrior::Estimate)), FloorPrior::Estimate);
  EXPECT_EQ(parse_floor_prior(name(FloorPrior::None)), FloorPrior::None);
  EXPECT_THROW(parse_floor_prior("wall"), std::invalid_argument);
}

// Exact boxes of a cabinet (a box, so the cuboid fits it exactly) standing at 0, and a floor said
// to be 0.1 m lower: without the term the fit keeps the true bottom, and the tighter the term, the
// nearer the floor it lands. Against 40 views of exact sides the term needs a small sigma to win.
TEST(Floor, TermPullsTheBottomOntoTheFloor) {
  Simulated c = simulate_class(6, 40, 91);
  c.average = perturbed(c.truth, 0, 0.1, 0);
  const double true_bottom = c.truth.center[2] - c.truth.size[2] / 2, floor = true_bottom - 0.1;
  FitOptions o;
  o.anchor = Anchor::Detections;
  o.representation = Representation::RoundedCuboid;  // the simulated cabinet's own shape (e = 0.2)
  auto bottom_after = [&](std::optional<double> f, double sigma) {
    FitOptions with = o;
    with.floor = f;
    with.floor_sigma = sigma;
    const FitResult r = fit_object(6, c.average, c.views, camera(), &bundled_prior(), with);
    EXPECT_TRUE(r.optimised) << name(r.rejected);
    return r.box.center[2] - r.box.size[2] / 2;
  };
  const double free = bottom_after(std::nullopt, 1);
  EXPECT_NEAR(free, true_bottom, 0.01);
  double previous = free;
  for (const double sigma : {0.01, 0.003, 0.001, 0.0001}) {
    const double b = bottom_after(floor, sigma);
    std::printf("floor sigma %.4f: bottom %.3f m (free %.3f, floor %.3f)\n", sigma, b, free, floor);
    EXPECT_LT(b, previous);
    previous = b;
  }
  EXPECT_NEAR(previous, floor, 0.01);
}

// The slack (FloorOptions::slack) keeps a refit on the floor only where the boxes agree with it.
// Exact boxes of a cabinet: its free fit ends within 1 cm of the true bottom. Refitted from there
// onto the true floor, the box cost per view barely rises and the refit is kept; onto a floor
// 0.1 m lower, every view's bottom side overshoots by several pixels, the cost rises a hundredfold
// more, and the refit is refused unless the slack is infinite.
TEST(Floor, SlackRefusesAFloorTheBoxesDisagreeWith) {
  Simulated c = simulate_class(6, 40, 91);
  c.average = perturbed(c.truth, 0, 0.1, 0);
  const double true_bottom = c.truth.center[2] - c.truth.size[2] / 2;
  FitOptions o;
  o.anchor = Anchor::Detections;
  o.representation = Representation::RoundedCuboid;
  const FitResult free = fit_object(6, c.average, c.views, camera(), &bundled_prior(), o);
  ASSERT_TRUE(free.optimised);
  EXPECT_LT(free.box_cost, free.start_box_cost);
  auto refit_on = [&](double floor) {
    FitOptions with = o;
    with.floor = floor;
    with.floor_sigma = 0.001;
    return fit_object(6, c.average, c.views, camera(), &bundled_prior(), with, &free.shape);
  };
  const FitResult on_true = refit_on(true_bottom), on_low = refit_on(true_bottom - 0.1);
  std::printf("box cost per view: free %.4f, on the true floor %.4f, on a floor 0.1 m low %.4f\n",
              free.box_cost / free.usable_views, on_true.box_cost / on_true.usable_views,
              on_low.box_cost / on_low.usable_views);
  EXPECT_TRUE(keep_floor_refit(on_true, 0.2));
  EXPECT_FALSE(keep_floor_refit(on_low, 0.2));
  EXPECT_TRUE(keep_floor_refit(on_low, std::numeric_limits<double>::infinity()));
  FitResult unoptimised = on_true;
  unoptimised.optimised = false;
  EXPECT_FALSE(keep_floor_refit(unoptimised, std::numeric_limits<double>::infinity()));
}

}  // namespace
}  // namespace odam::backend
