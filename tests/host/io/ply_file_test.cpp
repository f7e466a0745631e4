// The PLY writer's optional properties, read back by the reader in both encodings, and the
// header it writes for each.
#include <gtest/gtest.h>

#include "host/io/ply_file.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using PlyFile = odam::test::ScratchDirTest;

PlyMesh square() {
  PlyMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0.25}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST_F(PlyFile, LabelsWithoutColoursRoundTripInBothEncodings) {
  PlyMesh m = square();
  m.labels = {7, 7, -3, 65536};
  for (const PlyEncoding e : {PlyEncoding::Ascii, PlyEncoding::Binary}) {
    const std::string text = ply_contents(m, e, "", "instance");
    EXPECT_EQ(text.find("red"), std::string::npos);
    EXPECT_NE(text.find("property int instance\n"), std::string::npos);
    const PlyMesh back = read_ply(write("m.ply", text));
    EXPECT_EQ(back.positions, m.positions);  // each value exact in float
    EXPECT_TRUE(back.colours.empty());
    EXPECT_EQ(back.labels, m.labels);
    EXPECT_EQ(back.triangles, m.triangles);
  }
}

TEST_F(PlyFile, ColoursAreWrittenAsBytesAndReadInZeroToOne) {
  PlyMesh m = square();
  m.colours = {{0, 0, 0}, {1, 1, 1}, {128 / 255.f, 0.6f / 255.f, 2.0f}, {-1, 0.2f, 0.4f}};
  const std::string text = ply_contents(m, PlyEncoding::Ascii, "a comment", "unused");
  EXPECT_NE(text.find("comment a comment\n"), std::string::npos);
  EXPECT_EQ(text.find("unused"), std::string::npos) << "no labels, so no label property";
  EXPECT_NE(text.find("\n1 1 0.5 128 1 255\n"), std::string::npos) << "rounded, clamped to 0..255";
  const PlyMesh back = read_ply(write("c.ply", text));
  ASSERT_EQ(back.colours.size(), 4u);
  EXPECT_FLOAT_EQ(back.colours[3].y(), 51 / 255.f);
  EXPECT_EQ(back.colours[1], Eigen::Vector3f(1, 1, 1));
}

}  // namespace
}  // namespace odam::io
