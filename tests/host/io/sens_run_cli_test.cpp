// odam run on a ScanNet .sens: the file (and a folder holding it) against SensReader's export of
// it, both written by tests/host/io/make_sens.py from the bundled sample. The detector sees the
// same pixels and the map is the same.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

nlohmann::json json_file(const std::filesystem::path& p) { return nlohmann::json::parse(std::ifstream(p)); }

class SensRun : public test::CliTest {};

TEST_F(SensRun, SameDetectionsAndMapAsTheExport) {
  const auto scene = dir() / "scans" / "synth1000_0000", exported = dir() / "export" / "synth1000_0000";
  std::filesystem::create_directories(scene);
  const std::string make = "/usr/bin/python3 " + std::string(ODAM_SOURCE_DIR) + "/tests/host/io/make_sens.py " +
                           std::string(ODAM_SOURCE_DIR) + "/assets/sample/synth1000_0000 " +
                           (scene / "synth1000_0000.sens").string() + " --export " + exported.string();
  ASSERT_EQ(std::system(make.c_str()), 0) << make;
  const std::string common = " --max-frames 12 --min-frames 3 --overlays 0 --out ";
  ASSERT_EQ(odam("run " + exported.string() + common + (dir() / "from_export").string()), 0) << err;
  ASSERT_EQ(odam("run " + (scene / "synth1000_0000.sens").string() + common + (dir() / "from_sens").string()), 0)
      << err;
  EXPECT_NE(err.find("synth1000_0000: 12 of 150 frames"), std::string::npos) << err;
  ASSERT_EQ(odam("run " + scene.string() + common + (dir() / "from_folder").string()), 0) << err;

  // The maps and their settings; meta.run says when and by which process, so it differs.
  auto reference = json_file(dir() / "from_export" / "map.json");
  ASSERT_GT(reference["objects"].size(), 0u);
  reference["meta"].erase("run");
  for (const char* run : {"from_sens", "from_folder"}) {
    auto map = json_file(dir() / run / "map.json");
    map["meta"].erase("run");
    EXPECT_EQ(map, reference) << run;
    EXPECT_EQ(json_file(dir() / run / "detections.json")["frames"],
              json_file(dir() / "from_export" / "detections.json")["frames"])
        << run;
  }
}

TEST_F(SensRun, BrokenSensIsOneLineAndExitTwo) {
  std::ofstream(dir() / "short.sens") << "odam";
  EXPECT_EQ(odam("run " + (dir() / "short.sens").string() + " --out " + (dir() / "o").string()), 2);
  EXPECT_NE(err.find("short.sens: .sens version"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(std::filesystem::exists(dir() / "o" / "map.json"));
}

}  // namespace
}  // namespace odam
