// odam run's output folder is one consistent set (issue 26, cases 5, 7 and 8): a run that fails,
// or is interrupted, leaves no file of its own and the earlier set as it was; a second run into
// the same folder replaces the first one's whole set; an unusable --out fails before any frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

namespace fs = std::filesystem;

class RunOutputs : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // The sample's first 8 frames, with detections made from its ground truth.
    const fs::path sample = fs::path(ODAM_SOURCE_DIR) / "assets/sample/synth1000_0000";
    seq = dir() / "seq";
    dets = dir() / "dets.json";
    for (const char* sub : {"color", "pose", "gt/instances"}) fs::create_directories(seq / sub);
    fs::copy(sample / "intrinsic", seq / "intrinsic", fs::copy_options::recursive);
    fs::copy_file(sample / "gt/objects.json", seq / "gt/objects.json");
    for (int f = 0; f < 8; ++f) {
      const std::string stem = std::to_string(f);
      fs::copy_file(sample / "color" / (stem + ".jpg"), seq / "color" / (stem + ".jpg"));
      fs::copy_file(sample / "pose" / (stem + ".txt"), seq / "pose" / (stem + ".txt"));
      fs::copy_file(sample / "gt/instances" / (stem + ".png"), seq / "gt/instances" / (stem + ".png"));
    }
    ASSERT_EQ(odam("oracle " + seq.string() + " --out " + dets.string()), 0) << err;
  }
  std::string run_args(const fs::path& out, const std::string& extra = "") const {
    return "run " + seq.string() + " --detections " + dets.string() + " --out " + out.string() + " " + extra;
  }
  static std::vector<std::string> names(const fs::path& d) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  // No staging folder or temporary beside or in `out`.
  void expect_no_temporaries(const fs::path& out) {
    for (const fs::path& d : {out.parent_path(), out})
      if (fs::is_directory(d))
        for (const auto& e : fs::recursive_directory_iterator(d)) {
          const std::string name = e.path().filename().string();
          EXPECT_EQ(name.find(".odam-run."), std::string::npos) << e.path();
          EXPECT_EQ(name.find(".tmp."), std::string::npos) << e.path();
        }
  }
  nlohmann::json meta(const fs::path& out) { return nlohmann::json::parse(std::ifstream(out / "map.json"))["meta"]; }

  fs::path seq, dets;  // in dir(), which SetUp makes: a member initialiser would see it empty
};

TEST_F(RunOutputs, SecondRunReplacesTheWholeSet) {
  const fs::path out = dir() / "out";
  ASSERT_EQ(odam(run_args(out, "--profile")), 0) << err;
  EXPECT_EQ(names(out / "overlays").size(), 8u);
  ASSERT_TRUE(fs::exists(out / "profile.json"));
  const std::string first = meta(out)["run"];
  std::ofstream(out / "notes.txt") << "mine\n";      // not odam's: left alone
  std::ofstream(out / "map.json.tmp.12345") << "{";  // a killed run's temporary: removed

  ASSERT_EQ(odam(run_args(out, "--max-frames 3")), 0) << err;
  EXPECT_EQ(names(out / "overlays"), (std::vector<std::string>{"0.jpg", "1.jpg", "2.jpg"}));
  EXPECT_FALSE(fs::exists(out / "profile.json"));  // the first run's, not this one's
  EXPECT_TRUE(fs::exists(out / "eval.json"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_EQ(meta(out)["frames"], 3);
  EXPECT_NE(meta(out)["run"], first);
  EXPECT_NE(first.find(" pid "), std::string::npos) << first;
  expect_no_temporaries(out);

  ASSERT_EQ(odam(run_args(out, "--overlays 0")), 0) << err;
  EXPECT_FALSE(fs::exists(out / "overlays"));
}

TEST_F(RunOutputs, FailedRunLeavesNothingOfItsOwn) {
  // A frame whose header is fine but whose data is not: found only when its overlay is drawn,
  // after the map is made.
  const fs::path out = dir() / "out";
  ASSERT_EQ(odam(run_args(out)), 0) << err;
  const std::string before = meta(out)["run"];
  fs::remove(seq / "color/4.jpg");
  cv::Mat noise(240, 320, CV_8UC3);
  cv::randu(noise, 0, 255);
  cv::imwrite((seq / "color/4.png").string(), noise);
  std::string png = read("seq/color/4.png");
  for (size_t i = 200; i < 220; ++i) png[i] = char(~png[i]);  // inside IDAT: its CRC fails
  std::ofstream(seq / "color/4.png", std::ios::binary) << png;
  EXPECT_EQ(odam(run_args(out)), 2);
  // (libpng says why on stderr too, before odam's line.)
  EXPECT_NE(err.find("odam run: " + (seq / "color/4.png").string() + ": not an image OpenCV can decode\n"),
            std::string::npos)
      << err;
  EXPECT_EQ(meta(out)["run"], before);  // the earlier set, untouched
  EXPECT_EQ(names(out / "overlays").size(), 8u);
  expect_no_temporaries(out);
  // Into a new folder: none appears.
  EXPECT_EQ(odam(run_args(dir() / "new")), 2);
  EXPECT_FALSE(fs::exists(dir() / "new"));
  expect_no_temporaries(dir() / "new");

  // Case 7 as the issue gives it: a frame that is no image is refused before the first frame.
  fs::remove(seq / "color/4.png");
  std::ofstream(seq / "color/4.jpg") << "x\n";
  EXPECT_EQ(odam(run_args(dir() / "new")), 2);
  EXPECT_EQ(err, "odam run: " + (seq / "color/4.jpg").string() + ": not a PNG or JPEG image\n");
  EXPECT_FALSE(fs::exists(dir() / "new"));
}

TEST_F(RunOutputs, UnusableOutFailsBeforeTheFirstFrame) {
  std::ofstream(dir() / "file") << "x";
  const std::string file = (dir() / "file").string();
  for (const auto& [out, why] : std::vector<std::pair<std::string, std::string>>{
           {file, file + ": is a file, expected a folder for the outputs"},
           {file + "/below", file + "/below: cannot make the output folder: Not a directory"},
           {"''", "the output folder is an empty path, expected a folder to write into"}}) {
    EXPECT_EQ(odam("run " + seq.string() + " --detections " + dets.string() + " --out " + out), 2) << out;
    EXPECT_EQ(err, "odam run: " + why + "\n");  // one line, and no progress: no frame was run
  }
}

// A SIGTERM or SIGINT in the middle of a run removes its staging folder and leaves the previous
// run's map.json as it was; the process still ends by the signal.
TEST_F(RunOutputs, InterruptRemovesTheTemporariesAndKeepsThePreviousMap) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path out = dir() / ("out" + std::to_string(sig));
    ASSERT_EQ(odam(run_args(out, "--overlays 0")), 0) << err;
    const std::string previous = read(fs::relative(out / "map.json", dir()).string());
    ASSERT_NE(previous.find("\"objects\""), std::string::npos);
    const std::vector<std::string> files = names(out);
    // The detector on lavapipe takes seconds per frame: the signal comes during the frames.
    const pid_t pid = spawn_odam({"run", seq.string(), "--out", out.string(), "--overlays", "0"});
    ASSERT_GT(pid, 0);
    const fs::path staging = dir() / ("." + out.filename().string() + ".odam-run." + std::to_string(pid));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(staging) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_TRUE(fs::exists(staging));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status << " " << read("stderr");
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_EQ(read(fs::relative(out / "map.json", dir()).string()), previous);
    EXPECT_EQ(names(out), files);
  }
}

}  // namespace
}  // namespace odam
