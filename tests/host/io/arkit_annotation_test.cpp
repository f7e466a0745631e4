// ARKitScenes annotations as upright ground truth: boxes whose normalizedAxes encode known turns
// give the known yaw and size order, labels map to odam's classes, and malformed files give one
// line naming the file and the key.
#include "host/io/arkit_annotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/host/io/builders.h"
#include "tests/host/io/tiny_capture.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using nlohmann::json;
using test::error_of;
using test::TinyCapture;

constexpr double kDeg = std::numbers::pi / 180;

// Rows: the box's axes in the world, its first two turned by `yaw` about +z.
json turned(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c, s, 0, -s, c, 0, 0, 0, 1};
}

class ArkitAnnotationReader : public test::ScratchDirTest {
 protected:
  std::filesystem::path write(const std::string& text) const {
    const auto p = dir() / "41254925_3dod_annotation.json";
    TinyCapture::text(p, text);
    return p;
  }
  std::filesystem::path write(const json& data) const { return write(json{{"data", data}, {"skipped", false}}.dump()); }
};

TEST_F(ArkitAnnotationReader, LabelsMapToOdamClassesAsTheReleasedTaxonomySpellsThem) {
  EXPECT_EQ(class_of_arkit_label("tv_monitor"), 0);  // display
  EXPECT_EQ(class_of_arkit_label("tv monitor"), 0);  // ' ', '-' and '/' read as '_'
  EXPECT_EQ(class_of_arkit_label("table"), 1);
  EXPECT_EQ(class_of_arkit_label("bathtub"), 2);
  EXPECT_EQ(class_of_arkit_label("sofa"), 4);
  EXPECT_EQ(class_of_arkit_label("chair"), 5);
  EXPECT_EQ(class_of_arkit_label("cabinet"), 6);
  EXPECT_EQ(class_of_arkit_label("shelf"), 7);  // bookshelf
  for (const char* other : {"refrigerator", "stove", "bed", "sink", "washer", "toilet", "oven", "dishwasher",
                            "fireplace", "stool", "lamp", "Chair"})
    EXPECT_EQ(class_of_arkit_label(other), -1) << other;
}

TEST_F(ArkitAnnotationReader, AxesGiveTheKnownYawAndSizeOrder) {
  const ArkitAnnotation a = read_arkit_annotation(write(json{
      // A sofa 2 m long along its first axis, turned by 30 degrees.
      TinyCapture::box("sofa", {1, 2, 0.4}, {2.0, 0.9, 0.8}, turned(30 * kDeg)),
      // Turned by -30 degrees: the same box as one turned by 150 (yaws are wrapped into [0, pi)).
      TinyCapture::box("table", {0, 0, 0.37}, {1.2, 0.7, 0.74}, turned(-30 * kDeg)),
      TinyCapture::box("bed", {3, 3, 0.3}, {2, 1.6, 0.6}, turned(0)),
      // Its first axis up: a 0.8 m tall cabinet whose second axis (1.5 m) heads 60 degrees.
      TinyCapture::box(
          "cabinet", {-1, 0, 0.4}, {0.8, 1.5, 0.5},
          {0, 0, 1, std::cos(60 * kDeg), std::sin(60 * kDeg), 0, -std::sin(60 * kDeg), std::cos(60 * kDeg), 0}),
      // A chair stored with its vertical axis pointing down, tilted by 3 degrees about x.
      TinyCapture::box(
          "chair", {0, 1, 0.45}, {0.5, 0.55, 0.9},
          {1, 0, 0, 0, std::cos(3 * kDeg), std::sin(3 * kDeg), 0, std::sin(3 * kDeg), -std::cos(3 * kDeg)}),
  }));
  EXPECT_EQ(a.other_labels, 1u);  // the bed
  ASSERT_EQ(a.boxes.size(), 4u);
  const ArkitBox& sofa = a.boxes[0];
  EXPECT_EQ(sofa.class_id, 4);
  EXPECT_EQ(sofa.label, "sofa");
  EXPECT_EQ(sofa.uid, "sofa-1");
  EXPECT_EQ(sofa.box.center, (std::array<double, 3>{1, 2, 0.4}));
  EXPECT_EQ(sofa.box.size, (std::array<double, 3>{2.0, 0.9, 0.8}));
  EXPECT_NEAR(sofa.box.yaw, 30 * kDeg, 1e-12);
  EXPECT_NEAR(sofa.tilt_deg, 0, 1e-9);

  EXPECT_NEAR(a.boxes[1].box.yaw, 150 * kDeg, 1e-12);
  EXPECT_EQ(a.boxes[1].box.size, (std::array<double, 3>{1.2, 0.7, 0.74}));

  // The vertical axis becomes z, the one after it in the cycle x.
  const ArkitBox& cabinet = a.boxes[2];
  EXPECT_EQ(cabinet.box.size, (std::array<double, 3>{1.5, 0.5, 0.8}));
  EXPECT_NEAR(cabinet.box.yaw, 60 * kDeg, 1e-12);
  EXPECT_NEAR(cabinet.tilt_deg, 90, 1e-9);

  const ArkitBox& chair = a.boxes[3];
  EXPECT_EQ(chair.box.size, (std::array<double, 3>{0.5, 0.55, 0.9}));
  EXPECT_NEAR(chair.box.yaw, 0, 1e-12);
  EXPECT_NEAR(chair.tilt_deg, 3, 1e-9);
}

TEST_F(ArkitAnnotationReader, MalformedFileNamesTheFileAndKey) {
  const auto error = [&](const std::string& text) {
    const auto p = write(text);
    return error_of([&] { read_arkit_annotation(p); });
  };
  const std::string file = (dir() / "41254925_3dod_annotation.json").string();
  const std::string obb = file + ": data[0].segments.obbAligned.";
  const auto chair = [](const std::string& obb_members) {
    return R"({"data": [{"label": "chair", "segments": {"obbAligned": {)" + obb_members + "}}}]}";
  };
  const std::string axes = R"("normalizedAxes": [1, 0, 0, 0, 1, 0, 0, 0, 1])";
  EXPECT_EQ(error(R"({"data": [{"label": "chair", "segm)").find(file + ": not valid JSON"), 0u);
  EXPECT_EQ(error(R"({"skipped": true})"), file + ": missing \"data\"");
  EXPECT_EQ(error(R"({"data": [{"segments": {}}]})"), file + ": data[0]: missing \"label\"");
  EXPECT_EQ(error(R"({"data": [{"label": "chair", "segments": {}}]})"),
            file + ": data[0].segments: missing \"obbAligned\"");
  EXPECT_EQ(error(chair(R"("centroid": [0, 0, 0], "axesLengths": [1, 1], )" + axes)),
            obb + "axesLengths: expected 3 numbers");
  EXPECT_EQ(error(chair(R"("centroid": [0, 0, 1e12], "axesLengths": [1, 1, 1], )" + axes)),
            obb + "centroid: expected 3 numbers within +-100000 m, got [0,0,1000000000000.0]");
  EXPECT_EQ(error(chair(R"("centroid": [0, 0, 0], "axesLengths": [1, 0, 1], )" + axes)),
            obb + "axesLengths: expected lengths > 0, got [1,0,1]");
  EXPECT_EQ(error(chair(R"("centroid": [0, 0, 0], "axesLengths": [1, 1, 1], "normalizedAxes": [1, 0, 0])")),
            obb + "normalizedAxes: expected 9 numbers");
  EXPECT_EQ(
      error(chair(R"("centroid": [0, 0, 0], "axesLengths": [1, 1, 1], "normalizedAxes": [2, 0, 0, 0, 1, 0, 0, 0, 1])")),
      obb + "normalizedAxes: expected 9 numbers of an orthonormal 3x3 matrix (row-major), got [2,0,0,0,1,0,0,0,1]");
  // A label without an odam class is skipped before its box is read.
  EXPECT_EQ(error(R"({"data": [{"label": "bed", "segments": {}}]})"), "(no error)");
}

}  // namespace
}  // namespace odam::io
