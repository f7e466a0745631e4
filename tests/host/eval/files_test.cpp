// Reading map.json and GT.json, their one-line errors, and the result JSON.
#include "host/eval/files.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "host/core/error.h"
#include "tests/support/scratch_dir.h"

namespace odam::eval {
namespace {

class EvalFiles : public test::ScratchDirTest {
 protected:
  template <typename F>
  std::string error_of(F f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  }
};

TEST_F(EvalFiles, ReadsPredictions) {
  const auto path = write("map.json", R"({"meta": {"scene": "scene0011_00"}, "objects": [
    {"id": 0, "class": "chair", "class_id": 5, "box": {"center": [1, 2, 3], "size": [0.5, 0.6, 0.7], "yaw": 0.25},
     "score": 0.9},
    {"class": "bookshelf", "box": {"center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0}, "scene": "other"},
    {"class_id": 2, "box": {"center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0}},
    {"class": "lamp", "box": {"center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0}},
    {"class_id": 12, "box": {"center": [0, 0, 0], "size": [0, 0, 0], "yaw": 0}}]})");
  const auto p = read_predictions(path);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].class_id, 5);
  EXPECT_EQ(p[0].box.center, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(p[0].box.size, (std::array<double, 3>{0.5, 0.6, 0.7}));
  EXPECT_EQ(p[0].box.yaw, 0.25);
  EXPECT_EQ(p[0].score, 0.9);
  EXPECT_EQ(p[0].scene, "scene0011_00");
  EXPECT_EQ(p[1].class_id, 7);
  EXPECT_EQ(p[1].scene, "other");
  EXPECT_EQ(p[1].score, 0.0);
  EXPECT_EQ(p[2].class_id, 2);
  EXPECT_EQ(p[3].class_id, -1);
  EXPECT_EQ(p[4].class_id, -1);
}

TEST_F(EvalFiles, ReadsGroundTruth) {
  const auto path = write("GT.json", R"({"objects": [
    {"class": "sofa", "center": [1, 2, 3], "size": [2, 1, 0.8], "yaw": 1.5, "scene": "s1"},
    {"class": "plant", "center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0}]})");
  const auto g = read_ground_truth(path);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].class_id, 4);
  EXPECT_EQ(g[0].box.center, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(g[0].box.size, (std::array<double, 3>{2, 1, 0.8}));
  EXPECT_EQ(g[0].box.yaw, 1.5);
  EXPECT_EQ(g[0].scene, "s1");
  EXPECT_EQ(g[1].class_id, -1);
  EXPECT_EQ(g[1].scene, "");
}

TEST_F(EvalFiles, GroundTruthErrorsNameTheFileAndKey) {
  const std::string ok = R"({"class": "chair", "center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"objects": [)" + ok + "," + ok + "," + ok +
           R"(, {"class": "chair", "center": [0, 0, 0], "size": [1, 2], "yaw": 0}]})",
       "objects[3].size: expected 3 numbers"},
      {R"({"objects": [{"class": "chair", "center": [0, "x", 0], "size": [1, 1, 1], "yaw": 0}]})",
       "objects[0].center: expected 3 numbers"},
      {R"({"objects": [{"class": "chair", "center": [0, 0, 0], "size": [1, -1, 1], "yaw": 0}]})",
       "objects[0].size: expected sizes >= 0"},
      {R"({"objects": [{"class": "chair", "center": [0, 0, 0], "size": [1, 1, 1]}]})", "objects[0]: missing \"yaw\""},
      {R"({"objects": [{"class": 5, "center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0}]})",
       "objects[0].class: expected a string"},
      {R"({"objects": [{"class": "chair", "center": [0, 0, 0], "size": [1, 1, 1], "yaw": "north"}]})",
       "objects[0].yaw: expected a number"},
      {R"({"objects": [)" + ok + R"(, 7]})", "objects[1]: expected an object"},
      {R"({"objects": [{"class": "chair", "center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0, "scene": 3}]})",
       "objects[0].scene: expected a string"},
  };
  for (const auto& [text, want] : cases) {
    const auto path = write("GT.json", text);
    EXPECT_EQ(error_of([&] { read_ground_truth(path); }), path.string() + ": " + want);
  }
}

TEST_F(EvalFiles, MapErrorsNameTheFileAndKey) {
  const std::string box = R"("box": {"center": [0, 0, 0], "size": [1, 1, 1], "yaw": 0})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"objects": [{"class": "chair"}]})", "objects[0]: missing \"box\""},
      {R"({"objects": [{)" + box + "}]}", "objects[0]: expected \"class\" or \"class_id\""},
      {R"({"objects": [{"class": "chair", "class_id": 1, )" + box + "}]}",
       "objects[0]: \"class\" 'chair' and \"class_id\" 1 disagree"},
      {R"({"objects": [{"class_id": 1.5, )" + box + "}]}", "objects[0].class_id: expected an integer"},
      {R"({"objects": [{"class": "chair", "score": "high", )" + box + "}]}", "objects[0].score: expected a number"},
      {R"({"objects": [{"class": "chair", "box": [0, 0, 0]}]})", "objects[0].box: expected an object"},
      {R"({"objects": [{"class": "chair", "box": {"center": [0, 0, 0], "size": [1, 1, 1]}}]})",
       "objects[0].box: missing \"yaw\""},
      {R"({"meta": {"scene": 1}, "objects": []})", "meta.scene: expected a string"},
  };
  for (const auto& [text, want] : cases) {
    const auto path = write("map.json", text);
    EXPECT_EQ(error_of([&] { read_predictions(path); }), path.string() + ": " + want);
  }
}

TEST_F(EvalFiles, DocumentErrors) {
  const auto missing = dir() / "nothing.json";
  EXPECT_EQ(error_of([&] { read_ground_truth(missing); }), missing.string() + ": cannot open file");
  const auto no_objects = write("a.json", R"({"boxes": []})");
  EXPECT_EQ(error_of([&] { read_predictions(no_objects); }), no_objects.string() + ": missing \"objects\"");
  const auto not_array = write("b.json", R"({"objects": {}})");
  EXPECT_EQ(error_of([&] { read_ground_truth(not_array); }), not_array.string() + ": objects: expected an array");
  const auto not_object = write("c.json", "[1, 2]");
  EXPECT_EQ(error_of([&] { read_ground_truth(not_object); }),
            not_object.string() + ": expected a JSON object at the top level");
  const auto broken = write("d.json", "{\"objects\": [\n  {\"class\": }\n]}");
  const std::string msg = error_of([&] { read_ground_truth(broken); });
  EXPECT_EQ(msg.rfind(broken.string() + ": not valid JSON: parse error at line 2", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST_F(EvalFiles, WritesTheResultJson) {
  Evaluation e;
  e.threshold = 0.25;
  e.classes[5] = {1, 2, 1};  // chair: P 1/2, R 1, F1 2/3
  e.average = {1, 2, 1};
  Evaluation f;
  f.threshold = 0.5;
  const std::vector<Evaluation> results = {e, f};
  const auto path = dir() / "eval.json";
  write_results(path, results);

  const auto j = nlohmann::json::parse(read("eval.json"));
  ASSERT_TRUE(j.contains("thresholds"));
  const auto& t = j["thresholds"];
  ASSERT_EQ(t.size(), 2u);
  const auto& chair = t["0.25"]["classes"]["chair"];
  EXPECT_EQ(chair["tp"], 1);
  EXPECT_EQ(chair["n_pred"], 2);
  EXPECT_EQ(chair["n_gt"], 1);
  EXPECT_EQ(chair["precision"], 0.5);
  EXPECT_EQ(chair["recall"], 1.0);
  EXPECT_DOUBLE_EQ(chair["f1"].get<double>(), 2.0 / 3);
  EXPECT_EQ(t["0.25"]["classes"].size(), 8u);
  EXPECT_EQ(t["0.25"]["average"]["n_pred"], 2);
  for (const char* k : {"tp", "n_pred", "n_gt", "precision", "recall", "f1"}) EXPECT_EQ(t["0.5"]["average"][k], 0);
  // The temporary was renamed: the directory holds the result only.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir()), {}), 1);
}

TEST_F(EvalFiles, UnwritableResultIsAnError) {
  const auto path = dir() / "no_such_dir" / "eval.json";
  EXPECT_EQ(error_of([&] { write_results(path, {}); }).rfind(path.string() + ": cannot create ", 0), 0u);
}

}  // namespace
}  // namespace odam::eval
