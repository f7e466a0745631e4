// --mesh: the PLY reader (ascii and binary agree), the trajectory generated inside the mesh's
// bounds, and the rendered colours and instance ids of a handmade scan.
#include <gtest/gtest.h>

#include <cmath>

#include "host/synth/mesh_area.h"
#include "host/synth/render.h"
#include "host/synth/scan_mesh.h"
#include "host/synth/trajectory.h"
#include "tests/host/synth/ray_cast.h"
#include "tests/host/synth/tiny_mesh.h"
#include "tests/support/scratch_dir.h"

namespace odam::synth {
namespace {

using PlyMeshTest = odam::test::ScratchDirTest;

TEST_F(PlyMeshTest, AsciiAndBinaryReadTheSameMesh) {
  const ScanMesh a = read_scan(write("a.ply", test::tiny_ply(false)));
  const ScanMesh b = read_scan(write("b.ply", test::tiny_ply(true)));
  const auto v = test::tiny_vertices();
  for (const ScanMesh* m : {&a, &b}) {
    EXPECT_TRUE(m->has_colour);
    EXPECT_TRUE(m->has_instance);
    ASSERT_EQ(m->mesh.vertices.size(), v.size());
    ASSERT_EQ(m->mesh.triangles.size(), 2u + 12u);  // the floor quad becomes two triangles
    for (size_t i = 0; i < v.size(); ++i) {
      EXPECT_EQ(m->mesh.vertices[i].position, Eigen::Vector3f(v[i].x, v[i].y, v[i].z));
      // 128/255 in sRGB is 0.2158605 in linear light.
      if (v[i].r == 128) {
        EXPECT_NEAR(m->mesh.vertices[i].colour.x(), 0.2158605, 1e-6);
      }
    }
    for (size_t t = 0; t < m->mesh.triangles.size(); ++t) EXPECT_EQ(m->mesh.triangles[t].instance, t < 2 ? 0 : 5);
  }
  for (size_t i = 0; i < a.mesh.vertices.size(); ++i) EXPECT_EQ(a.mesh.vertices[i].colour, b.mesh.vertices[i].colour);
}

TEST_F(PlyMeshTest, TheScanStaysOverTheFloorAndSeesTheCube) {
  const ScanMesh ply = read_scan(write("tiny.ply", test::tiny_ply(true)));
  Scene scene;
  scene.mesh = ply.mesh;
  const auto poses = scan_trajectory(mesh_scan_area(scene.mesh, 1), 24, 2);
  ASSERT_EQ(poses.size(), 24u);
  const Pinhole cam = scannet_camera(160, 120);
  const Box3D cube{{2, 2, 0.3}, {0.6, 0.6, 0.6}, 0};
  int cube_pixels = 0;
  for (const auto& t_wc : poses) {
    const Eigen::Vector3d eye = t_wc.block<3, 1>(0, 3);
    EXPECT_GE(eye.z(), 1.19);
    EXPECT_LE(eye.z(), 1.71);
    // Over the floor, clear of its edge and of the cube by the 0.3 m margin (on a 10 cm grid).
    for (int a = 0; a < 2; ++a) {
      EXPECT_GT(eye[a], 0.2);
      EXPECT_LT(eye[a], 3.8);
    }
    EXPECT_GT(std::max(std::abs(eye.x() - 2), std::abs(eye.y() - 2)), 0.3 + 0.2);
    const Frame f = render_frame(scene, t_wc, cam, 1);
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const size_t i = size_t(v * cam.width + u);
        const int id = f.instance[i];
        ASSERT_TRUE(id == 0 || id == 5);
        const bool in_cube = test::hit_box(test::pixel_ray(t_wc, cam, u, v), cube, 1e-3).has_value();
        if (id == 5) {
          EXPECT_TRUE(in_cube);
          ++cube_pixels;
          // Unlit: the vertex colour as it was, sRGB (200, 30, 20), to within rounding.
          EXPECT_NEAR(f.rgb[3 * i], 200, 1);
          EXPECT_NEAR(f.rgb[3 * i + 1], 30, 1);
          EXPECT_NEAR(f.rgb[3 * i + 2], 20, 1);
        }
      }
  }
  // The camera looks at the instance most of the time.
  EXPECT_GT(cube_pixels, 24 * 300);
}

TEST_F(PlyMeshTest, MalformedFilesNameTheFileAndTheLine) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto message = [&](const std::string& text) {
    const auto path = write("bad.ply", text);
    try {
      read_scan(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (dir() / "bad.ply").string();
  EXPECT_EQ(message(header + "0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n"),
            file + ": line 11: 'zero' is not a number (vertex 1)");
  EXPECT_EQ(message(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
            file + ": face 0: vertex index 7 out of range (3 vertices)");
  EXPECT_EQ(message(header + "0 0 0\n1 0 0\n"), file + ": the file ends inside vertex 2");
  EXPECT_EQ(message("ply\nformat binary_big_endian 1.0\nend_header\n"),
            file + ": line 2: format 'binary_big_endian', expected ascii or binary_little_endian");
  EXPECT_EQ(message("PLY?\n"), file + ": line 1: expected 'ply'");
}

}  // namespace
}  // namespace odam::synth
