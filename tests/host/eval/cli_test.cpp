// `odam eval` end to end: the printed table, the JSON it writes, and exit code 2 on bad input.
// ODAM_CLI is the odam executable's path (tests/host/CMakeLists.txt).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

using EvalCli = test::CliTest;

// Ground truth: chairs at x=0 and x=5, a 2 x 1 x 1 table at x=10. Predictions: a chair on the
// first (IoU 1), a chair half a metre off the second (IoU 0.5/1.5 = 1/3), the table (IoU 1), a
// display with no ground truth, and a lamp, which is not an evaluation class.
// IoU > 0.25: TP 3 of 4 predictions and 3 GT: P 75.0, R 100.0, F1 6/7 = 85.7.
// IoU > 0.5: TP 2: P 50.0, R 66.7, F1 4/7 = 57.1.
constexpr const char* kGt = R"({"objects": [
  {"class": "chair", "center": [0, 0, 0.5], "size": [1, 1, 1], "yaw": 0},
  {"class": "chair", "center": [5, 0, 0.5], "size": [1, 1, 1], "yaw": 0},
  {"class": "table", "center": [10, 0, 0.5], "size": [2, 1, 1], "yaw": 0}]})";
constexpr const char* kMap = R"({"objects": [
  {"class": "chair", "class_id": 5, "box": {"center": [0, 0, 0.5], "size": [1, 1, 1], "yaw": 0}},
  {"class": "chair", "box": {"center": [5.5, 0, 0.5], "size": [1, 1, 1], "yaw": 0}},
  {"class_id": 1, "box": {"center": [10, 0, 0.5], "size": [2, 1, 1], "yaw": 0}},
  {"class": "display", "box": {"center": [20, 0, 0.5], "size": [1, 1, 1], "yaw": 0}},
  {"class": "lamp", "box": {"center": [0, 0, 0.5], "size": [1, 1, 1], "yaw": 0}}], "meta": {}})";

TEST_F(EvalCli, PrintsTheTableAndWritesJson) {
  const auto gt = write("GT.json", kGt), map = write("map.json", kMap);
  const auto json = dir() / "eval.json";
  ASSERT_EQ(odam("eval --pred " + map.string() + " --gt " + gt.string() + " --json " + json.string()), 0) << err;
  EXPECT_EQ(err, "");
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(IoU > 0\.25 \(released protocol\))"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\naverage +75\.0 +100\.0 +85\.7 +3 +4 +3\n)"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\naverage +50\.0 +66\.7 +57\.1 +2 +4 +3\n)"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\ndisplay +0\.0 +0\.0 +0\.0 +0 +1 +0\n)"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(ignored.*: 1 prediction.*0 ground-truth)"))) << out;

  const auto j = nlohmann::json::parse(read("eval.json"));
  const auto& avg25 = j["thresholds"]["0.25"]["average"];
  EXPECT_EQ(avg25["tp"], 3);
  EXPECT_EQ(avg25["n_pred"], 4);
  EXPECT_EQ(avg25["n_gt"], 3);
  EXPECT_DOUBLE_EQ(avg25["precision"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(avg25["recall"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(avg25["f1"].get<double>(), 6.0 / 7);
  const auto& chair50 = j["thresholds"]["0.5"]["classes"]["chair"];
  EXPECT_EQ(chair50["tp"], 1);
  EXPECT_DOUBLE_EQ(chair50["recall"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["thresholds"]["0.5"]["average"]["f1"].get<double>(), 4.0 / 7);
}

TEST_F(EvalCli, GtNoisePerturbsTheGroundTruthScoredAgainst) {
  const auto gt = write("GT.json", kGt), map = write("map.json", kMap);
  const std::string args = "eval --pred " + map.string() + " --gt " + gt.string();
  ASSERT_EQ(odam(args), 0) << err;
  const std::string exact = out;
  ASSERT_EQ(odam(args + " --gt-noise 0,0,0 --gt-seed 3"), 0) << err;
  EXPECT_EQ(out, exact);
  // Centres off by 5 m (sigma) on each axis leave no 1 m box overlapping its prediction.
  ASSERT_EQ(odam(args + " --gt-noise 5,0,0"), 0) << err;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(
average +0\.0 +0\.0 +0\.0 +0 +4 +3\n)")))
      << out;
  for (const std::string bad : {"1,2", "-1,0,0", "0,200,0", "a,b,c"}) {
    EXPECT_EQ(odam(args + " --gt-noise " + bad), 2) << bad;
    EXPECT_NE(err.find("--gt-noise expects C,Y,S"), std::string::npos) << err;
  }
  EXPECT_EQ(odam(args + " --gt-seed 2"), 2);
  EXPECT_NE(err.find("--gt-seed goes with --gt-noise"), std::string::npos) << err;
}

TEST_F(EvalCli, ThresholdsAndProtocolAreOptions) {
  const auto gt = write("GT.json", kGt), map = write("map.json", kMap);
  ASSERT_EQ(odam("eval --pred " + map.string() + " --gt " + gt.string() + " --iou 0.4 --protocol best"), 0) << err;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(IoU > 0\.4 \(best protocol\))"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\naverage +50\.0 +66\.7 +57\.1 +2 +4 +3\n)"))) << out;
  EXPECT_EQ(out.find("IoU > 0.5"), std::string::npos) << out;
}

// Two overlapping unit-cube chairs at x=0 and x=0.6 and one predicted chair between them at
// x=0.3: IoU 0.7/1.3 = 0.538 with each. Released (no break): TP 2 of 1 prediction, P 200.0,
// R 100.0, F1 2*2/(1+2) = 133.3. Best (one-to-one): TP 1, P 100.0, R 50.0, F1 2/3 = 66.7.
TEST_F(EvalCli, ReleasedProtocolCountsAPredictionForEveryBoxItOverlaps) {
  const auto gt = write("GT.json", R"({"objects": [
    {"class": "chair", "center": [0, 0, 0.5], "size": [1, 1, 1], "yaw": 0},
    {"class": "chair", "center": [0.6, 0, 0.5], "size": [1, 1, 1], "yaw": 0}]})");
  const auto map =
      write("map.json",
            R"({"objects": [{"class": "chair", "box": {"center": [0.3, 0, 0.5], "size": [1, 1, 1], "yaw": 0}}]})");
  const std::string args = "eval --pred " + map.string() + " --gt " + gt.string() + " --iou 0.25";
  ASSERT_EQ(odam(args + " --json " + (dir() / "released.json").string()), 0) << err;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\naverage +200\.0 +100\.0 +133\.3 +2 +1 +2\n)"))) << out;
  const auto j = nlohmann::json::parse(read("released.json"));
  const auto& avg = j["thresholds"]["0.25"]["average"];
  EXPECT_EQ(avg["tp"], 2);
  EXPECT_DOUBLE_EQ(avg["precision"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(avg["f1"].get<double>(), 4.0 / 3);

  ASSERT_EQ(odam(args + " --protocol best"), 0) << err;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\naverage +100\.0 +50\.0 +66\.7 +1 +1 +2\n)"))) << out;
}

// A run's assignments: object 3 in frames 0-5, on track 0 in 0-2, dropped in 3, on track 1 in
// 4-5; object 4 on track 2 in frames 0-1; a detection of nothing on track 0 in frame 4.
// Matching accuracy: tracks 0, 1, 2 are objects 3, 3, 4: 3 + 2 + 2 = 7 right of 8 counted.
// Identity: object 3 gets track 0 (3 frames), object 4 track 2 (2): IDTP 5; object frames
// 6 + 2 = 8, track frames 5 + 2 = 7: IDF1 10/15 = 0.667, IDP 5/7 = 0.714, IDR 5/8 = 0.625.
// Object 3 switches once (0 -> 1) and is fragmented once (dropped in 3, tracked again in 4).
constexpr const char* kAssignments = R"({"frames": [
  {"frame": 0, "tracks": [0, 2], "instances": [3, 4]},
  {"frame": 1, "tracks": [0, 2], "instances": [3, 4]},
  {"frame": 2, "tracks": [0], "instances": [3]},
  {"frame": 3, "tracks": [-1], "instances": [3]},
  {"frame": 4, "tracks": [1, 0], "instances": [3, 0]},
  {"frame": 5, "tracks": [1], "instances": [3]}]})";

TEST_F(EvalCli, ScoresAnAssociationByIdentity) {
  const auto a = write("assignments.json", kAssignments);
  ASSERT_EQ(odam("eval --assignments " + a.string() + " --json " + (dir() / "a.json").string()), 0) << err;
  EXPECT_NE(out.find("association accuracy: 0.875 (7 of 8 detections with a known instance)\n"), std::string::npos)
      << out;
  EXPECT_NE(out.find("IDF1 0.667 (IDP 0.714, IDR 0.625: IDTP 5 of 8 object frames and 7 track frames), "
                     "1 ID switches, 1 fragmentations\n"),
            std::string::npos)
      << out;
  // instance, frames, tracks, identity track, on it, elsewhere, dropped, switches, fragmentations
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\n +3 +6 +2 +0 +3 +2 +1 +1 +1\n +4 +2 +1 +2 +2 +0 +0 +0 +0\n)")))
      << out;
  EXPECT_EQ(out.find("IoU >"), std::string::npos) << out;  // no boxes asked for
  const auto j = nlohmann::json::parse(read("a.json"))["association"];
  EXPECT_EQ(j["correct"], 7);
  EXPECT_EQ(j["counted"], 8);
  EXPECT_EQ(j["idtp"], 5);
  EXPECT_DOUBLE_EQ(j["idf1"].get<double>(), 10.0 / 15);
  EXPECT_EQ(j["switches"], 1);
  EXPECT_EQ(j["fragmentations"], 1);
  ASSERT_EQ(j["objects"].size(), 2u);
  EXPECT_EQ(j["objects"][0]["tracks"], 2);
  EXPECT_EQ(j["objects"][0]["elsewhere"], 2);
}

TEST_F(EvalCli, BoxesAndAssociationTogether) {
  const auto gt = write("GT.json", kGt), map = write("map.json", kMap), a = write("assignments.json", kAssignments);
  const auto json = dir() / "both.json";
  ASSERT_EQ(odam("eval --pred " + map.string() + " --gt " + gt.string() + " --assignments " + a.string() + " --json " +
                 json.string()),
            0)
      << err;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\naverage +75\.0 +100\.0 +85\.7 +3 +4 +3\n)"))) << out;
  const auto j = nlohmann::json::parse(read("both.json"));
  EXPECT_EQ(j["thresholds"]["0.25"]["average"]["tp"], 3);
  EXPECT_EQ(j["association"]["idtp"], 5);
}

TEST_F(EvalCli, BadInputExitsWithTwoAndOneLine) {
  const auto gt =
      write("GT.json", R"({"objects": [{"class": "chair", "center": [0, 0], "size": [1, 1, 1], "yaw": 0}]})");
  const auto map = write("map.json", kMap);
  const auto lengths = write("lengths.json", R"({"frames": [{"frame": 0, "tracks": [0, 1], "instances": [2]}]})");
  const auto unknown = write("unknown.json", R"({"frames": [{"frame": 0, "tracks": [0, -1], "instances": [0, 0]}]})");
  const std::string pred = " --pred " + map.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"eval" + pred + " --gt " + gt.string(),
       "odam eval: " + gt.string() + ": objects[0].center: expected 3 numbers\n"},
      {"eval" + pred, "odam eval: --gt GT.json is required\n"},
      {"eval" + pred + " --gt " + gt.string() + " --iou 0.25,1.5",
       "odam eval: --iou expects comma-separated thresholds in (0,1), got '0.25,1.5'\n"},
      {"eval" + pred + " --gt " + gt.string() + " --protocol greedy",
       "odam eval: --protocol expects released or best, got 'greedy'\n"},
      {"eval --assignments " + lengths.string(),
       "odam eval: " + lengths.string() +
           ": frames[0].instances: expected 2 integers in [0, 2147483647], as many as "
           "\"tracks\"\n"},
      {"eval --assignments " + unknown.string(),
       "odam eval: " + unknown.string() + ": no detection has a ground-truth instance (every \"instances\" entry is " +
           "0); the association is scored on detections that carry instances, such as odam oracle's\n"},
      {"eval --assignments " + unknown.string() + " --protocol best",
       "odam eval: --protocol scores boxes: give --pred and --gt too\n"},
      {"eval", "odam eval: --pred map.json is required\n"},
  };
  for (const auto& [args, want] : cases) {
    EXPECT_EQ(odam(args), 2) << args;
    EXPECT_EQ(err, want);
  }
}

}  // namespace
}  // namespace odam
