// odam run end to end on a small synthetic room (odam synth) with exact oracle detections
// (odam oracle): the outputs appear, the printed scores come from the scene's ground truth, and
// bad input gives one line and exit code 2.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

class RunCli : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_EQ(odam("synth --out " + dir().string() + " --frames 30 --seed 5 --threads 1"), 0) << err;
    seq = dir() / "synth5_0000";
    ASSERT_EQ(odam("oracle " + seq.string() + " --out " + (dir() / "dets.json").string()), 0) << err;
  }
  nlohmann::json json(const std::filesystem::path& p) { return nlohmann::json::parse(std::ifstream(p)); }
  std::filesystem::path seq;
};

TEST_F(RunCli, ExactDetectionsWithoutOptimisationRecoverTheRoom) {
  // The average of exact camera-frame boxes taken back to the world is the ground-truth box, so
  // every object seen well enough to be kept scores at IoU 0.5; objects the oracle never sees
  // (too small, out of view) are the only misses. Every object is kept (--min-frames 1) on this
  // 30-frame room.
  const auto out_dir = dir() / "out";
  ASSERT_EQ(odam("run " + seq.string() + " --detections " + (dir() / "dets.json").string() +
                 " --association iou --no-optimization --min-frames 1 --out " + out_dir.string()),
            0)
      << err;
  for (const char* f :
       {"map.json", "objects.ply", "topdown.png", "detections.json", "overlays/0.jpg", "overlays/29.jpg"})
    EXPECT_TRUE(std::filesystem::exists(out_dir / f)) << f;
  const auto map = json(out_dir / "map.json");
  const auto gt = json(seq / "gt" / "objects.json");
  ASSERT_GT(map["objects"].size(), 0u);
  EXPECT_LE(map["objects"].size(), gt["objects"].size());
  EXPECT_NE(out.find("IoU > 0.5"), std::string::npos) << out;
  EXPECT_NE(out.find("association accuracy: 1.000"), std::string::npos) << out;
  // Every mapped object is a true positive at IoU 0.5.
  const auto scores = json(out_dir / "eval.json")["thresholds"]["0.5"]["average"];
  EXPECT_EQ(scores["tp"], map["objects"].size());
  EXPECT_DOUBLE_EQ(scores["precision"].get<double>(), 1.0);
}

TEST_F(RunCli, MinFramesKeepsExactlyTheObjectsSeenOftenEnough) {
  const std::string common = "run " + seq.string() + " --detections " + (dir() / "dets.json").string() +
                             " --association iou --no-optimization --overlays 0 --min-frames ";
  ASSERT_EQ(odam(common + "1 --out " + (dir() / "all").string()), 0) << err;
  ASSERT_EQ(odam(common + "20 --out " + (dir() / "some").string()), 0) << err;
  const auto all = json(dir() / "all" / "map.json"), some = json(dir() / "some" / "map.json");
  EXPECT_EQ(some["meta"]["min_frames"], 20);
  size_t often = 0;
  for (const auto& o : all["objects"]) often += o["observations"].size() >= 20;
  ASSERT_GT(often, 0u);
  ASSERT_LT(often, all["objects"].size());  // the limit leaves something out on this room
  EXPECT_EQ(some["objects"].size(), often);
  for (const auto& o : some["objects"]) EXPECT_GE(o["observations"].size(), 20u);
}

TEST_F(RunCli, BundledModelsRunOnTheBundledSample) {
  // The quick start's main job, shortened: the default detector and associator from assets/ on
  // the sample's first frames, every output written, the scores printed from its ground truth.
  const auto out_dir = dir() / "sample";
  ASSERT_EQ(odam("run " + std::string(ODAM_SOURCE_DIR) +
                 "/assets/sample/synth1000_0000 --max-frames 12 --overlays 6 --out " + out_dir.string()),
            0)
      << err;
  for (const char* f : {"map.json", "objects.ply", "topdown.png", "eval.json", "overlays/0.jpg"})
    EXPECT_TRUE(std::filesystem::exists(out_dir / f)) << f;
  EXPECT_NE(err.find("detector: ResNet-18-DC5"), std::string::npos) << err;  // run 7, dilated
  EXPECT_NE(out.find("IoU > 0.25"), std::string::npos) << out;
  // odam run's defaults with the bundled models (docs/pipeline.md, docs/backend.md).
  const auto meta = json(out_dir / "map.json")["meta"];
  EXPECT_EQ(meta["preset"], "odam");
  EXPECT_EQ(meta["association"], "iou");
  EXPECT_EQ(meta["gnn_checks"], true);  // used when --association gnn
  EXPECT_FALSE(meta.contains("gnn"));   // the GNN's counts: none ran
  EXPECT_EQ(meta["representation"], "cuboid");
  EXPECT_EQ(meta["min_frames"], 30);
  EXPECT_EQ(meta["min_seen_share"], 0.0);  // off
  EXPECT_EQ(meta["floor"], "estimate");
}

TEST_F(RunCli, ReleasedPresetRunsTheBundledSampleWithTheReleasedSettings) {
  // The released code's pipeline, setting for setting (host/pipeline/preset.h), on the sample's
  // first frames; --help lists the same settings, and a flag overrides one of them.
  const std::string sample = std::string(ODAM_SOURCE_DIR) + "/assets/sample/synth1000_0000";
  ASSERT_EQ(odam("run " + sample + " --preset released --max-frames 8 --overlays 0 --out " + (dir() / "rel").string()),
            0)
      << err;
  EXPECT_NE(out.find("preset released"), std::string::npos) << out;
  const auto meta = json(dir() / "rel" / "map.json")["meta"];
  EXPECT_EQ(meta["preset"], "released");
  EXPECT_EQ(meta["association"], "gnn");
  EXPECT_EQ(meta["track_box"], "released mean");
  EXPECT_EQ(meta["gnn_checks"], false);
  // The released rule alone: the GNN's own attachments, none refused or made by 3D IoU.
  EXPECT_GT(meta["gnn"]["attached"].get<int>(), 0);
  EXPECT_EQ(meta["gnn"]["gate_refused"], 0);
  EXPECT_EQ(meta["gnn"]["iou_attached"], 0);
  EXPECT_EQ(meta["online_refits"], false);
  EXPECT_EQ(meta["representation"], "superquadric");
  EXPECT_EQ(meta["loss"], "l1");
  EXPECT_EQ(meta["prior"], "released");
  EXPECT_EQ(meta["anchor"], "none");
  EXPECT_EQ(meta["min_views"], 10);
  EXPECT_EQ(meta["floor"], "none");
  EXPECT_EQ(meta["min_frames"], 1);
  ASSERT_EQ(odam("run --preset released --help"), 0) << err;
  for (const char* line : {"  preset: released\n", "  association: gnn\n", "  loss: l1\n", "  min_frames: 1\n"})
    EXPECT_NE(out.find(line), std::string::npos) << line << out;
  ASSERT_EQ(odam("run --preset released --association iou --help"), 0) << err;
  EXPECT_NE(out.find("  association: iou\n"), std::string::npos) << out;
  ASSERT_EQ(odam("run --preset released --gnn-checks on --help"), 0) << err;
  EXPECT_NE(out.find("  gnn_checks: true\n"), std::string::npos) << out;
  EXPECT_EQ(odam("run " + sample + " --gnn-checks maybe --out " + (dir() / "x").string()), 2);
  EXPECT_NE(err.find("--gnn-checks expects on or off, got 'maybe'"), std::string::npos) << err;
  EXPECT_EQ(odam("run " + sample + " --preset authors --out " + (dir() / "x").string()), 2);
  EXPECT_NE(err.find("--preset expects released, paper or odam, got 'authors'"), std::string::npos) << err;
}

TEST_F(RunCli, BadInputIsOneLineAndExitTwo) {
  const std::string dets = " --detections " + (dir() / "dets.json").string();
  EXPECT_EQ(odam("run " + (dir() / "missing").string() + " --out " + (dir() / "o").string() + dets), 2);
  EXPECT_NE(err.find("missing"), std::string::npos) << err;
  EXPECT_EQ(odam("run " + seq.string() + dets), 2);
  EXPECT_NE(err.find("--out DIR is required"), std::string::npos) << err;
  EXPECT_EQ(odam("run " + seq.string() + dets + " --out " + (dir() / "o").string() + " --representation blob"), 2);
  EXPECT_NE(err.find("blob"), std::string::npos) << err;
  EXPECT_EQ(odam("run " + seq.string() + dets + " --out " + (dir() / "o").string() + " --floor wall"), 2);
  EXPECT_NE(err.find("--floor: 'wall', expected estimate or none"), std::string::npos) << err;
  EXPECT_EQ(odam("run " + seq.string() + dets + " --out " + (dir() / "o").string() + " --min-seen-share 1.5"), 2);
  EXPECT_NE(err.find("--min-seen-share expects a share of frames in 0..1, got '1.5'"), std::string::npos) << err;
  EXPECT_EQ(odam("run " + seq.string() + dets + " --out " + (dir() / "o").string() + " --gt x.json --no-gt"), 2);
  EXPECT_NE(err.find("--gt and --no-gt exclude each other"), std::string::npos) << err;
  EXPECT_EQ(odam("run " + seq.string() + dets + " --out " + (dir() / "o").string() + " --gt " +
                 (dir() / "none.json").string()),
            2);
  EXPECT_NE(err.find("none.json"), std::string::npos) << err;
  // A detections file made for other frames' size.
  auto j = json(dir() / "dets.json");
  j["width"] = 640;
  std::ofstream(dir() / "wide.json") << j.dump();
  EXPECT_EQ(odam("run " + seq.string() + " --detections " + (dir() / "wide.json").string() +
                 " --association iou --out " + (dir() / "o").string()),
            2);
  EXPECT_NE(err.find("wide.json: boxes are for 640x240"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 2) << err;  // the sequence summary, then the error
  EXPECT_FALSE(std::filesystem::exists(dir() / "o" / "map.json"));
}

}  // namespace
}  // namespace odam
