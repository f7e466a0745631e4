// odam view: the page's data against map.json, the ground truth and the sequence, the frames'
// pictures found from wherever the page is written, and bad input as one line and exit code 2
// with no page left behind.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

const std::string kSample = std::string(ODAM_SOURCE_DIR) + "/assets/sample/synth1000_0000";

nlohmann::json json_file(const std::filesystem::path& p) { return nlohmann::json::parse(std::ifstream(p)); }

// The JSON of the page's <script type="application/json" id="odam-data">.
nlohmann::json page_data(const std::filesystem::path& page) {
  std::ifstream in(page);
  const std::string html{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string open = "<script type=\"application/json\" id=\"odam-data\">";
  const size_t from = html.find(open);
  if (from == std::string::npos) return nullptr;
  const size_t to = html.find("</script>", from);
  return nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
}

class ViewCli : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_EQ(odam("oracle " + kSample + " --max-frames 60 --out " + (dir() / "dets.json").string()), 0) << err;
    run = dir() / "run";
    ASSERT_EQ(odam("run " + kSample + " --max-frames 60 --min-frames 10 --detections " +
                   (dir() / "dets.json").string() + " --overlays 20 --out " + run.string()),
              0)
        << err;
  }
  std::filesystem::path run;
};

TEST_F(ViewCli, PageHoldsTheMapTheGroundTruthAndTheCameraPath) {
  const auto page = dir() / "pages" / "sub" / "view.html";
  ASSERT_EQ(odam("view " + (run / "map.json").string() + " --seq " + kSample + " --out " + page.string()), 0) << err;
  const auto data = page_data(page);
  const auto map = json_file(run / "map.json");
  ASSERT_EQ(data["objects"].size(), map["objects"].size());
  ASSERT_GT(map["objects"].size(), 0u);
  for (size_t i = 0; i < map["objects"].size(); ++i) {
    EXPECT_EQ(data["objects"][i]["id"], map["objects"][i]["id"]);
    EXPECT_EQ(data["objects"][i]["observations"], map["objects"][i]["observations"]);
    // Every object's surface: a position per mesh vertex, indexed by the shared triangles.
    EXPECT_EQ(data["objects"][i]["positions"].size() % 3, 0u);
  }
  EXPECT_EQ(data["ground_truth"].size(), json_file(kSample + "/gt/objects.json")["objects"].size());
  EXPECT_EQ(data["evaluation"], json_file(run / "eval.json"));
  // The whole sequence makes up the path; frames 0, 20, 40 have overlays and get frustums.
  ASSERT_EQ(data["frames"].size(), 150u);
  size_t frustums = 0;
  for (const auto& f : data["frames"]) {
    const bool overlay = f["id"].get<int>() < 60 && f["id"].get<int>() % 20 == 0;
    EXPECT_EQ(f["frustum"], overlay) << f["id"];
    frustums += f["frustum"].get<bool>();
    const std::string image = f["image"];
    EXPECT_EQ(image.find("overlays/") != std::string::npos, overlay) << image;
    EXPECT_TRUE(std::filesystem::is_regular_file(page.parent_path() / image)) << image;
  }
  EXPECT_EQ(frustums, 3u);
}

TEST_F(ViewCli, GroundTruthFromGtAndNoPathWithoutSeq) {
  ASSERT_EQ(odam("view " + (run / "map.json").string() + " --gt " + kSample + "/gt/objects.json --out " +
                 (dir() / "v.html").string()),
            0)
      << err;
  const auto data = page_data(dir() / "v.html");
  EXPECT_EQ(data["frames"].size(), 0u);
  EXPECT_TRUE(data["camera"].is_null());
  EXPECT_EQ(data["ground_truth"].size(), 6u);
  ASSERT_EQ(odam("view " + (run / "map.json").string() + " --out " + (dir() / "bare.html").string()), 0) << err;
  EXPECT_EQ(page_data(dir() / "bare.html")["ground_truth"].size(), 0u);
  EXPECT_TRUE(page_data(dir() / "bare.html")["evaluation"].is_null());
}

TEST_F(ViewCli, BadInputIsOneLineAndExitTwo) {
  const auto out = dir() / "bad.html";
  auto map = json_file(run / "map.json");
  map["objects"][0]["axes"] = {1, 2};
  std::ofstream(dir() / "short_axes.json") << map.dump();
  std::ofstream(dir() / "gt_bad.json")
      << R"({"objects": [{"class": "chair", "center": [0, 0], "size": [1, 1, 1], "yaw": 0}]})";
  const struct {
    std::string args, message;
  } cases[] = {
      {(dir() / "missing.json").string() + " --out " + out.string(), "missing.json"},
      {(dir() / "short_axes.json").string() + " --out " + out.string(),
       "short_axes.json: objects[0].axes: expected 3 numbers"},
      {(run / "map.json").string(), "--out FILE is required"},
      {(run / "map.json").string() + " --out " + dir().string(), "is a folder, expected a file name"},
      {(run / "map.json").string() + " --gt " + (dir() / "gt_bad.json").string() + " --out " + out.string(),
       "gt_bad.json: objects[0].center: expected 3 numbers"},
      {(run / "map.json").string() + " --seq " + (dir() / "no_seq").string() + " --out " + out.string(), "no_seq"},
      {"--out " + out.string(), "expected one map file"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(odam("view " + c.args), 2) << c.args;
    EXPECT_NE(err.find(c.message), std::string::npos) << c.args << ": " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace odam
