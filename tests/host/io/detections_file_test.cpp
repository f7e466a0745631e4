// The detections file (docs/files.md): exact round trips, what optional keys mean, and one-line
// errors naming the file and key.
#include "host/io/detections_file.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "host/eval/association.h"
#include "tests/host/io/builders.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using test::error_of;

class DetectionsFiles : public test::ScratchDirTest {};

Detection detection(uint32_t class_id, double score, std::array<double, 4> box) {
  Detection d;
  d.class_id = class_id;
  d.score = score;
  d.box = box;
  return d;
}

TEST_F(DetectionsFiles, WriteThenReadGivesTheSameValues) {
  DetectionsFile f;
  f.width = 1296;
  f.height = 968;
  f.has_3d = f.has_instances = true;
  Detection a = detection(5, 1.0 / 3, {10.25, 20.5, 300.125, 400.0625});
  a.center = {0.1, -0.2, 2.0 / 3};
  a.size = {0.55, 0.6, 0.9};
  a.yaw = 1e-17;
  Detection b = detection(12, 0.7, {0, 0, 1296, 968});
  b.query = 1;
  b.center = {1, 2, 3};
  b.size = {1, 1, 1};
  b.yaw = 3.1;
  f.frames.push_back({7, {a, b}, {4, kNoInstance}});
  f.frames.push_back({9, {}, {}});
  write_detections(dir() / "dets.json", f, {{"source", "test"}});

  const DetectionsFile r = read_detections(dir() / "dets.json");
  EXPECT_EQ(r.width, 1296u);
  EXPECT_EQ(r.height, 968u);
  EXPECT_TRUE(r.has_3d);
  EXPECT_TRUE(r.has_instances);
  ASSERT_EQ(r.frames.size(), 2u);
  const FrameDetections& f7 = r.frames[0];
  EXPECT_EQ(f7.frame, 7u);
  ASSERT_EQ(f7.detections.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const Detection& want = f.frames[0].detections[i];
    const Detection& got = f7.detections[i];
    EXPECT_EQ(got.query, i);
    EXPECT_EQ(got.class_id, want.class_id);
    EXPECT_EQ(got.score, want.score);  // shortest round-trip digits: exact
    EXPECT_EQ(got.box, want.box);
    EXPECT_EQ(got.center, want.center);
    EXPECT_EQ(got.size, want.size);
    EXPECT_EQ(got.yaw, want.yaw);
    EXPECT_EQ(got.depth, want.center[2]);
  }
  EXPECT_EQ(f7.instances, (std::vector<int>{4, kNoInstance}));
  EXPECT_TRUE(r.frames[1].detections.empty());
  EXPECT_EQ(r.find(9), &r.frames[1]);
  EXPECT_EQ(r.find(8), nullptr);
  // The spurious detection is written as instance 0, the class of id 12 by its generic name.
  EXPECT_NE(read("dets.json").find(R"("class":"class_12","class_id":12)"), std::string::npos);
  EXPECT_NE(read("dets.json").find(R"("instance":0)"), std::string::npos);
  EXPECT_NE(read("dets.json").find(R"("azimuth": "forward")"), std::string::npos);
}

TEST_F(DetectionsFiles, ReadsAHandWrittenFileWithout3dOrInstances) {
  const auto path = write("dets.json", R"({"width": 640, "height": 480, "frames": [
    {"frame": 20, "detections": [{"class": "sofa", "score": 0.9, "box": [1, 2, 3, 4]}]},
    {"frame": 3, "detections": [{"class_id": 7, "score": 0.61, "box": [5, 6, 7, 8]},
                                {"class": "class_15", "class_id": 15, "score": 1, "box": [0, 0, 0, 0]}]}],
    "meta": {"anything": true}})");
  const DetectionsFile r = read_detections(path);
  EXPECT_FALSE(r.has_3d);
  EXPECT_FALSE(r.has_instances);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].frame, 3u);  // sorted by frame
  EXPECT_EQ(r.frames[0].detections[0].class_id, 7u);
  EXPECT_EQ(r.frames[0].detections[1].class_id, 15u);
  EXPECT_EQ(r.frames[0].detections[1].query, 1u);
  EXPECT_EQ(r.frames[0].instances, (std::vector<int>{kNoInstance, kNoInstance}));
  EXPECT_EQ(r.frames[1].detections[0].class_id, 4u);
  EXPECT_EQ(r.frames[1].detections[0].box, (std::array<double, 4>{1, 2, 3, 4}));
  EXPECT_EQ(r.frames[1].detections[0].center, (std::array<double, 3>{0, 0, 0}));
}

TEST_F(DetectionsFiles, ErrorsNameTheFileAndKey) {
  const std::string ok = R"({"class": "chair", "score": 0.9, "box": [1, 2, 3, 4]})";
  const std::string ok3d =
      R"({"class": "chair", "score": 0.9, "box": [1, 2, 3, 4], "center": [0, 0, 2], "size": [1, 1, 1], "yaw": 0})";
  const auto file = [](const std::string& frames) {
    return R"({"width": 640, "height": 480, "frames": [)" + frames + "]}";
  };
  const auto frame = [](int id, const std::string& dets) {
    return R"({"frame": )" + std::to_string(id) + R"(, "detections": [)" + dets + "]}";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {file(frame(0, ok) + "," + frame(1, ok) + "," + frame(2, ok) + "," +
            frame(3, R"({"class": "chair", "score": 0.9, "box": [1, 2, 3]})")),
       "frames[3].detections[0].box: expected 4 numbers"},
      {file(frame(0, R"({"class": "chair", "score": 0.9, "box": [3, 2, 1, 4]})")),
       "frames[0].detections[0].box: expected x1 <= x2 and y1 <= y2"},
      {file(frame(0, R"({"class": "chair", "class_id": 4, "score": 0.9, "box": [1, 2, 3, 4]})")),
       "frames[0].detections[0]: \"class\" 'chair' and \"class_id\" 4 disagree"},
      {file(frame(0, R"({"class": "lamp", "score": 0.9, "box": [1, 2, 3, 4]})")),
       "frames[0].detections[0].class: unknown class 'lamp' (expected one of display, table, bathtub, trashbin, "
       "sofa, chair, cabinet, bookshelf, or class_<id>)"},
      {file(frame(0, R"({"score": 0.9, "box": [1, 2, 3, 4]})")),
       "frames[0].detections[0]: expected \"class\" or \"class_id\""},
      {file(frame(0, R"({"class_id": -1, "score": 0.9, "box": [1, 2, 3, 4]})")),
       "frames[0].detections[0].class_id: expected an integer in [0, 2147483647]"},
      {file(frame(0, R"({"class": "chair", "score": 1.5, "box": [1, 2, 3, 4]})")),
       "frames[0].detections[0].score: expected a number in [0, 1]"},
      {file(frame(0, R"({"class": "chair", "box": [1, 2, 3, 4]})")), "frames[0].detections[0]: missing \"score\""},
      {file(frame(0, R"({"class": "chair", "score": 0.9, "box": [1, 2, 3, 4], "center": [0, 0, 1]})")),
       "frames[0].detections[0]: expected \"center\", \"size\" and \"yaw\" together or none of them"},
      {file(frame(0, ok3d) + "," + frame(1, R"({"class": "chair", "score": 0.9, "box": [1, 2, 3, 4],
                                               "center": [0, 0, 1], "size": [1, -1, 1], "yaw": 0})")),
       "frames[1].detections[0].size: expected sizes >= 0"},
      {file(frame(0, ok3d + "," + ok)),
       "frames[0].detections[1]: has no center/size/yaw but earlier detections do (give it for every detection or "
       "for none)"},
      {file(frame(0, ok) + "," + frame(1, R"({"class": "chair", "score": 0.9, "box": [1, 2, 3, 4], "instance": 2})")),
       "frames[1].detections[0]: has \"instance\" but earlier detections do not (give it for every detection or for "
       "none)"},
      {file(frame(0, R"({"class": "chair", "score": 0.9, "box": [1, 2, 3, 4], "instance": -3})")),
       "frames[0].detections[0].instance: expected an integer in [0, 2147483647]"},
      {file(frame(5, ok) + "," + frame(5, ok)), "frames[1].frame: frame 5 is listed twice"},
      {file(R"({"frame": 1.5, "detections": []})"), "frames[0].frame: expected an integer"},
      {file(R"({"frame": 1})"), "frames[0]: missing \"detections\""},
      // 3D detections must say their yaws use the released camera azimuth (older files do not).
      {file(frame(0, ok3d)),
       "azimuth: is missing, expected \"forward\" (the yaws' camera azimuth, docs/files.md); a file from an older "
       "odam measured them from the camera's right axis: make it again with this odam"},
      {R"({"width": 640, "height": 480, "azimuth": "right", "frames": [)" + frame(0, ok3d) + "]}",
       "azimuth: is \"right\", expected \"forward\" (the yaws' camera azimuth, docs/files.md); a file from an older "
       "odam measured them from the camera's right axis: make it again with this odam"},
      {R"({"height": 480, "frames": []})", "missing \"width\""},
      {R"({"width": 0, "height": 480, "frames": []})", "width: expected an integer in [1, 2147483647]"},
      {R"({"width": 640, "height": 480, "frames": {}})", "frames: expected an array"},
      {R"([1, 2])", "expected an object"},
      {R"({"width": 640,)",
       "not valid JSON: parse error at line 1, column 15: syntax error while parsing object key - unexpected end of "
       "input; expected string literal"},
  };
  for (const auto& [text, want] : cases) {
    const auto path = write("dets.json", text);
    EXPECT_EQ(error_of([&] { read_detections(path); }), path.string() + ": " + want) << text;
  }
  EXPECT_EQ(error_of([&] { read_detections(dir() / "none.json"); }).find((dir() / "none.json").string()), 0u);
}

}  // namespace
}  // namespace odam::io
