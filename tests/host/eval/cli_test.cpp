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

TEST_F(EvalCli, ThresholdsAndProtocolAreOptions) {
  const auto gt = write("GT.json", kGt), map = write("map.json", kMap);
  ASSERT_EQ(odam("eval --pred " + map.string() + " --gt " + gt.string() + " --iou 0.4 --protocol best"), 0) << err;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(IoU > 0\.4 \(best protocol\))"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\naverage +50\.0 +66\.7 +57\.1 +2 +4 +3\n)"))) << out;
  EXPECT_EQ(out.find("IoU > 0.5"), std::string::npos) << out;
}

TEST_F(EvalCli, BadInputExitsWithTwoAndOneLine) {
  const auto gt =
      write("GT.json", R"({"objects": [{"class": "chair", "center": [0, 0], "size": [1, 1, 1], "yaw": 0}]})");
  const auto map = write("map.json", kMap);
  const std::string pred = " --pred " + map.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"eval" + pred + " --gt " + gt.string(),
       "odam eval: " + gt.string() + ": objects[0].center: expected 3 numbers\n"},
      {"eval" + pred, "odam eval: --gt GT.json is required\n"},
      {"eval" + pred + " --gt " + gt.string() + " --iou 0.25,1.5",
       "odam eval: --iou expects comma-separated thresholds in (0,1), got '0.25,1.5'\n"},
      {"eval" + pred + " --gt " + gt.string() + " --protocol greedy",
       "odam eval: --protocol expects released or best, got 'greedy'\n"},
  };
  for (const auto& [args, want] : cases) {
    EXPECT_EQ(odam(args), 2) << args;
    EXPECT_EQ(err, want);
  }
}

}  // namespace
}  // namespace odam
