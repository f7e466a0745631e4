// odam ablate end to end on a small synthetic room, with the test suite's random detector and
// associator (their maps mean nothing; the oracle rows' inputs are exact): every ablation row is
// written, and the association accuracy of the oracle rows counts exactly the oracle detections.
#include <gtest/gtest.h>
#include <algorithm>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

class AblateCli : public test::CliTest {};

TEST_F(AblateCli, WritesEveryRowAndCountsTheOracleDetections) {
  const char* det = std::getenv("ODAM_DETECTOR_FIXTURES");
  const char* assoc = std::getenv("ODAM_ASSOCIATOR_FIXTURES");
  ASSERT_TRUE(det && assoc) << "ODAM_DETECTOR_FIXTURES / ODAM_ASSOCIATOR_FIXTURES are not set (ctest sets them)";
  ASSERT_EQ(odam("synth --out " + dir().string() + " --frames 12 --seed 8 --threads 1"), 0) << err;
  const auto seq = dir() / "synth8_0000";
  ASSERT_EQ(odam("oracle " + seq.string() + " --out " + (dir() / "oracle.json").string()), 0) << err;
  const std::string a = std::string(assoc) + "/small";
  ASSERT_EQ(odam("ablate " + seq.string() + " --out " + (dir() / "abl").string() + " --detector " + det +
                 "/tiny/detector.pth --short-side 96 --max-size 128 --associator " + a + "/associator.pth --config " +
                 a + "/config.yaml"),
            0)
      << err;
  const auto j = nlohmann::json::parse(std::ifstream(dir() / "abl" / "ablation.json"));
  ASSERT_EQ(j["variants"].size(), 13u);
  const auto oracle = nlohmann::json::parse(std::ifstream(dir() / "oracle.json"));
  int n = 0;
  for (const auto& f : oracle["frames"]) n += int(f["detections"].size());
  ASSERT_GT(n, 0);
  for (const auto& v : j["variants"]) {
    EXPECT_TRUE(v["scores"]["thresholds"].contains("0.5")) << v["name"];
    if (std::string(v["name"]).rfind("oracle", 0) == 0) {
      EXPECT_EQ(v["association_counted"], n) << v["name"];
    }
  }
  std::ifstream md(dir() / "abl" / "ablation.md");
  int rows = 0;
  for (std::string line; std::getline(md, line);) rows += line.rfind("| ", 0) == 0;
  EXPECT_EQ(rows, 2 + 13);  // the header, its rule and one row per variant
  EXPECT_TRUE(std::filesystem::exists(dir() / "abl" / "synth8_0000" / "detections.json"));
  // Each row's map is written; scoring one again gives the row's scores.
  for (const char* key : {"full", "superquadric", "ellipsoid", "no-opt", "no-prior", "free-fit", "no-floor",
                          "other-assoc", "gt-assoc", "oracle", "oracle-other", "released", "paper"})
    EXPECT_TRUE(std::filesystem::exists(dir() / "abl" / "synth8_0000" / key / "map.json")) << key;
  // The preset rows take every setting from their preset, whatever the run's.
  const auto released = nlohmann::json::parse(std::ifstream(dir() / "abl" / "synth8_0000" / "released" / "map.json"));
  EXPECT_EQ(released["meta"]["preset"], "released");
  EXPECT_EQ(released["meta"]["association"], "gnn");
  EXPECT_EQ(released["meta"]["loss"], "l1");
  const auto rescored = dir() / "oracle_eval.json";
  ASSERT_EQ(odam("eval --pred " + (dir() / "abl" / "synth8_0000" / "oracle" / "map.json").string() + " --gt " +
                 (seq / "gt" / "objects.json").string() + " --json " + rescored.string()),
            0)
      << err;
  const auto row = std::find_if(j["variants"].begin(), j["variants"].end(),
                                [](const auto& v) { return v["name"] == "oracle detections (3D IoU)"; });
  ASSERT_NE(row, j["variants"].end());
  const auto again = nlohmann::json::parse(std::ifstream(rescored));
  for (const char* t : {"0.25", "0.5"})
    EXPECT_EQ(again["thresholds"][t]["average"], (*row)["scores"]["thresholds"][t]["average"]) << t;
}

TEST_F(AblateCli, RowsPicksRowsInTableOrder) {
  const char* det = std::getenv("ODAM_DETECTOR_FIXTURES");
  ASSERT_TRUE(det) << "ODAM_DETECTOR_FIXTURES is not set (ctest sets them)";
  ASSERT_EQ(odam("synth --out " + dir().string() + " --frames 6 --seed 8 --threads 1"), 0) << err;
  const std::string common = "ablate " + (dir() / "synth8_0000").string() + " --detector " + det +
                             "/tiny/detector.pth --short-side 96 --max-size 128 --out " + (dir() / "abl").string();
  ASSERT_EQ(odam(common + " --rows oracle,gt-assoc"), 0) << err;
  const auto j = nlohmann::json::parse(std::ifstream(dir() / "abl" / "ablation.json"));
  ASSERT_EQ(j["variants"].size(), 2u);
  EXPECT_EQ(j["variants"][0]["name"], "ground-truth association");
  EXPECT_EQ(j["variants"][1]["name"], "oracle detections (3D IoU)");
  EXPECT_EQ(odam(common + " --rows full,bogus"), 2);
  EXPECT_NE(err.find("--rows: unknown row 'bogus'"), std::string::npos) << err;
}

// The ablation is staged like odam run's outputs: one that fails on its second sequence leaves the
// earlier table and the first sequence's folder as they were, and no staging folder.
TEST_F(AblateCli, AFailedAblationLeavesTheEarlierOne) {
  const char* det = std::getenv("ODAM_DETECTOR_FIXTURES");
  ASSERT_TRUE(det) << "ODAM_DETECTOR_FIXTURES is not set (ctest sets them)";
  ASSERT_EQ(odam("synth --out " + dir().string() + " --frames 4 --seed 8 --threads 1"), 0) << err;
  const auto seq = dir() / "synth8_0000", broken = dir() / "broken";
  std::filesystem::copy(seq, broken, std::filesystem::copy_options::recursive);
  std::filesystem::remove(broken / "gt" / "objects.json");
  const auto abl = dir() / "abl";
  const std::string common = "ablate " + seq.string() + " --detector " + std::string(det) +
                             "/tiny/detector.pth --short-side 96 --max-size 128 --rows no-opt --out " + abl.string();
  ASSERT_EQ(odam(common), 0) << err;
  const std::string table = read("abl/ablation.md"), map = read("abl/synth8_0000/no-opt/map.json");
  EXPECT_EQ(odam(common + " " + broken.string()), 2) << err;
  EXPECT_NE(err.find((broken / "gt" / "objects.json").string()), std::string::npos) << err;
  EXPECT_EQ(read("abl/ablation.md"), table);
  EXPECT_EQ(read("abl/synth8_0000/no-opt/map.json"), map);
  for (const auto& e : std::filesystem::directory_iterator(dir()))
    EXPECT_EQ(e.path().filename().string().find(".odam-run."), std::string::npos) << e.path();
}

// --detections DIR takes DIR/<sequence>.json in place of the detector: the full row's map is the
// map odam run makes from the same file, and a sequence without a file is one line and exit 2.
TEST_F(AblateCli, DetectionsReplaceTheDetector) {
  const char* det = std::getenv("ODAM_DETECTOR_FIXTURES");
  ASSERT_TRUE(det) << "ODAM_DETECTOR_FIXTURES is not set (ctest sets them)";
  ASSERT_EQ(odam("synth --out " + dir().string() + " --frames 8 --seed 8 --threads 1"), 0) << err;
  const auto seq = dir() / "synth8_0000", dets = dir() / "dets";
  std::filesystem::create_directories(dets);
  ASSERT_EQ(odam("oracle " + seq.string() + " --out " + (dets / "synth8_0000.json").string() +
                 " --box-px 3 --depth-bias-rel 0.1 --seed 2"),
            0)
      << err;
  const std::string common = "ablate " + seq.string() + " --detector " + std::string(det) +
                             "/tiny/detector.pth --min-frames 1 --rows full,gt-assoc --out ";
  ASSERT_EQ(odam(common + (dir() / "abl").string() + " --detections " + dets.string()), 0) << err;
  EXPECT_FALSE(std::filesystem::exists(dir() / "abl" / "synth8_0000" / "detections.json")) << "the detector ran";
  ASSERT_EQ(odam("run " + seq.string() + " --out " + (dir() / "run").string() + " --detections " +
                 (dets / "synth8_0000.json").string() + " --min-frames 1 --overlays 0"),
            0)
      << err;
  const auto ablated = nlohmann::json::parse(std::ifstream(dir() / "abl" / "synth8_0000" / "full" / "map.json"));
  const auto run = nlohmann::json::parse(std::ifstream(dir() / "run" / "map.json"));
  ASSERT_GT(run["objects"].size(), 0u);
  EXPECT_EQ(ablated["objects"], run["objects"]);
  std::filesystem::remove(dets / "synth8_0000.json");
  EXPECT_EQ(odam(common + (dir() / "abl2").string() + " --detections " + dets.string()), 2);
  EXPECT_NE(err.find("synth8_0000.json: missing (--detections DIR needs DIR/<sequence name>.json"), std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST_F(AblateCli, RowSettingsAreNotOptions) {
  EXPECT_EQ(odam("ablate x --out y --prior none"), 2);  // --association is allowed: it picks the rows' association
  EXPECT_NE(err.find("--prior is set by each ablation row"), std::string::npos) << err;
}

}  // namespace
}  // namespace odam
