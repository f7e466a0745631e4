// Scan2CAD ground truth: handmade annotations whose boxes are known by construction, the public
// example annotation read in place, and one-line errors naming the file and key.
#include "host/io/scan2cad.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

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

void expect_box(const eval::Box3D& got, const std::array<double, 3>& center, const std::array<double, 3>& size,
                double yaw) {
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

const std::filesystem::path kExample =
    std::filesystem::path(ODAM_SHARED_DATA) / "scan2cad-example" / "example_annotation.json";

TEST_F(Scan2Cad, PublicExampleGivesSensibleUprightBoxes) {
  if (!std::filesystem::exists(kExample)) GTEST_SKIP() << kExample << " is absent";
  const Scan2CadScene s = read_scan2cad(kExample, "scene0470_00");
  ASSERT_EQ(s.boxes.size(), 7u);
  EXPECT_EQ(s.other_classes + s.degenerate, 0u);
  std::map<int, int> per_class;
  for (const Scan2CadBox& b : s.boxes) {
    ++per_class[b.class_id];
    EXPECT_LT(b.tilt_deg, 10) << b.cad_id;  // chairs, a table and a bin stand upright
    const auto& d = b.box.size;
    if (b.class_id == 5) {  // chairs: seat footprint 0.45-0.8 m, 0.75-1.1 m tall
      EXPECT_GT(std::min(d[0], d[1]), 0.45);
      EXPECT_LT(std::max(d[0], d[1]), 0.8);
      EXPECT_GT(d[2], 0.75);
      EXPECT_LT(d[2], 1.1);
    } else if (b.class_id == 1) {  // a round table about 1 m across, 0.6-0.85 m tall
      EXPECT_GT(std::min(d[0], d[1]), 0.8);
      EXPECT_LT(std::max(d[0], d[1]), 1.2);
      EXPECT_GT(d[2], 0.6);
      EXPECT_LT(d[2], 0.85);
    } else {  // the trash bin: every side 0.2-0.5 m
      EXPECT_EQ(b.class_id, 3);
      EXPECT_GT(*std::min_element(d.begin(), d.end()), 0.2);
      EXPECT_LT(*std::max_element(d.begin(), d.end()), 0.5);
    }
  }
  EXPECT_EQ(per_class, (std::map<int, int>{{1, 1}, {3, 1}, {5, 5}}));

  // The fourth model by hand: a chair turned by about -3.2 degrees about its up axis (quaternion
  // y component -0.0279 / w 0.9995), under the scan's -90 degree turn about x. Centre: its
  // translation minus the scan's, mapped (x, y, z) -> (x, -z, y). Size: 2 * bbox * scale along
  // model (z, x, y). Yaw: its depth axis points along -y turned by -3.2 degrees: 86.8 degrees.
  const eval::Box3D& chair = s.boxes[3].box;
  const double t[3] = {0.552670493067325 + 1.743154195486568, -0.34759338100140713 + 0.6799398784060032,
                       0.8956542759794115 - 1.425440548118786};
  EXPECT_NEAR(chair.center[0], t[0], 1e-12);
  EXPECT_NEAR(chair.center[1], -t[2], 1e-12);
  EXPECT_NEAR(chair.center[2], t[1], 1e-12);
  EXPECT_NEAR(chair.size[0], 2 * 0.2352440059185028 * 1.4512195329609925, 1e-12);
  EXPECT_NEAR(chair.size[1], 2 * 0.21595700085163116 * 1.4135582112510432, 1e-12);
  EXPECT_NEAR(chair.size[2], 2 * 0.3847369849681854 * 1.2199660025243242, 1e-12);
  EXPECT_NEAR(chair.yaw, kPi / 2 + 2 * std::atan2(-0.02791120671406333, 0.9994920066199124), 0.02);

  // With the models' bbox centres the boxes stand on one floor: their bottoms agree to 10 cm.
  // The released evaluation's model origins scatter them by about 35 cm.
  const auto bottoms = [&](bool centred) {
    Scan2CadOptions o;
    o.model_center = centred;
    double lo = 1e9, hi = -1e9;
    for (const Scan2CadBox& b : read_scan2cad(kExample, "scene0470_00", o).boxes) {
      lo = std::min(lo, b.box.center[2] - b.box.size[2] / 2);
      hi = std::max(hi, b.box.center[2] - b.box.size[2] / 2);
    }
    return hi - lo;
  };
  EXPECT_LT(bottoms(true), 0.1);
  EXPECT_GT(bottoms(false), 0.3);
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
