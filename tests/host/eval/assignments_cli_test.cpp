// odam run writes assignments.json, and `odam eval --assignments` scores it as the run did: on a
// small synthetic room with exact oracle detections, every oracle detection is counted, and the
// accuracy and IDF1 the run printed are those of the file.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

using AssignmentsCli = test::CliTest;

// The first match of `pattern`'s group 1 in `text`, or "" when there is none.
std::string first_group(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : "";
}

TEST_F(AssignmentsCli, TheRunsAssignmentsScoreAsTheRunPrintedThem) {
  ASSERT_EQ(odam("synth --out " + dir().string() + " --frames 12 --seed 5 --threads 1"), 0) << err;
  const auto seq = dir() / "synth5_0000";
  const auto dets = dir() / "dets.json";
  ASSERT_EQ(odam("oracle " + seq.string() + " --out " + dets.string()), 0) << err;
  const auto run = dir() / "run";
  ASSERT_EQ(odam("run " + seq.string() + " --detections " + dets.string() +
                 " --association iou --no-optimization --min-frames 1 --overlays 0 --out " + run.string()),
            0)
      << err;
  const std::string accuracy = first_group(out, R"re(association accuracy: ([0-9.]+ \(\d+ of \d+) )re");
  const std::string idf1 = first_group(out, R"re(IDF1 ([0-9.]+) )re");
  ASSERT_NE(accuracy, "") << out;
  ASSERT_NE(idf1, "") << out;

  int known = 0;
  const auto oracle = nlohmann::json::parse(std::ifstream(dets));
  for (const auto& f : oracle["frames"])
    for (const auto& d : f["detections"]) known += d["instance"].get<int>() > 0;
  ASSERT_GT(known, 0);

  ASSERT_EQ(
      odam("eval --assignments " + (run / "assignments.json").string() + " --json " + (dir() / "a.json").string()), 0)
      << err;
  EXPECT_EQ(first_group(out, R"re(association accuracy: ([0-9.]+ \(\d+ of \d+) )re"), accuracy) << out;
  EXPECT_EQ(first_group(out, R"re(IDF1 ([0-9.]+) )re"), idf1) << out;
  const auto j = nlohmann::json::parse(std::ifstream(dir() / "a.json"))["association"];
  EXPECT_EQ(j["counted"], known);
  EXPECT_EQ(j["object_frames"], known);  // the oracle gives each object at most one box a frame
}

}  // namespace
}  // namespace odam
