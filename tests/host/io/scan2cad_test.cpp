// Scan2CAD ground truth: handmade annotations whose boxes are known by construction, a scene in
// the layout of real annotations and meta files with its boxes worked out by hand, and one-line
// errors naming the file and key.
#include "host/io/scan2cad.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "host/io/axis_alignment.h"
#include "host/io/cad_box.h"
#include "tests/host/io/builders.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using test::error_of;
constexpr double kPi = std::numbers::pi;

// Two scans. scene0099_00: the scan's trs turns it by -90 degrees about x (scan z-up -> Scan2CAD's
// y-up, as real annotations do: R maps (x, y, z) to (x, z, -y), so the inverse maps (x, y, z) to
// (x, -z, y)) and moves it by (1, 2, 3). Its models:
//  - a chair turned by 30 degrees about the model's up (y): its depth axis (model z) goes to
//    (sin 30, 0, cos 30), in the scan (sin 30, -cos 30, 0): yaw -60 degrees = 120 degrees modulo pi.
//    Centre: inverse trs of (0.5, 0.4, -2): (0.5 - 1, 0.4 - 2, -2 - 3) = (-0.5, -1.6, -5) -> (-0.5, 5, -1.6).
//    Size 2 * bbox * scale along (depth, width, up) = model (z, x, y): (0.48, 0.6, 0.9).
//  - a lamp (not an evaluation class) and a table of scale 1e-4 (skipped).
//  - a sofa on its side, turned by 90 degrees about the model's z: model x -> Scan2CAD y, which is
//    the scan's up; model y -> Scan2CAD -x -> scan -x; model z -> scan -y. The vertical box axis
//    is the width (2 * 1.0); the axis after it, up (model y, 2 * 0.4), points along -x: yaw 0.
//    Centre (-1, -2, -3) -> (-1, 3, -2). The model's up is horizontal: tilt 90 degrees.
// scene0100_00: the same turn, scale 2: a bookshelf at (2, 4, 6) -> (2, -6, 4) / 2; its depth
//  axis (model z) points along scan -y: yaw 90 degrees; sizes halved.
constexpr const char* kAnnotations = R"([
 {"id_scan": "scene0099_00",
  "trs": {"translation": [1, 2, 3], "rotation": [0.7071067811865476, -0.7071067811865476, 0, 0], "scale": [1, 1, 1]},
  "aligned_models": [
   {"catid_cad": "03001627", "id_cad": "chair-a", "bbox": [0.25, 0.5, 0.3], "center": [0, 0.1, 0],
    "trs": {"translation": [0.5, 0.4, -2], "rotation": [0.9659258262890683, 0, 0.25881904510252074, 0],
            "scale": [1.2, 0.9, 0.8]}},
   {"catid_cad": "03636649", "bbox": [1, 1, 1], "center": [0, 0, 0],
    "trs": {"translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}},
   {"catid_cad": "04379243", "bbox": [1, 1, 1], "center": [0, 0, 0],
    "trs": {"translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [0.0001, 1, 1]}},
   {"catid_cad": "04256520", "bbox": [1.0, 0.4, 0.45], "center": [0, 0, 0],
    "trs": {"translation": [0, 0, 0], "rotation": [0.7071067811865476, 0, 0, 0.7071067811865476],
            "scale": [1, 1, 1]}}]},
 {"id_scan": "scene0100_00",
  "trs": {"translation": [0, 0, 0], "rotation": [0.7071067811865476, -0.7071067811865476, 0, 0], "scale": [2, 2, 2]},
  "aligned_models": [
   {"catid_cad": "02871439", "bbox": [0.5, 1.0, 0.2], "center": [0, 0, 0],
    "trs": {"translation": [2, 4, 6], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}}]}])";

void expect_box(const Box3D& got, const std::array<double, 3>& center, const std::array<double, 3>& size, double yaw) {
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(got.center[size_t(a)], center[size_t(a)], 1e-12) << "centre " << a;
    EXPECT_NEAR(got.size[size_t(a)], size[size_t(a)], 1e-12) << "size " << a;
  }
  EXPECT_NEAR(got.yaw, yaw, 1e-12);
}

class Scan2Cad : public test::ScratchDirTest {};

TEST_F(Scan2Cad, TrsMatrixIsTranslationRotationScale) {
  // A quarter turn about z (w = cos 45, z = sin 45) maps x to y; the scale acts first.
  const Eigen::Matrix4d m = trs_matrix({1, 2, 3}, {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}, {2, 3, 4});
  const Eigen::Vector4d p = m * Eigen::Vector4d(1, 1, 1, 1);
  EXPECT_NEAR(p.x(), 1 - 3, 1e-12);
  EXPECT_NEAR(p.y(), 2 + 2, 1e-12);
  EXPECT_NEAR(p.z(), 3 + 4, 1e-12);
  // The quaternion is normalised.
  EXPECT_TRUE(trs_matrix({0, 0, 0}, {2, 0, 0, 0}, {1, 1, 1}).isIdentity(1e-15));
}

TEST_F(Scan2Cad, HandmadeAnnotationGivesTheBoxesBuiltIntoIt) {
  const auto path = write("full_annotations.json", kAnnotations);
  const Scan2CadScene s = read_scan2cad(path, "scene0099_00");
  EXPECT_EQ(s.other_classes, 1u);
  EXPECT_EQ(s.degenerate, 1u);
  ASSERT_EQ(s.boxes.size(), 2u);
  EXPECT_EQ(s.boxes[0].class_id, 5);
  EXPECT_EQ(s.boxes[0].cad_id, "chair-a");
  expect_box(s.boxes[0].box, {-0.5, 5, -1.6}, {0.48, 0.6, 0.9}, 2 * kPi / 3);
  EXPECT_NEAR(s.boxes[0].tilt_deg, 0, 1e-6);
  EXPECT_EQ(s.boxes[1].class_id, 4);
  expect_box(s.boxes[1].box, {-1, 3, -2}, {0.8, 0.9, 2.0}, 0);
  EXPECT_NEAR(s.boxes[1].tilt_deg, 90, 1e-9);

  const Scan2CadScene other = read_scan2cad(path, "scene0100_00");
  ASSERT_EQ(other.boxes.size(), 1u);
  EXPECT_EQ(other.boxes[0].class_id, 7);
  expect_box(other.boxes[0].box, {1, -3, 2}, {0.2, 0.5, 1.0}, kPi / 2);
}

TEST_F(Scan2Cad, AxisAlignmentAndModelCentre) {
  // A: a quarter turn about z, then (10, 20, 0): the chair's centre (-0.5, 5, -1.6) goes to
  // (-5, -0.5, -1.6) + (10, 20, 0), its yaw to 120 + 90 = 210 = 30 degrees modulo 180.
  const auto path = write("full_annotations.json", kAnnotations);
  Scan2CadOptions o;
  o.axis_alignment << 0, -1, 0, 10, 1, 0, 0, 20, 0, 0, 1, 0, 0, 0, 0, 1;
  const Scan2CadScene s = read_scan2cad(path, "scene0099_00", o);
  expect_box(s.boxes[0].box, {5, 19.5, -1.6}, {0.48, 0.6, 0.9}, kPi / 6);

  // The model's bbox centre (0, 0.1, 0) is 0.1 * 0.9 up the model's y, which is world up.
  o.model_center = true;
  expect_box(read_scan2cad(path, "scene0099_00", o).boxes[0].box, {5, 19.5, -1.6 + 0.09}, {0.48, 0.6, 0.9}, kPi / 6);
}

// A scene written in the layout of Scan2CAD's full_annotations.json and ScanNet's <scene>.txt, as
// real ones come: the scan's trs turns it by -90 degrees about x with the quaternion's sign
// flipped (w < 0) and moves it, the models turn about their up axis by angles off the quarter
// turns, scales differ per axis, every model has a bbox centre offset, and the meta file has other
// keys around axisAlignment. The expected boxes follow the released chain by hand:
//  - scan: p_scan = R_scan^-1 (p - t_scan), with R_scan mapping (x, y, z) to (x, z, -y), so its
//    inverse maps (x, y, z) to (x, -z, y): Scan2CAD's up (y) becomes the scan's z;
//  - world: A = a turn about z by phi (cos 0.8, sin 0.6), then (1.5, -2, 0.25);
//  - a model turned by theta about its y (quaternion (cos theta/2, 0, sin theta/2, 0)) has its depth
//    axis (model z) along (sin theta, 0, cos theta), in the scan (sin theta, -cos theta, 0): yaw
//    theta - 90 degrees, plus phi in the world, modulo 180 degrees;
//  - size = 2 * bbox * scale along (depth, width, up) = model (z, x, y).
constexpr const char* kSceneAnnotations = R"([
 {"id_scan": "scene0001_00", "trs": {"translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]},
  "aligned_models": []},
 {"id_scan": "scene0007_00", "n_aligned_models": 5,
  "trs": {"translation": [-1.75, -0.68, 1.43], "rotation": [-0.7071067811865476, 0.7071067811865475, -0.0, -0.0],
          "scale": [1.0, 1.0, 1.0]},
  "aligned_models": [
   {"catid_cad": "03001627", "id_cad": "chair-40", "sym": "__SYM_NONE",
    "bbox": [0.28, 0.45, 0.3], "center": [0, 0.05, 0.01],
    "trs": {"translation": [0.6, -0.3, -0.9], "rotation": [0.9396926207859084, 0, 0.3420201433256687, 0],
            "scale": [1.1, 0.95, 1.05]}},
   {"catid_cad": "03636649", "id_cad": "lamp", "bbox": [0.2, 0.8, 0.2], "center": [0, 0, 0],
    "trs": {"translation": [1, 1, 1], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}},
   {"catid_cad": "04379243", "id_cad": "table-minus-110", "sym": "__SYM_ROTATE_UP_2",
    "bbox": [0.5, 0.37, 0.6], "center": [0.02, -0.04, 0],
    "trs": {"translation": [-1.1, -0.35, 0.4], "rotation": [0.5735764363510462, 0, -0.8191520442889918, 0],
            "scale": [1.2, 1.0, 0.9]}},
   {"catid_cad": "02747177", "id_cad": "flat-bin", "bbox": [0.2, 0.3, 0.2], "center": [0, 0, 0],
    "trs": {"translation": [0, 0, 0], "rotation": [1, 0, 0, 0], "scale": [0.0005, 1, 1]}},
   {"catid_cad": "04256520", "id_cad": "sofa-60-negated", "bbox": [1.0, 0.42, 0.45], "center": [0, 0.1, 0],
    "trs": {"translation": [0.2, -0.25, 1.6], "rotation": [-0.8660254037844387, 0, -0.5, 0],
            "scale": [1, 1, 1]}}]}])";
constexpr const char* kSceneMeta =
    "axisAlignment = 0.8 -0.6 0 1.5 0.6 0.8 0 -2 0 0 1 0.25 0 0 0 1\n"
    "colorHeight = 968\n"
    "colorWidth = 1296\n"
    "sceneType = Living room / Lounge\n";

TEST_F(Scan2Cad, WrittenSceneGivesTheReleasedChainsBoxes) {
  const auto annotations = write("full_annotations.json", kSceneAnnotations);
  const auto alignment = read_axis_alignment(write("scene0007_00.txt", kSceneMeta));
  ASSERT_TRUE(alignment.has_value());
  Scan2CadOptions o;
  o.axis_alignment = *alignment;
  const Scan2CadScene s = read_scan2cad(annotations, "scene0007_00", o);
  EXPECT_EQ(s.other_classes, 1u);  // the lamp
  EXPECT_EQ(s.degenerate, 1u);     // the bin of scale 0.0005
  ASSERT_EQ(s.boxes.size(), 3u);

  // A model's origin t: minus t_scan, into the scan by (x, y, z) -> (x, -z, y), then A.
  const auto world = [](double x, double y, double z) {
    const double sx = x + 1.75, sy = -(z - 1.43), sz = y + 0.68;
    return std::array<double, 3>{0.8 * sx - 0.6 * sy + 1.5, 0.6 * sx + 0.8 * sy - 2, sz + 0.25};
  };
  const double phi = std::atan2(0.6, 0.8), deg = kPi / 180;
  // The chair: theta = 40 degrees, yaw 40 - 90 + phi = -13.1 degrees, + 180.
  EXPECT_EQ(s.boxes[0].class_id, 5);
  EXPECT_EQ(s.boxes[0].cad_id, "chair-40");
  expect_box(s.boxes[0].box, world(0.6, -0.3, -0.9), {2 * 0.3 * 1.05, 2 * 0.28 * 1.1, 2 * 0.45 * 0.95},
             40 * deg - kPi / 2 + phi + kPi);
  // The table: theta = -110 degrees, yaw -110 - 90 + phi = -163.1 degrees, + 180.
  EXPECT_EQ(s.boxes[1].class_id, 1);
  expect_box(s.boxes[1].box, world(-1.1, -0.35, 0.4), {2 * 0.6 * 0.9, 2 * 0.5 * 1.2, 2 * 0.37 * 1.0},
             -110 * deg - kPi / 2 + phi + kPi);
  // The sofa: -(cos 30, 0, sin 30, 0) is the turn of theta = 60 degrees: yaw 60 - 90 + phi = 6.9.
  EXPECT_EQ(s.boxes[2].class_id, 4);
  expect_box(s.boxes[2].box, world(0.2, -0.25, 1.6), {2 * 0.45, 2 * 1.0, 2 * 0.42}, 60 * deg - kPi / 2 + phi);
  for (const Scan2CadBox& b : s.boxes) EXPECT_NEAR(b.tilt_deg, 0, 1e-6) << b.cad_id;

  // With the models' bbox centres: the chair moves by R_cad S centre = R_y(40) (0, 0.0475, 0.0105)
  // = (0.0105 sin 40, 0.0475, 0.0105 cos 40), in the scan (0.0105 sin 40, -0.0105 cos 40, 0.0475),
  // turned by phi in the world.
  o.model_center = true;
  const double a = 0.0105 * std::sin(40 * deg), b = -0.0105 * std::cos(40 * deg);
  const auto c = world(0.6, -0.3, -0.9);
  expect_box(read_scan2cad(annotations, "scene0007_00", o).boxes[0].box,
             {c[0] + 0.8 * a - 0.6 * b, c[1] + 0.6 * a + 0.8 * b, c[2] + 0.0475},
             {2 * 0.3 * 1.05, 2 * 0.28 * 1.1, 2 * 0.45 * 0.95}, 40 * deg - kPi / 2 + phi + kPi);
}

TEST_F(Scan2Cad, ErrorsNameTheFileAndKey) {
  const auto trs = [](const std::string& rotation, const std::string& scale) {
    return R"("trs": {"translation": [0, 0, 0], "rotation": )" + rotation + R"(, "scale": )" + scale + "}";
  };
  const std::string scan = R"("id_scan": "s", )" + trs("[1, 0, 0, 0]", "[1, 1, 1]");
  const std::string chair = R"("catid_cad": "03001627", "bbox": [1, 1, 1], )";
  const std::string ok = "{" + chair + trs("[1, 0, 0, 0]", "[1, 1, 1]") + "}";
  const auto entry = [&](const std::string& models) {
    return "[{" + scan + R"(, "aligned_models": [)" + models + "]}]";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {entry(ok + ", {" + chair + trs("[1, 0, 0]", "[1, 1, 1]") + "}"),
       "[0].aligned_models[1].trs.rotation: expected 4 numbers"},
      {entry("{" + chair + trs("[0, 0, 0, 0]", "[1, 1, 1]") + "}"),
       "[0].aligned_models[0].trs.rotation: expected a quaternion [w, x, y, z] of non-zero norm"},
      {entry(R"({"catid_cad": "03001627", "bbox": [1, 1, 1]})"), "[0].aligned_models[0]: missing \"trs\""},
      {entry(R"({"catid_cad": "03001627", "bbox": [1, 1], )" + trs("[1, 0, 0, 0]", "[1, 1, 1]") + "}"),
       "[0].aligned_models[0].bbox: expected 3 numbers"},
      {entry(R"({"catid_cad": 3001627, )" + trs("[1, 0, 0, 0]", "[1, 1, 1]") + "}"),
       "[0].aligned_models[0].catid_cad: expected a string"},
      {R"([{"id_scan": "s", )" + trs("[1, 0, 0, 0]", "[1, 0, 1]") + R"(, "aligned_models": []}])",
       "[0].trs.scale: expected positive scales (the scan's trs is inverted)"},
      {"[{" + scan + "}]", "[0]: missing \"aligned_models\""},
      {R"([{"id_scan": "other", "aligned_models": []}])", "no entry with \"id_scan\" 's' (1 entries)"},
      {R"({"id_scan": "s"})", "expected an array"},
  };
  for (const auto& [text, want] : cases) {
    const auto path = write("full_annotations.json", text);
    EXPECT_EQ(error_of([&] { read_scan2cad(path, "s"); }), path.string() + ": " + want) << text;
  }
}

}  // namespace
}  // namespace odam::io
