// `odam detect` and `odam profile` end to end on the tiny fixture: the --raw file against
// PyTorch, the detections file, the profile table, and exit code 2 with one line on bad input.
// ODAM_CLI is the odam executable's path (tests/host/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/host/detector/parity.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

class DetectorCli : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fixture = test::detector_fixture("tiny");
    if (fixture.empty()) FAIL() << "ODAM_DETECTOR_FIXTURES is not set (ctest sets it)";
  }
  std::string tiny_args() const {
    return "--weights " + (fixture / "detector.pth").string() + " --image " + (fixture / "image.png").string() +
           " --short-side 96";
  }
  void expect_bad_input(const std::string& args, const std::string& mention) {
    EXPECT_EQ(odam(args), 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    EXPECT_NE(err.find(mention), std::string::npos) << err;
  }
  std::filesystem::path fixture;
};

TEST_F(DetectorCli, RawOutputsMatchPyTorch) {
  const auto raw = dir() / "raw.json", dets = dir() / "detections.json";
  ASSERT_EQ(odam("detect " + tiny_args() + " --raw " + raw.string() + " --json " + dets.string()), 0) << err;
  EXPECT_NE(out.find("ResNet-18, 2+2 layers"), std::string::npos) << out;
  const auto want = detector::raw_from_json(test::read_json(fixture / "raw.json"), "fixture raw.json");
  test::expect_parity(detector::raw_from_json(test::read_json(raw), raw.string()), want);

  const auto j = test::read_json(dets);
  EXPECT_EQ(j.at("image").at("width"), 128);
  EXPECT_EQ(j.at("image").at("height"), 96);
  EXPECT_TRUE(j.at("detections").is_array());
  EXPECT_EQ(j.at("K").size(), 3u);
  for (const auto& e : std::filesystem::directory_iterator(dir()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
}

TEST_F(DetectorCli, ProfilePrintsTheTableAndWritesATrace) {
  const auto trace = dir() / "trace.json";
  ASSERT_EQ(odam("profile " + tiny_args() + " --repeat 1 --trace " + trace.string()), 0) << err;
  EXPECT_NE(out.find("backbone.conv1+bn1+relu"), std::string::npos) << out;
  EXPECT_NE(out.find("heads.bbox.sigmoid"), std::string::npos) << out;
  EXPECT_NE(out.find("GPU (sum of dispatches)"), std::string::npos) << out;
  EXPECT_NE(out.find("device memory: weights"), std::string::npos) << out;
  const auto j = test::read_json(trace);
  ASSERT_FALSE(j.at("traceEvents").empty());
  EXPECT_EQ(j["traceEvents"][0]["name"], "backbone.conv1+bn1+relu");
  EXPECT_EQ(j["traceEvents"][0]["ph"], "X");
}

TEST_F(DetectorCli, BadInputIsOneLineAndExitCodeTwo) {
  const std::string weights = (fixture / "detector.pth").string(), image = (fixture / "image.png").string();
  expect_bad_input("detect --weights " + weights, "--image IMG is required");
  expect_bad_input("detect --weights " + weights + " --image " + (dir() / "none.png").string(), "none.png");
  std::ofstream(dir() / "junk.png") << "not an image";
  expect_bad_input("detect --weights " + weights + " --image " + (dir() / "junk.png").string(), "junk.png");
  expect_bad_input("detect --weights " + (dir() / "none.pth").string() + " --image " + image, "none.pth");
  // A .pth that is no detector: the fixture's image is not even a zip.
  expect_bad_input("detect --weights " + image + " --image " + image, "image.png");
  if (const char* io = std::getenv("ODAM_IO_FIXTURES"))  // a real .pth, but not a detector
    expect_bad_input("detect --weights " + std::string(io) + "/full.pth --image " + image,
                     "backbone.0.body.conv1.weight");
  expect_bad_input("detect " + tiny_args() + " --short-side 0", "--short-side");
  expect_bad_input("detect " + tiny_args() + " --intrinsics " + (dir() / "none.txt").string(), "none.txt");
  expect_bad_input("profile --weights " + weights + " --image " + (dir() / "junk.png").string(), "junk.png");
}

}  // namespace
}  // namespace odam
