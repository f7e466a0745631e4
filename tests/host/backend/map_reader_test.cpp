// read_map against the objects map_file.h wrote: every field odam view needs comes back, a tilted
// (full-rotation) fit keeps its rotation, and malformed files name the file and the key.
#include <gtest/gtest.h>

#include "host/backend/map_file.h"
#include "host/backend/map_reader.h"
#include "host/core/error.h"
#include "tests/support/scratch_dir.h"

namespace odam::backend {
namespace {

using MapReader = test::ScratchDirTest;

std::vector<MappedObject> objects() {
  MappedObject chair;
  chair.id = 7;
  chair.class_id = 5;
  chair.fit.shape = upright({1, 2, 0.45}, 2.5, {0.3, 0.25, 0.45}, {0.4, 0.6});
  chair.fit.box = {{1, 2, 0.45}, {0.6, 0.5, 0.9}, 2.5};
  chair.fit.usable_views = 42;
  chair.fit.optimised = true;
  chair.frames = {3, 4, 9};
  chair.score = 0.8;
  MappedObject tilted = chair;  // a full-rotation fit, with no score
  tilted.id = 9;
  tilted.class_id = 12;
  tilted.fit.shape.rotation = {0.1, -0.2, 1.0};
  tilted.fit.optimised = false;
  tilted.score = -1;
  tilted.frames = {};
  return {chair, tilted};
}

TEST_F(MapReader, ReadsBackWhatMapFileWrote) {
  const auto written = objects();
  write_map(dir() / "map.json", written, {{"sequence", "scene0000_00"}, {"representation", "cuboid"}});
  const MapFile read = read_map(dir() / "map.json");
  EXPECT_EQ(read.meta["sequence"], "scene0000_00");
  ASSERT_EQ(read.objects.size(), written.size());
  for (size_t i = 0; i < written.size(); ++i) {
    const MappedObject &w = written[i], &r = read.objects[i];
    EXPECT_EQ(r.id, w.id);
    EXPECT_EQ(r.class_id, w.class_id);
    EXPECT_EQ(r.frames, w.frames);
    EXPECT_EQ(r.fit.usable_views, w.fit.usable_views);
    EXPECT_EQ(r.fit.optimised, w.fit.optimised);
    EXPECT_DOUBLE_EQ(r.score, w.score);
    EXPECT_TRUE(r.fit.shape.center.isApprox(w.fit.shape.center));
    EXPECT_TRUE(r.fit.shape.axes.isApprox(w.fit.shape.axes));
    EXPECT_TRUE(r.fit.shape.epsilon.isApprox(w.fit.shape.epsilon));
    // The same rotation, whichever way it was spelled (a yaw of 2.5 reads back as 2.5).
    EXPECT_TRUE(r.fit.shape.r_wo().isApprox(w.fit.shape.r_wo(), 1e-12)) << i;
    EXPECT_EQ(r.fit.box.center, w.fit.box.center);
    EXPECT_EQ(r.fit.box.size, w.fit.box.size);
    EXPECT_DOUBLE_EQ(r.fit.box.yaw, w.fit.box.yaw);
  }
}

TEST_F(MapReader, MalformedFilesNameTheFileAndTheKey) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"[]", "m.json: expected a JSON object at the top level"},
      {R"({"meta": {}})", "m.json: missing \"objects\""},
      {R"({"objects": [{"id": -1}]})", "m.json: objects[0].id: expected an integer from 0 to 2^32 - 1"},
      {R"({"objects": [{"id": 0, "class_id": 5, "center": [0, 0, 0], "axes": [1, 0, 1]}]})",
       "m.json: objects[0].axes: expected semi-axes > 0"},
      {R"({"objects": [{"id": 0, "class_id": 5, "center": [0, 0, 0], "axes": [1, 1, 1], "epsilon": [0.2, 0.2]}]})",
       "m.json: objects[0]: missing \"yaw\""},
  };
  for (const auto& c : cases) {
    write("m.json", c.text);
    try {
      read_map(dir() / "m.json");
      ADD_FAILURE() << c.text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace odam::backend
