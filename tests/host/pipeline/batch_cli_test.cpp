// odam batch end to end on two small synthetic rooms with oracle detections: the pooled table is
// the per-scene counts summed (each scene's own eval.json, written by odam run), shards merge to
// the same table, an interrupted batch resumes without redoing its finished scene, and bad input
// is one line and exit code 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/host/io/scan2cad_chair.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

namespace fs = std::filesystem;

nlohmann::json json_file(const fs::path& p) { return nlohmann::json::parse(std::ifstream(p)); }

class BatchCli : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fs::create_directories(dir() / "dets");
    for (const char* seed : {"5", "6"}) {
      ASSERT_EQ(odam(std::string("synth --out ") + (dir() / "root").string() + " --frames 24 --seed " + seed +
                     " --threads 1"),
                0)
          << err;
      const std::string scene = std::string("synth") + seed + "_0000";
      ASSERT_EQ(odam("oracle " + (dir() / "root" / scene).string() + " --out " +
                     (dir() / "dets" / (scene + ".json")).string()),
                0)
          << err;
    }
    list = write("val.txt", "synth5_0000\nsynth6_0000\n");
  }
  // odam batch LIST_FILE with the test's root and detections, into dir()/OUT.
  std::string batch(const fs::path& list_file, const std::string& out, const std::string& more = "") const {
    return "batch " + list_file.string() + " --root " + (dir() / "root").string() + " --detections " +
           (dir() / "dets").string() + " --overlays 0 --min-frames 3 --out " + (dir() / out).string() + more;
  }
  fs::path list;
};

// The pooled counts at each threshold.
nlohmann::json pooled_counts(const nlohmann::json& thresholds) {
  nlohmann::json out;
  for (const char* t : {"0.25", "0.5"})
    for (const char* k : {"tp", "n_pred", "n_gt"}) out[t][k] = thresholds[t]["average"][k];
  return out;
}

TEST_F(BatchCli, PoolsTheScenesAndShardsMergeToTheSameTable) {
  ASSERT_EQ(odam(batch(list, "all", " --jobs 2")), 0) << err << out;
  EXPECT_NE(out.find("2 of 2 scene(s) finished"), std::string::npos) << out;
  EXPECT_NE(out.find("pooled over 2 scene(s) with ground truth:"), std::string::npos) << out;
  const nlohmann::json pooled = json_file(dir() / "all" / "pooled.json");
  EXPECT_EQ(pooled["scored"], 2);

  // The pooled counts are the sums of what each scene's odam run scored on its own.
  std::map<std::string, std::map<std::string, int>> sums;
  for (const char* scene : {"synth5_0000", "synth6_0000"}) {
    const auto scene_eval = json_file(dir() / "all" / scene / "eval.json")["thresholds"];
    for (const char* t : {"0.25", "0.5"})
      for (const char* k : {"tp", "n_pred", "n_gt"}) sums[t][k] += scene_eval[t]["average"][k].get<int>();
    EXPECT_TRUE(fs::exists(dir() / "all" / scene / "gt.json"));
    EXPECT_TRUE(fs::exists(dir() / "all" / scene / "run.log"));
  }
  EXPECT_EQ(pooled_counts(pooled["pooled"]["thresholds"]), nlohmann::json(sums));
  EXPECT_GT(sums["0.25"]["tp"], 0);
  EXPECT_EQ(read("all/pooled.md"), out.substr(out.find("| scene |")));

  // Two shards into their own folders, merged.
  ASSERT_EQ(odam(batch(list, "s1", " --shard 1/2")), 0) << err;
  EXPECT_NE(err.find("1 scene(s) (part 1/2 of 2)"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir() / "s1" / "synth5_0000" / "map.json"));
  EXPECT_FALSE(fs::exists(dir() / "s1" / "synth6_0000"));
  EXPECT_TRUE(fs::exists(dir() / "s1" / "pooled.1-of-2.json"));
  ASSERT_EQ(odam(batch(list, "s2", " --shard 2/2")), 0) << err;
  const std::string merged = (dir() / "merged.json").string();
  ASSERT_EQ(odam("batch --merge " + (dir() / "s1").string() + " " + (dir() / "s2").string() + " --json " + merged), 0)
      << err;
  EXPECT_NE(out.find("2 batch folder(s), 2 finished scene(s)"), std::string::npos) << out;
  EXPECT_EQ(json_file(merged)["pooled"], pooled["pooled"]);

  // A scene in two merged folders, and folders run with other settings, are refused.
  EXPECT_EQ(odam("batch --merge " + (dir() / "all").string() + " " + (dir() / "s1").string()), 2);
  EXPECT_NE(err.find("scene synth5_0000 finished in both"), std::string::npos) << err;
  ASSERT_EQ(odam(batch(list, "iou_free", " --shard 2/2 --anchor none")), 0) << err;
  EXPECT_EQ(odam("batch --merge " + (dir() / "s1").string() + " " + (dir() / "iou_free").string()), 2);
  EXPECT_NE(err.find("run with other settings than"), std::string::npos) << err;
}

TEST_F(BatchCli, ResumesAfterAnInterruptionWithoutRedoingFinishedScenes) {
  const fs::path first_map = dir() / "out" / "synth5_0000" / "map.json";
  const pid_t pid = spawn_odam({"batch", list.string(), "--root", (dir() / "root").string(), "--detections",
                                (dir() / "dets").string(), "--overlays", "0", "--min-frames", "3", "--out",
                                (dir() / "out").string()});
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(first_map) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(first_map)) << read("stderr");
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << read("stderr");

  // The second scene's odam run got SIGTERM with the batch and removes its staging folder.
  const auto staging_left = [&] {
    for (const auto& e : fs::directory_iterator(dir() / "out"))
      if (e.path().filename().string().find(".odam-run.") != std::string::npos) return true;
    return false;
  };
  const auto cleanup_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (staging_left() && std::chrono::steady_clock::now() < cleanup_deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(staging_left());
  EXPECT_FALSE(fs::exists(dir() / "out" / "synth6_0000" / "map.json"));

  struct stat before = {}, after = {};
  ASSERT_EQ(stat(first_map.c_str(), &before), 0);
  ASSERT_EQ(odam(batch(list, "out")), 0) << err;
  EXPECT_NE(err.find("2 scene(s), 1 finished earlier (kept), 1 to run"), std::string::npos) << err;
  EXPECT_NE(err.find("[1/1] synth6_0000: finished"), std::string::npos) << err;
  ASSERT_EQ(stat(first_map.c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);
  EXPECT_EQ(before.st_mtim.tv_nsec, after.st_mtim.tv_nsec);
  EXPECT_EQ(before.st_mtim.tv_sec, after.st_mtim.tv_sec);
  EXPECT_NE(out.find("pooled over 2 scene(s) with ground truth:"), std::string::npos) << out;

  // Resuming with other run options would pool maps made two ways: refused.
  EXPECT_EQ(odam(batch(list, "out", " --anchor none")), 2);
  EXPECT_NE(err.find("batch.json: its scenes were run with run_options"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST_F(BatchCli, AFailedSceneIsReportedAndTheOthersStillRun) {
  fs::create_directories(dir() / "root" / "broken");
  write("dets/broken.json", "{}");
  const auto with_broken = write("with_broken.txt", "broken\nsynth5_0000\n");
  EXPECT_EQ(odam(batch(with_broken, "out")), 2);
  EXPECT_NE(err.find("broken: failed (exit 2)"), std::string::npos) << err;
  EXPECT_NE(out.find("1 of 2 scene(s) finished"), std::string::npos) << out;
  EXPECT_NE(out.find("1 scene(s) failed: broken"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir() / "out" / "synth5_0000" / "map.json"));
}

// One chair for synth5_0000 (tests/host/io/scan2cad_chair.h): with the identity alignment the
// synthetic rooms have, it lands at (1, 2, 0.5), size (0.5, 0.6, 0.9), yaw 90 degrees.
const std::string kScan2Cad = test::scan2cad_chair("synth5_0000");

TEST_F(BatchCli, Scan2CadBoxesAreEachScenesGroundTruth) {
  const auto annotations = write("full_annotations.json", kScan2Cad);
  ASSERT_EQ(odam(batch(list, "out", " --scan2cad " + annotations.string())), 0) << err;
  EXPECT_NE(err.find("no Scan2CAD entry for 1 scene(s) (synth6_0000): they run but are not scored"), std::string::npos)
      << err;
  const nlohmann::json gt = json_file(dir() / "out" / "synth5_0000" / "gt.json");
  ASSERT_EQ(gt["objects"].size(), 1u);
  const std::vector<double> center = gt["objects"][0]["center"], size = gt["objects"][0]["size"];
  const std::vector<double> want_center = {1, 2, 0.5}, want_size = {0.5, 0.6, 0.9};
  for (size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(center[a], want_center[a], 1e-6);
    EXPECT_NEAR(size[a], want_size[a], 1e-6);
  }
  EXPECT_NEAR(gt["objects"][0]["yaw"].get<double>(), 1.5707963, 1e-6);
  EXPECT_FALSE(fs::exists(dir() / "out" / "synth6_0000" / "gt.json"));
  EXPECT_TRUE(fs::exists(dir() / "out" / "synth6_0000" / "map.json"));
  EXPECT_NE(out.find("pooled over 1 scene(s) with ground truth (1 without, not scored)"), std::string::npos) << out;
  EXPECT_EQ(json_file(dir() / "out" / "pooled.json")["pooled"]["thresholds"]["0.25"]["average"]["n_gt"], 1);

  // gt-from-scan2cad --list writes the same boxes, reading the annotations once.
  ASSERT_EQ(odam("gt-from-scan2cad --annotations " + annotations.string() + " --list " + list.string() + " --root " +
                 (dir() / "root").string() + " --out " + (dir() / "gt").string()),
            0)
      << err;
  EXPECT_NE(out.find("no Scan2CAD entry for 1 scene(s) (synth6_0000): no GT written for them"), std::string::npos)
      << out;
  EXPECT_EQ(json_file(dir() / "gt" / "synth5_0000.json"), gt);
  EXPECT_FALSE(fs::exists(dir() / "gt" / "synth6_0000.json"));
}

TEST_F(BatchCli, BadInputIsOneLineAndExitTwo) {
  const auto missing = write("missing.txt", "synth5_0000\nscene0000_00\n");
  const auto escaping = write("escaping.txt", "synth5_0000\n../root\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {batch(missing, "o"), "of the 2 scenes have no folder there (scene0000_00)"},
      {batch(escaping, "o"), "escaping.txt:2: expected a scene id"},
      {batch(list, "o", " --shard 3/2"), "--shard expects K/N with 1 <= K <= N"},
      {batch(list, "o", " --jobs 0"), "--jobs expects an integer from 1 to 64"},
      {batch(list, "o", " --association nope"), "--association"},
      {"batch " + list.string() + " --out o", "--root DIR is required"},
      {"batch --merge " + dir().string(), "not an odam batch folder (no batch.json)"},
  };
  for (const auto& [args, want] : cases) {
    EXPECT_EQ(odam(args), 2) << args;
    EXPECT_NE(err.find(want), std::string::npos) << args << "\n" << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_FALSE(fs::exists(dir() / "o"));
}

}  // namespace
}  // namespace odam
