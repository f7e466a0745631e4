// Issue 22's reproductions: sizes, counts and coordinates from input that once ran for minutes or
// reached the back-end, and --out paths that ended in an internal error. Each bad input exits
// with 2 and one line "odam <verb>: ..." on stderr, and leaves no output behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

namespace fs = std::filesystem;

class LimitsCli : public test::CliTest {
 protected:
  void expect_refused(const std::string& verb, const std::string& args, const std::string& what) {
    SCOPED_TRACE(verb + " " + args);
    EXPECT_EQ(odam(verb + " " + args), 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("odam " + verb + ": ", 0), 0u) << err;
    EXPECT_NE(err.find(what), std::string::npos) << err;
  }
  static std::string asset(const std::string& name) { return std::string(ODAM_SOURCE_DIR) + "/assets/" + name; }
  static std::string sample() { return asset("sample/synth1000_0000"); }
  // The sample's first frames as the oracle sees them, with detection 0 of frame 0 edited.
  fs::path detections_with(const std::string& key, const nlohmann::json& value) {
    const fs::path clean = dir() / "clean.json";
    EXPECT_EQ(odam("oracle " + sample() + " --max-frames 2 --out " + clean.string()), 0) << err;
    nlohmann::json d = nlohmann::json::parse(std::ifstream(clean));
    d["frames"][0]["detections"][0][key] = value;
    return write("edited.json", d.dump());
  }
};

TEST_F(LimitsCli, CountsThatWouldRunForHoursAreRefused) {
  const std::string image = " --image " + sample() + "/color/0.jpg";
  expect_refused("profile", "--weights " + asset("detector.pth") + image + " --repeat 1000000000",
                 "--repeat expects an integer from 1 to 1000, got 1000000000");
  expect_refused("bench", "kernels --repeat 1001", "--repeat expects an integer from 1 to 1000, got 1001");
  expect_refused("demo", "--repeat 5000", "--repeat expects an integer from 1 to 1000, got 5000");
  const std::string out = " --out " + (dir() / "s").string();
  expect_refused("synth", out + " --frames 100001", "--frames expects an integer from 1 to 100000, got 100001");
  expect_refused("synth", out + " --scenes 100001", "--scenes expects an integer from 1 to 100000, got 100001");
  expect_refused("synth", out + " --resolution 5000x480", "--resolution expects WIDTHxHEIGHT (16..4096 each");
  EXPECT_FALSE(fs::exists(dir() / "s"));

  const fs::path config = write("config.yaml", "sinkhorn_iterations: 1000000\n");
  expect_refused(
      "associate",
      "--weights " + asset("associator.pth") + " --config " + config.string() + " --input x.json --raw y.json",
      config.string() + ": sinkhorn_iterations 1000000 is more than 1000 (the released config uses 100)");
  EXPECT_FALSE(fs::exists(dir() / "y.json"));
}

// A pose 1e12 m away made odam run optimise and draw an object there; it is now skipped with a
// warning, and the map is the same as without that frame.
TEST_F(LimitsCli, AFarPoseIsSkippedWithAWarning) {
  const fs::path seq = dir() / "seq";
  fs::copy(sample(), seq, fs::copy_options::recursive);
  std::ofstream(seq / "pose" / "1.txt") << "1 0 0 1e12\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
  ASSERT_EQ(odam("oracle " + seq.string() + " --max-frames 3 --out " + (dir() / "d.json").string()), 0) << err;
  EXPECT_NE(out.find("3 of 150 frames (0 skipped: inf/NaN pose)"), std::string::npos) << out;
  EXPECT_NE(out.find("warning: skipped 1 pose(s) farther than 1e5 m from the origin, the first " +
                     (seq / "pose" / "1.txt").string()),
            std::string::npos)
      << out;
  const nlohmann::json d = nlohmann::json::parse(std::ifstream(dir() / "d.json"));
  ASSERT_EQ(d["frames"].size(), 3u);
  EXPECT_EQ(d["frames"][1]["frame"], 2);  // frame 1 is not among them
}

TEST_F(LimitsCli, CoordinatesBeyondTheLimitsNameTheirField) {
  const std::string run = sample() + " --out " + (dir() / "o").string() + " --detections ";
  fs::path bad = detections_with("center", {0, 0, 1e12});
  expect_refused("run", run + bad.string(),
                 bad.string() + ": frames[0].detections[0].center: expected 3 numbers within +-100000 m, got [0,0,");
  bad = detections_with("size", {1e4, 1, 1});
  expect_refused("run", run + bad.string(), "frames[0].detections[0].size: expected 3 numbers within +-1000 m");
  bad = detections_with("box", {0, 0, 1e7, 10});
  expect_refused("run", run + bad.string(), "frames[0].detections[0].box: expected 4 numbers within +-1e+06 px");
  EXPECT_FALSE(fs::exists(dir() / "o"));

  const nlohmann::json view = {{"T_wc", {{1, 0, 0, 2e5}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}},
                               {"box", {10, 10, 50, 50}}};
  const nlohmann::json init = {{"center", {0, 0, 3}}, {"size", {1, 1, 1}}, {"yaw", 0}};
  const fs::path obs =
      write("obs.json", nlohmann::json{{"K", {{500, 0, 320}, {0, 500, 240}, {0, 0, 1}}},
                                       {"width", 640},
                                       {"height", 480},
                                       {"objects", {{{"class", "chair"}, {"init", init}, {"observations", {view}}}}}}
                            .dump());
  expect_refused("fit", "--input " + obs.string(),
                 "objects[0].observations[0].T_wc: expected a camera within 1e5 m of the origin");

  const fs::path map = write("map.json", R"({"objects": [{"class": "chair", "box": {"center": [0, 0, -3e5],
    "size": [1, 1, 1], "yaw": 0}}]})");
  expect_refused("eval", "--pred " + map.string() + " --gt " + sample() + "/gt/objects.json",
                 map.string() + ": objects[0].box.center: expected 3 numbers within +-100000 m");
}

// A JSON input is refused from its size before it is read: parsed, 256 MiB would take gigabytes.
TEST_F(LimitsCli, AHugeJsonFileIsRefusedFromItsSize) {
  const fs::path huge = dir() / "huge.json";
  std::ofstream(huge) << "{}";
  fs::resize_file(huge, (std::uintmax_t(256) << 20) + 1);  // sparse: no disk is written
  expect_refused("fit", "--input " + huge.string(),
                 huge.string() + ": 256 MiB, more than the limit of 256 MiB for a JSON input");
}

// --out that cannot be written, for every verb that writes one: the path in the line, exit 2,
// and nothing written anywhere.
TEST_F(LimitsCli, UnusableOutIsRefusedForEveryVerb) {
  const fs::path file = write("afile", "x");
  const std::string map = write("map.json", R"({"objects": []})").string(), image = sample() + "/color/0.jpg";
  const fs::path dets = dir() / "dets.json";
  ASSERT_EQ(odam("oracle " + sample() + " --max-frames 2 --out " + dets.string()), 0) << err;
  const std::vector<std::pair<std::string, std::string>> verbs = {
      {"oracle", sample() + " --max-frames 2 --out"},
      {"detect", "--weights " + asset("detector.pth") + " --image " + image + " --json"},
      {"eval", "--pred " + map + " --gt " + sample() + "/gt/objects.json --json"},
      {"view", map + " --out"},
      {"synth", "--frames 2 --out"},
      {"run", sample() + " --detections " + dets.string() + " --max-frames 2 --out"},
      {"ablate", sample() + " --max-frames 2 --rows no-opt --out"},
  };
  for (const auto& [verb, args] : verbs)
    for (const fs::path& out : {file / "x.json", fs::path("/proc/odam-test/x.json")}) {
      expect_refused(verb, args + " " + out.string(), out.parent_path().string());
      EXPECT_EQ(fs::file_size(file), 1u);
    }
  for (const auto& entry : fs::directory_iterator(dir()))
    EXPECT_TRUE(entry.path().filename().string().find(".tmp.") == std::string::npos &&
                entry.path().filename().string().find(".odam-run.") == std::string::npos)
        << entry.path();
}

}  // namespace
}  // namespace odam
