// odam batch's folder: the settings record, what counts as finished, and the pooled scores,
// which match each scene on its own (the released evaluation's per-scene loop).
#include "host/pipeline/batch_folder.h"

#include <gtest/gtest.h>

#include "host/core/error.h"
#include "tests/support/scratch_dir.h"

namespace odam::pipeline {
namespace {

class BatchFolderTest : public test::ScratchDirTest {
 protected:
  // A finished scene: map.json with `objects`, and gt.json with `gt` unless it is null.
  void scene(const std::string& id, const std::string& objects, const char* gt) {
    std::filesystem::create_directories(dir() / "b" / id);
    write("b/" + id + "/map.json", "{\"objects\": [" + objects + "]}");
    if (gt) write("b/" + id + "/gt.json", std::string("{\"objects\": [") + gt + "]}");
  }
};

constexpr const char* kChairAtOrigin =
    R"({"class": "chair", "box": {"center": [0, 0, 0.5], "size": [0.5, 0.5, 1], "yaw": 0}})";
constexpr const char* kGtChairAtOrigin =
    R"({"class": "chair", "center": [0, 0, 0.5], "size": [0.5, 0.5, 1], "yaw": 0})";
constexpr const char* kGtChairElsewhere =
    R"({"class": "chair", "center": [3, 0, 0.5], "size": [0.5, 0.5, 1], "yaw": 0})";

TEST_F(BatchFolderTest, PoolsScenesWithoutMatchingAcrossThem) {
  // Scene b's chair lies where scene a's ground truth is: pooled over one frame it would be a TP.
  scene("a", kChairAtOrigin, kGtChairAtOrigin);
  scene("b", kChairAtOrigin, kGtChairElsewhere);
  scene("c", std::string(kChairAtOrigin) + "," + kChairAtOrigin, nullptr);  // no ground truth: not scored
  const BatchFolder folder(dir() / "b");
  EXPECT_EQ(folder.finished_scenes(), (std::vector<std::string>{"a", "b", "c"}));
  const BatchScores s = score_scenes({folder.scene("a"), folder.scene("b"), folder.scene("c")});
  EXPECT_EQ(s.scored, 2u);
  ASSERT_EQ(s.pooled.size(), 2u);
  for (const auto& e : s.pooled) {
    EXPECT_EQ(e.average.tp, 1);
    EXPECT_EQ(e.average.n_pred, 2);
    EXPECT_EQ(e.average.n_gt, 2);
    EXPECT_DOUBLE_EQ(e.average.precision(), 0.5);
  }
  ASSERT_EQ(s.scenes.size(), 3u);
  EXPECT_EQ(s.scenes[0].evaluation[0].average.tp, 1);
  EXPECT_EQ(s.scenes[1].evaluation[0].average.tp, 0);
  EXPECT_FALSE(s.scenes[2].gt_boxes);
  EXPECT_EQ(s.scenes[2].objects, 2u);
  const std::string table = format_scores(s);
  EXPECT_NE(table.find("| b | 1 | 1 | 0.0 | 0.0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| c | 2 | - | - | - |"), std::string::npos) << table;
  EXPECT_NE(table.find("pooled over 2 scene(s) with ground truth (1 without, not scored)"), std::string::npos);
}

TEST_F(BatchFolderTest, AFolderWithoutMapJsonIsNotFinished) {
  std::filesystem::create_directories(dir() / "b" / "cut");
  write("b/cut/run.log", "odam run: interrupted\n");
  const BatchFolder folder(dir() / "b");
  EXPECT_FALSE(folder.finished("cut"));
  EXPECT_TRUE(folder.finished_scenes().empty());
}

TEST_F(BatchFolderTest, ClaimRecordsSettingsAndRefusesOthers) {
  const BatchFolder folder(dir() / "new" / "batch");
  const nlohmann::json settings = {{"run_options", {"--association", "iou"}}, {"ground_truth", "Scan2CAD"}};
  folder.claim(settings);
  EXPECT_EQ(folder.settings(), settings);
  folder.claim(settings);  // a resumed batch
  try {
    folder.claim({{"run_options", {"--association", "gnn"}}, {"ground_truth", "Scan2CAD"}});
    ADD_FAILURE() << "other run options were accepted";
  } catch (const Error& e) {
    EXPECT_NE(
        std::string(e.what()).find("batch.json: its scenes were run with run_options [\"--association\",\"iou\"]"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(BatchFolder(dir()).settings(), Error);  // not a batch folder
}

}  // namespace
}  // namespace odam::pipeline
