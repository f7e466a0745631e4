// The PLY writer's optional properties, read back by the reader in both encodings, and the
// header it writes for each.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "host/io/ply_file.h"
#include "tests/host/io/builders.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using PlyFile = odam::test::ScratchDirTest;
using test::error_of;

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

// Found by fuzzing (tests/fuzz/regressions/ply): a count no file can hold is refused before
// it is allocated, an element without properties is not looped over entry by entry, and a vertex
// index that is NaN or far out of range is refused before it is converted to an integer.
TEST_F(PlyFile, CorruptCountsAndIndicesAreRefused) {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const auto big =
      write("big.ply", "ply\nformat ascii 1.0\nelement vertex 64294967295\n" + xyz + "end_header\n0 0 0\n");
  EXPECT_EQ(error_of([&] { read_ply(big); }), big.string() +
                                                  ": element 'vertex' has 64294967295 entries of 3 properties, but "
                                                  "only 6 bytes follow the header (truncated file?)");

  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const PlyMesh m =
      read_ply(write("empty.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz +
                                      "element junk 1000000000000000000\n" + faces + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(m.triangles, (std::vector<std::array<uint32_t, 3>>{{0, 1, 2}}));

  for (const double index : {std::numeric_limits<double>::quiet_NaN(), -1e300}) {
    std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz +
                      "element face 1\nproperty list uchar double vertex_indices\nend_header\n";
    bin += std::string(9 * sizeof(float), '\0') + '\3';
    for (const double i : {0.0, 1.0, index}) bin.append(reinterpret_cast<const char*>(&i), sizeof i);
    const auto path = write("index.ply", bin);
    EXPECT_EQ(error_of([&] { read_ply(path); }), path.string() + ": face 0: vertex index " +
                                                     (std::isnan(index) ? "nan" : "-1.0000000000000001e+300") +
                                                     " out of range (3 vertices)");
  }
}

// Found by fuzzing (tests/fuzz/regressions/ply/face_list_beside_the_indices.ply): the values of a
// face's other lists are skipped, not converted to vertex indices.
TEST_F(PlyFile, AFacesOtherListsAreSkipped) {
  const PlyMesh m = read_ply(write("uv.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 1\nproperty list uchar double texcoord\n"
                                   "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                                   "3 3.3e151 -1 nan 3 0 1 2\n"));
  EXPECT_EQ(m.triangles, (std::vector<std::array<uint32_t, 3>>{{0, 1, 2}}));
}

}  // namespace
}  // namespace odam::io
