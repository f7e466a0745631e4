// `odam oracle` and `odam gt-from-scan2cad` end to end: the files they write, their summaries,
// and exit code 2 with one line on bad input.
#include <gtest/gtest.h>

#include <numbers>

#include "host/eval/files.h"
#include "host/io/detections_file.h"
#include "tests/host/io/scan2cad_chair.h"
#include "tests/host/io/tiny_sequence.h"
#include "tests/host/mapping/scene.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

using DataCli = test::CliTest;

// Two instances on four 64x48 frames.
test::TinySequence tiny_sequence(const std::filesystem::path& dir) {
  test::TinySequence s(dir);
  Eigen::Matrix3d k;
  k << 50, 0, 32, 0, 50, 24, 0, 0, 1;
  s.intrinsics(k);
  for (int f = 0; f < 4; ++f) {
    const std::string stem = std::to_string(f);
    s.color(stem + ".png", 64, 48);
    s.pose(stem, mapping::test::look_at({0, 0.1 * f, 1.5}, {3, 0, 1}));
    cv::Mat ids(48, 64, CV_16UC1, cv::Scalar(0));
    ids(cv::Rect(10, 5, 20, 30)).setTo(1);
    ids(cv::Rect(40, 20, 8, 10)).setTo(2);
    s.instances(stem, ids);
  }
  s.objects(
      {{{"class", "chair"}, {"instance", 1}, {"center", {3, 0.5, 0.45}}, {"size", {0.5, 0.5, 0.9}}, {"yaw", 0.3}},
       {{"class", "display"}, {"instance", 2}, {"center", {3.5, -0.5, 1}}, {"size", {0.1, 0.5, 0.3}}, {"yaw", 1}}});
  return s;
}

TEST_F(DataCli, OracleWritesTheDetectionsFileDeterministically) {
  const auto seq = tiny_sequence(dir() / "seq");
  const std::string args = "oracle " + seq.dir().string() + " --min-pixels 10 --seed 3 --box-px 2 --stride 2 --out ";
  ASSERT_EQ(odam(args + (dir() / "a.json").string()), 0) << err;
  EXPECT_NE(out.find("seq: 2 of 4 frames (0 skipped: inf/NaN pose), 64x48, axis alignment identity"), std::string::npos)
      << out;
  EXPECT_NE(out.find("4 detections in 2 frames"), std::string::npos) << out;
  const io::DetectionsFile d = io::read_detections(dir() / "a.json");
  ASSERT_EQ(d.frames.size(), 2u);
  EXPECT_EQ(d.frames[1].frame, 2u);
  EXPECT_EQ(d.frames[1].instances, (std::vector<int>{1, 2}));
  EXPECT_NE(d.frames[1].detections[0].box[0], 10.0);  // noisy
  EXPECT_NEAR(d.frames[1].detections[0].box[0], 10.0, 10);
  ASSERT_EQ(odam(args + (dir() / "b.json").string()), 0) << err;
  EXPECT_EQ(read("a.json"), read("b.json"));
}

TEST_F(DataCli, OracleBadInputExitsWithTwoAndOneLine) {
  const auto seq = tiny_sequence(dir() / "seq");
  const std::string s = seq.dir().string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"oracle " + s + " --out x.json --drop-prob 2",
       "odam oracle: --drop-prob expects a probability in [0, 1], got '2'\n"},
      {"oracle " + s + " --out x.json --box-px -1",
       "odam oracle: --box-px expects a standard deviation >= 0, got '-1'\n"},
      {"oracle " + s + " --out x.json --stride 0", "odam oracle: --stride expects an integer >= 1, got 0\n"},
      {"oracle " + s, "odam oracle: --out dets.json is required\n"},
      {"oracle --out x.json", "odam oracle: expected one sequence directory SEQ (see --help)\n"},
      {"oracle " + (dir() / "none").string() + " --out x.json",
       "odam oracle: " + (dir() / "none").string() + ": no such sequence directory\n"},
  };
  for (const auto& [args, want] : cases) {
    EXPECT_EQ(odam(args), 2) << args;
    EXPECT_EQ(err, want);
  }
  std::filesystem::remove_all(seq.dir() / "gt" / "instances");
  EXPECT_EQ(odam("oracle " + s + " --out x.json"), 2);
  EXPECT_EQ(err, "odam oracle: " + (seq.dir() / "gt" / "instances").string() +
                     ": no such directory (oracle detections need the instance images gt/instances/<i>.png)\n");
  EXPECT_FALSE(std::filesystem::exists(dir() / "x.json"));
}

// One chair, at (1, 2, 0.5) in the aligned world (tests/host/io/scan2cad_chair.h).
const std::string kChair = test::scan2cad_chair("scene0007_00");

TEST_F(DataCli, GtFromScan2CadWritesBoxesOdamEvalReads) {
  const auto ann = write("full_annotations.json", kChair);
  const auto meta = write("scene0007_00.txt", "axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 1 0 0 0 1\n");
  const std::string args = "gt-from-scan2cad --annotations " + ann.string() + " --scene scene0007_00 --out ";
  ASSERT_EQ(odam(args + (dir() / "GT.json").string() + " --meta " + meta.string()), 0) << err;
  EXPECT_NE(out.find("scene0007_00: 1 boxes (chair 1); skipped 0 of other classes, 0 with min(scale) < 1e-3"),
            std::string::npos)
      << out;
  const auto gt = eval::read_ground_truth(dir() / "GT.json");
  ASSERT_EQ(gt.size(), 1u);
  EXPECT_EQ(gt[0].class_id, 5);
  const std::array<double, 3> center{1, 2, 1.5}, size{0.5, 0.6, 0.9};  // z: 0.5 + the alignment's 1
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(gt[0].box.center[size_t(a)], center[size_t(a)], 1e-12);
    EXPECT_NEAR(gt[0].box.size[size_t(a)], size[size_t(a)], 1e-12);
  }
  EXPECT_NEAR(gt[0].box.yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_NE(read("GT.json").find(R"({"scene": "scene0007_00", "objects": [)"), std::string::npos);

  ASSERT_EQ(odam(args + (dir() / "GT2.json").string()), 0) << err;
  EXPECT_NE(out.find("axis alignment identity (no --meta)"), std::string::npos) << out;
  EXPECT_NEAR(eval::read_ground_truth(dir() / "GT2.json")[0].box.center[2], 0.5, 1e-12);
}

TEST_F(DataCli, GtFromScan2CadBadInputExitsWithTwoAndOneLine) {
  const auto ann = write("full_annotations.json", kChair);
  const auto meta = write("meta.txt", "sceneType = Office\n");
  const std::string a = "gt-from-scan2cad --annotations " + ann.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {a + " --out o.json", "odam gt-from-scan2cad: --scene is required (see --help)\n"},
      {a + " --scene nope --out o.json",
       "odam gt-from-scan2cad: " + ann.string() + ": no entry with \"id_scan\" 'nope' (1 entries)\n"},
      {a + " --scene scene0007_00 --out o.json --meta " + meta.string(),
       "odam gt-from-scan2cad: " + meta.string() + ": no axisAlignment line\n"},
  };
  for (const auto& [args, want] : cases) {
    EXPECT_EQ(odam(args), 2) << args;
    EXPECT_EQ(err, want);
  }
}

}  // namespace
}  // namespace odam
