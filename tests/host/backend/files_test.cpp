// map.json and objects.ply as written, read back independently (the evaluation's map reader, a
// PLY parse here), and OBS.json's errors naming the file and the key.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "host/backend/map_file.h"
#include "host/backend/observations_file.h"
#include "host/backend/ply_file.h"
#include "host/core/class_colors.h"
#include "host/core/error.h"
#include "host/eval/files.h"
#include "tests/support/scratch_dir.h"

namespace odam::backend {
namespace {

using BackendFiles = test::ScratchDirTest;

std::vector<MappedObject> two_objects() {
  MappedObject chair;
  chair.id = 0;
  chair.class_id = 5;
  chair.fit.shape = upright({1, 2, 0.45}, 0.3, {0.3, 0.25, 0.45}, {0.4, 0.6});
  chair.fit.box = {{1, 2, 0.45}, {0.6, 0.5, 0.9}, 0.3};
  chair.fit.usable_views = 42;
  chair.fit.optimised = true;
  chair.frames = {3, 4, 9};
  chair.tracks = {2, 7};
  chair.score = 0.8;
  MappedObject lamp = chair;  // not an evaluation class
  lamp.id = 1;
  lamp.class_id = 12;
  lamp.fit.box.center = {-1, 0, 1};
  lamp.score = -1;
  return {chair, lamp};
}

TEST_F(BackendFiles, MapJsonReadsBackThroughTheEvaluation) {
  const auto objects = two_objects();
  const auto path = dir() / "map.json";
  write_map(path, objects, {{"representation", "superquadric"}});
  const std::vector<eval::Prediction> p = eval::read_predictions(path);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].class_id, 5);
  EXPECT_EQ(p[1].class_id, -1);  // class_12: not scored
  EXPECT_EQ(p[0].box.size, (std::array<double, 3>{0.6, 0.5, 0.9}));
  EXPECT_DOUBLE_EQ(p[0].box.yaw, 0.3);
  EXPECT_DOUBLE_EQ(p[0].score, 0.8);

  const auto j = nlohmann::json::parse(read("map.json"));
  const auto& o = j["objects"][0];
  EXPECT_EQ(o["class"], "chair");
  EXPECT_EQ(o["axes"], nlohmann::json::parse("[0.3, 0.25, 0.45]"));
  EXPECT_EQ(o["epsilon"], nlohmann::json::parse("[0.4, 0.6]"));
  EXPECT_DOUBLE_EQ(o["yaw"].get<double>(), 0.3);
  EXPECT_EQ(o["observations"], nlohmann::json::parse("[3, 4, 9]"));
  EXPECT_EQ(o["tracks"], nlohmann::json::parse("[2, 7]"));
  EXPECT_EQ(o["n_views"], 42);
  EXPECT_EQ(j["objects"][1]["class"], "class_12");
  EXPECT_FALSE(j["objects"][1].contains("score"));
  EXPECT_EQ(j["meta"]["representation"], "superquadric");
}

TEST_F(BackendFiles, PlyHeaderCountsAndBothEncodingsAgree) {
  const auto objects = two_objects();
  write_ply(dir() / "a.ply", objects, io::PlyEncoding::Ascii);
  write_ply(dir() / "b.ply", objects, io::PlyEncoding::Binary);
  const std::string ascii = read("a.ply"), binary = read("b.ply");
  // 24 rings x 48 segments: 23 x 48 + 2 vertices and 2 x 48 + 22 x 2 x 48 triangles per mesh.
  const size_t v = 2 * (23 * 48 + 2), f = 2 * (2 * 48 + 22 * 2 * 48);
  EXPECT_NE(ascii.find("element vertex " + std::to_string(v) + "\n"), std::string::npos);
  EXPECT_NE(ascii.find("element face " + std::to_string(f) + "\n"), std::string::npos);
  const size_t body = binary.find("end_header\n") + 11;
  EXPECT_EQ(binary.size() - body, v * (3 * 4 + 3 + 4) + f * (1 + 3 * 4));

  // The first vertex, in both: the chair's south pole (0, 0, -a3) turned and moved, chair colour.
  std::istringstream in(ascii.substr(ascii.find("end_header\n") + 11));
  double x, y, z;
  unsigned r, g, b, id;
  in >> x >> y >> z >> r >> g >> b >> id;
  EXPECT_NEAR(x, 1, 1e-5);
  EXPECT_NEAR(y, 2, 1e-5);
  EXPECT_NEAR(z, 0.0, 1e-5);
  EXPECT_EQ((std::array<uint8_t, 3>{uint8_t(r), uint8_t(g), uint8_t(b)}), odam::class_color(5));
  EXPECT_EQ(id, 0u);
  float xyz[3];
  std::memcpy(xyz, binary.data() + body, sizeof xyz);
  EXPECT_NEAR(xyz[0], x, 1e-5);
  EXPECT_NEAR(xyz[2], z, 1e-5);
  EXPECT_EQ(uint8_t(binary[body + 12]), r);
}

TEST_F(BackendFiles, ObservationsFileErrorsNameTheKey) {
  const std::string camera = R"("K": [[500, 0, 320], [0, 500, 240], [0, 0, 1]], "width": 640, "height": 480)";
  const std::string pose = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  auto expect_error = [&](const std::string& body, const std::string& message) {
    const auto path = write("obs.json", body);
    try {
      read_fit_input(path);
      ADD_FAILURE() << "no error for " << body;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), path.string() + ": " + message);
    }
  };
  const std::string init = R"("init": {"center": [0, 0, 2], "yaw": 0, "size": [1, 1, 1]})";
  expect_error("{" + camera + R"(, "objects": [{"class": "chair", )" + init + R"(, "observations": [{"T_wc": )" + pose +
                   R"(, "box": [1, 2, 3]}]}]})",
               "objects[0].observations[0].box: expected 4 numbers");
  expect_error("{" + camera + R"(, "objects": [{"class": "lamp", )" + init + R"(, "observations": []}]})",
               "objects[0].class: unknown class 'lamp'");
  expect_error(
      "{" + camera +
          R"(, "objects": [{"class": "chair", "init": {"center": [0, 0, 2], "yaw": 0, "size": [1, 0, 1]}, "observations": []}]})",
      "objects[0].init.size: expected sizes > 0");
  expect_error(R"({"K": [[500, 0, 320], [0, 500, 240], [0, 0, 1]], "width": 640, "objects": []})",
               "missing \"height\"");
  expect_error("{" + camera + R"(, "objects": [{"class_id": 5, )" + init +
                   R"(, "observations": [{"T_wc": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "box": [1, 2, 3, 4]}]}]})",
               "objects[0].observations[0].T_wc: expected a rotation in the upper-left 3x3");
  expect_error("{" + camera + R"(, "objects": [{"class": "chair", )" + init + R"(, "observations": [{"T_wc": )" + pose +
                   R"(, "box": [5, 2, 3, 4]}]}]})",
               "objects[0].observations[0].box: expected x1 <= x2 and y1 <= y2");
  expect_error("{" + camera + ", \"objects\": [}",
               "not valid JSON: parse error at line 1, column 91: syntax error while parsing value - unexpected '}'; "
               "expected '[', '{', or a literal");
}

}  // namespace
}  // namespace odam::backend
