// odam run on an ARKitScenes capture the test writes: exact detections of its annotated chair
// from cameras placed by hand map back onto the annotation's box, which is the ground truth the
// run scores against; a broken capture is one line and exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "tests/host/io/tiny_capture.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

using nlohmann::json;

class ArkitRun : public test::CliTest {
 protected:
  // Five 256x192 frames 0.1 s apart, cameras level and looking along +y from (1 + 0.1 k, -2,
  // 1.5); the trajectory has no sample for frame 2. A chair stands at (1.3, 1, 1.2), turned by
  // 30 degrees, beside a bed (no odam class).
  void SetUp() override {
    CliTest::SetUp();
    const test::TinyCapture c(dir(), "41254925");
    capture = c.dir();
    traj = c.traj_path();
    std::string lines;
    json frames = json::array();
    for (int k = 0; k < 5; ++k) {
      char t[16];
      std::snprintf(t, sizeof t, "100.%d00", k);
      c.frame(t, 256, 192, "256 192 200 210 128 96");
      if (k == 2) continue;
      const double cx = 1 + 0.1 * k;
      // World to camera: (x, y, z) -> (x, -z, y), the axis-angle (pi/2, 0, 0), and t = -R C.
      lines += std::string(t) + " 1.5707963267948966 0 0 " + std::to_string(-cx) + " 1.5 2\n";
      // The chair in this camera: (1.3 - cx, 0.3, 3); its yaw less the camera's heading (+y).
      const double u = 200 * (1.3 - cx) / 3 + 128, v = 210 * 0.3 / 3 + 96;
      const json chair = {{"class", "chair"},
                          {"score", 0.9},
                          {"box", {u - 40, v - 60, u + 40, v + 60}},
                          {"center", {1.3 - cx, 0.3, 3.0}},
                          {"size", {0.6, 0.5, 0.9}},
                          {"yaw", std::numbers::pi / 6 - std::numbers::pi / 2}};
      frames.push_back({{"frame", k}, {"detections", json::array({chair})}});
    }
    c.traj(lines);
    const double co = std::sqrt(3.0) / 2, s = 0.5;
    c.annotation({test::TinyCapture::box("chair", {1.3, 1.0, 1.2}, {0.6, 0.5, 0.9}, {co, s, 0, -s, co, 0, 0, 0, 1}),
                  test::TinyCapture::box("bed", {0, 0, 0.3}, {2, 1.6, 0.6}, {1, 0, 0, 0, 1, 0, 0, 0, 1})});
    std::ofstream(dir() / "dets.json") << json{
        {"width", 256}, {"height", 192}, {"azimuth", "forward"}, {"frames", frames}};
  }
  std::filesystem::path capture, traj;
};

TEST_F(ArkitRun, ExactDetectionsMapOntoTheAnnotatedBox) {
  const auto out_dir = dir() / "out";
  ASSERT_EQ(odam("run " + capture.string() + " --detections " + (dir() / "dets.json").string() +
                 " --association iou --no-optimization --min-frames 1 --overlays 0 --out " + out_dir.string()),
            0)
      << err;
  EXPECT_NE(err.find("41254925: 4 of 5 frames"), std::string::npos) << err;
  EXPECT_NE(err.find("skipped 1 frame(s) without a trajectory sample within 5 ms"), std::string::npos) << err;
  EXPECT_NE(err.find("ground truth from 41254925_3dod_annotation.json: 1 boxes of the 8 classes, 1 of other labels "
                     "skipped, largest tilt 0.0 deg"),
            std::string::npos)
      << err;
  const json map = json::parse(std::ifstream(out_dir / "map.json"));
  ASSERT_EQ(map["objects"].size(), 1u);
  EXPECT_EQ(map["objects"][0]["class"], "chair");
  const json scores = json::parse(std::ifstream(out_dir / "eval.json"))["thresholds"]["0.5"]["average"];
  EXPECT_EQ(scores["n_gt"], 1);
  EXPECT_EQ(scores["tp"], 1);
}

TEST_F(ArkitRun, BrokenCaptureIsOneLineAndExitTwo) {
  std::ofstream(traj, std::ios::app) << "100.500 0 0 0 1 2\n";
  EXPECT_EQ(odam("run " + capture.string() + " --detections " + (dir() / "dets.json").string() + " --out " +
                 (dir() / "o").string()),
            2);
  EXPECT_NE(err.find(traj.string() + ": line 5: 6 numbers, expected 7"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(std::filesystem::exists(dir() / "o" / "map.json"));
}

}  // namespace
}  // namespace odam
