// A detections file written with the released formulas maps to the true boxes: two elongated
// objects (a 0.9 x 2.1 m sofa, a 0.7 x 1.7 m table) seen by 40 cameras circling them, each
// detection's camera-frame centre t_co = R_wc^T (t_wo - t_wc) and yaw yaw_co = yaw_wo -
// atan2(f_y, f_x) (the released get_cam_azi: f is the third column of R_wc), true sizes. With
// the old right-axis azimuth every object came out turned by 90 degrees (3D IoU 0.26).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "reference/scenes/look_at.h"
#include "tests/host/io/tiny_sequence.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

struct TrueBox {
  const char* cls;
  Eigen::Vector3d centre, size;
  double yaw;
};

const TrueBox kObjects[] = {{"sofa", {0.8, 0.6, 0.45}, {0.9, 2.1, 0.9}, 0.3},
                            {"table", {-1.0, -0.7, 0.4}, {0.7, 1.7, 0.8}, -1.1}};

// The four footprint corners of an upright box.
std::vector<Eigen::Vector2d> footprint(const Eigen::Vector3d& c, const Eigen::Vector3d& s, double yaw) {
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-std::sin(yaw), std::cos(yaw));
  std::vector<Eigen::Vector2d> out;
  for (double a : {-0.5, 0.5})
    for (double b : {-0.5, 0.5}) out.push_back(c.head<2>() + a * s.x() * u + b * s.y() * v);
  return out;
}

// The largest distance from a corner of one footprint to the nearest corner of the other.
double corner_distance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double worst = 0;
  for (const auto& p : a) {
    double nearest = 1e9;
    for (const auto& q : b) nearest = std::min(nearest, (p - q).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

class ReleasedConventionCli : public test::CliTest {};

TEST_F(ReleasedConventionCli, DetectionsOfElongatedObjectsMapToTheirTrueBoxes) {
  const test::TinySequence seq(dir() / "seq");
  Eigen::Matrix3d k;
  k << 60, 0, 32, 0, 60, 24, 0, 0, 1;
  seq.intrinsics(k);
  nlohmann::json frames = nlohmann::json::array(), gt = nlohmann::json::array();
  for (size_t i = 0; i < std::size(kObjects); ++i)
    gt.push_back({{"class", kObjects[i].cls},
                  {"instance", i + 1},
                  {"center", {kObjects[i].centre.x(), kObjects[i].centre.y(), kObjects[i].centre.z()}},
                  {"size", {kObjects[i].size.x(), kObjects[i].size.y(), kObjects[i].size.z()}},
                  {"yaw", kObjects[i].yaw}});
  seq.objects(gt);
  constexpr int kFrames = 40;
  for (int f = 0; f < kFrames; ++f) {
    // Cameras on a circle of 4 m about the room's centre, looking at it, tilted down and some rolled.
    const double heading = 2 * M_PI * f / kFrames;
    const Eigen::Vector3d eye(4 * std::cos(heading), 4 * std::sin(heading), 1.4);
    const Eigen::Matrix4d t_wc = ref::rolled(ref::look_at(eye, {0, 0, 0.5}), (f % 3 == 0) ? 0.2 : 0.0);
    const std::string stem = std::to_string(f);
    seq.pose(stem, t_wc);
    seq.color(stem + ".jpg", 64, 48);
    const Eigen::Matrix3d r_wc = t_wc.block<3, 3>(0, 0);
    const double azimuth = std::atan2(r_wc(1, 2), r_wc(0, 2));
    nlohmann::json dets = nlohmann::json::array();
    for (size_t i = 0; i < std::size(kObjects); ++i) {
      const TrueBox& o = kObjects[i];
      const Eigen::Vector3d t_co = r_wc.transpose() * (o.centre - eye);
      const Eigen::Vector3d px = k * t_co / t_co.z();
      dets.push_back({{"class", o.cls},
                      {"score", 0.9},
                      {"box", {px.x() - 5, px.y() - 5, px.x() + 5, px.y() + 5}},
                      {"center", {t_co.x(), t_co.y(), t_co.z()}},
                      {"size", {o.size.x(), o.size.y(), o.size.z()}},
                      {"yaw", o.yaw - azimuth},
                      {"instance", i + 1}});
    }
    frames.push_back({{"frame", f}, {"detections", dets}});
  }
  std::ofstream(dir() / "dets.json")
      << nlohmann::json{{"width", 64}, {"height", 48}, {"azimuth", "forward"}, {"frames", frames}}.dump();

  ASSERT_EQ(odam("run " + seq.dir().string() + " --detections " + (dir() / "dets.json").string() +
                 " --association iou --no-optimization --min-frames 1 --overlays 0 --out " + (dir() / "out").string()),
            0)
      << err;
  const auto map = nlohmann::json::parse(std::ifstream(dir() / "out" / "map.json"));
  ASSERT_EQ(map["objects"].size(), std::size(kObjects));
  for (const TrueBox& o : kObjects) {
    const auto it = std::find_if(map["objects"].begin(), map["objects"].end(),
                                 [&](const nlohmann::json& m) { return m["class"] == o.cls; });
    ASSERT_NE(it, map["objects"].end()) << o.cls;
    const auto& b = (*it)["box"];
    const Eigen::Vector3d c(b["center"][0], b["center"][1], b["center"][2]),
        s(b["size"][0], b["size"][1], b["size"][2]);
    // The same footprint (a box turned by 90 degrees with its sides swapped is the same box), to
    // 2 cm; turned by 90 degrees its corners would be 0.6 m off.
    EXPECT_LT(corner_distance(footprint(c, s, b["yaw"]), footprint(o.centre, o.size, o.yaw)), 0.02) << o.cls;
    EXPECT_NEAR(c.z(), o.centre.z(), 0.01) << o.cls;
    EXPECT_NEAR(s.z(), o.size.z(), 0.02) << o.cls;
  }
  // The bar, with odam's oriented IoU (itself tested against analytic overlaps): both
  // objects above 3D IoU 0.99.
  ASSERT_EQ(odam("eval --pred " + (dir() / "out" / "map.json").string() + " --gt " +
                 (seq.dir() / "gt" / "objects.json").string() + " --iou 0.99 --json " + (dir() / "e.json").string()),
            0)
      << err;
  const auto scores = nlohmann::json::parse(std::ifstream(dir() / "e.json"))["thresholds"]["0.99"]["average"];
  EXPECT_EQ(scores["tp"], 2) << out;
}

}  // namespace
}  // namespace odam
