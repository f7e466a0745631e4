// bake_scan on a scene whose answer is known by construction: a 4 m x 4 m floor, a ceiling facing
// down, a red box (instance 5) raised clear of the floor, one white light. Where the scan's points
// may lie, what it leaves out, how many points it keeps and how much its holes remove follow from
// the geometry and the style, not from the baker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "host/synth/primitives.h"
#include "host/synth/scan_bake.h"
#include "host/synth/scan_mesh.h"

namespace odam::synth {
namespace {

const Eigen::Vector3f kBoxLo(2.7f, 2.7f, 0.4f), kBoxHi(3.3f, 3.3f, 1.0f);
const Eigen::Vector3f kLight(1.0f, 1.0f, 2.0f);

Scene test_scene() {
  Scene s;
  const Surface grey = make_surface(s.mesh, {0.5f, 0.5f, 0.5f});
  add_quad(s.mesh, {Eigen::Vector3f(0, 0, 0), {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}, Eigen::Vector3f::UnitZ(), grey);
  add_quad(s.mesh, {Eigen::Vector3f(0, 0, 2.5f), {4, 0, 2.5f}, {4, 4, 2.5f}, {0, 4, 2.5f}}, -Eigen::Vector3f::UnitZ(),
           grey);
  Mesh box;
  add_box(box, kBoxLo, kBoxHi, make_surface(box, {0.8f, 0.1f, 0.1f}));
  s.mesh.append(box, Eigen::Isometry3f::Identity(), 5);
  s.lighting.lights.push_back({kLight, {1, 1, 1}, 3});
  return s;
}

ScanStyle no_holes_no_jitter() {
  ScanStyle st;
  st.jitter = 0;
  st.holes_per_m2 = 0;
  return st;
}

// Distance from p (inside or on the box) to the box's surface.
float depth_in_box(const Eigen::Vector3f& p) { return std::min((p - kBoxLo).minCoeff(), (kBoxHi - p).minCoeff()); }

float floor_area(const io::PlyMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const auto &p = m.positions[t[0]], &q = m.positions[t[1]], &r = m.positions[t[2]];
    if (m.labels[t[0]] == 0 && p.z() < 0.01 && q.z() < 0.01 && r.z() < 0.01) a += 0.5 * (q - p).cross(r - p).norm();
  }
  return float(a);
}

TEST(ScanBake, PointsLieOnTheSurfacesTheyWereSampledFrom) {
  const ScanStyle st = no_holes_no_jitter();
  const io::PlyMesh m = bake_scan(test_scene(), st, 1);
  ASSERT_FALSE(m.positions.empty());
  ASSERT_EQ(m.labels.size(), m.positions.size());
  ASSERT_EQ(m.colours.size(), m.positions.size());
  size_t box_points = 0;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3f p = m.positions[i].cast<float>();
    if (m.labels[i] == 5) {
      ++box_points;
      // A mean of points on the box's faces within one cell: inside the (convex) box, at most a
      // cell's diagonal from its surface.
      EXPECT_TRUE((p.array() >= kBoxLo.array() - 1e-5f).all() && (p.array() <= kBoxHi.array() + 1e-5f).all()) << i;
      EXPECT_LE(depth_in_box(p), st.cell * std::sqrt(3.f)) << i;
    } else {
      EXPECT_EQ(m.labels[i], 0) << i;
      EXPECT_NEAR(p.z(), 0, 1e-6) << i << ": a background point not on the floor";
      EXPECT_TRUE(p.x() >= -1e-5f && p.x() <= 4 + 1e-5f && p.y() >= -1e-5f && p.y() <= 4 + 1e-5f) << i;
    }
  }
  EXPECT_GT(box_points, 0u);
}

TEST(ScanBake, LeavesOutTheCeilingAndTheBoxBottom) {
  const io::PlyMesh m = bake_scan(test_scene(), no_holes_no_jitter(), 1);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_LT(m.positions[i].z(), 1.0 + 1e-5) << i << ": a point of the ceiling";
    // The bottom face (z = 0.4) alone would put points in its middle; the sides reach only its rim.
    const Eigen::Vector3d p = m.positions[i];
    if (m.labels[i] == 5 && p.z() < 0.41) {
      EXPECT_LT(depth_in_box(p.cast<float>()), 0.07f) << i;
    }
  }
}

TEST(ScanBake, KeepsOnePointPerOccupiedCell) {
  // The floor's 4 m side over 3.5 cm cells: 115 cells, all of them sampled at 2 cm.
  const ScanStyle st = no_holes_no_jitter();
  const io::PlyMesh m = bake_scan(test_scene(), st, 1);
  const size_t floor_points = size_t(std::count(m.labels.begin(), m.labels.end(), 0));
  const double cells = std::pow(std::ceil(4.0 / st.cell), 2);
  EXPECT_NEAR(double(floor_points), cells, 0.02 * cells);
  // The box's 5 faces that do not face down, 0.36 m^2 each (1.8 m^2), over the same cells.
  const size_t box_points = m.positions.size() - floor_points;
  EXPECT_GT(box_points, size_t(1.5 / (st.cell * st.cell)));
  EXPECT_LT(box_points, size_t(3.0 / (st.cell * st.cell)));
  // The floor stays whole: its triangles cover its 16 m^2 but for the half cell at its rim.
  EXPECT_NEAR(floor_area(m), 16.f, 16.f * 0.04f);
}

TEST(ScanBake, BakesTheLightIntoTheColours) {
  const io::PlyMesh m = bake_scan(test_scene(), no_holes_no_jitter(), 1);
  // The floor under the light against the farthest corner: inverse-square falloff and the angle.
  auto nearest = [&](const Eigen::Vector3d& q) {
    size_t best = 0;
    for (size_t i = 0; i < m.positions.size(); ++i)
      if ((m.positions[i] - q).norm() < (m.positions[best] - q).norm()) best = i;
    return best;
  };
  const size_t under = nearest({1, 1, 0}), far = nearest({4, 0, 0});
  EXPECT_GT(m.colours[under].x(), m.colours[far].x() + 0.1f);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float v = m.colours[i][c] * 255;
      EXPECT_NEAR(v, std::round(v), 1e-3) << i << ": not an 8-bit colour";
    }
    if (m.labels[i] == 5) {
      EXPECT_GT(m.colours[i].x(), 2 * m.colours[i].y()) << i << ": the box is red";
    } else {
      EXPECT_NEAR(m.colours[i].x(), m.colours[i].y(), 1.5f / 255) << i << ": the floor is grey";
    }
  }
}

TEST(ScanBake, HolesRemoveWhatTheirAreaPredicts) {
  // Holes of radius 10 cm at 1 per m^2 of the 17.8 m^2 kept: on the floor, 1 - exp(-pi r^2) = 3.1 %
  // of its area on average, less where a hole hangs over the floor's edge.
  ScanStyle st = no_holes_no_jitter();
  const float whole = floor_area(bake_scan(test_scene(), st, 1));
  st.holes_per_m2 = 1;
  st.hole_radius_min = st.hole_radius_max = 0.1f;
  double removed = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) removed += 1 - floor_area(bake_scan(test_scene(), st, seed)) / whole;
  removed /= 8;
  const double expected = 1 - std::exp(-std::numbers::pi * 0.01);
  // Each hole also takes the cells its rim cuts, about a cell's width around it.
  EXPECT_GT(removed, 0.5 * expected);
  EXPECT_LT(removed, 3.0 * expected);
}

TEST(ScanBake, TheSameSeedGivesTheSameScan) {
  const ScanStyle st;
  const io::PlyMesh a = bake_scan(test_scene(), st, 7), b = bake_scan(test_scene(), st, 7),
                    c = bake_scan(test_scene(), st, 8);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_NE(a.positions, c.positions);
}

TEST(ScanBake, RendersAsAUsersScanDoes) {
  // The mesh --mesh would read from the file: unlit, its colours in linear light, the box's
  // triangles instance 5.
  const io::PlyMesh m = bake_scan(test_scene(), ScanStyle{}, 1);
  const ScanMesh scan = scan_from_ply(m, "baked");
  EXPECT_TRUE(scan.has_colour);
  EXPECT_TRUE(scan.has_instance);
  ASSERT_EQ(scan.mesh.materials.size(), 1u);
  EXPECT_EQ(scan.mesh.materials[0].pattern, Pattern::Unlit);
  EXPECT_TRUE(std::any_of(scan.mesh.triangles.begin(), scan.mesh.triangles.end(),
                          [](const Triangle& t) { return t.instance == 5; }));
}

TEST(ScanBake, RejectsAStyleWithoutResolution) {
  ScanStyle st;
  st.cell = 0;
  EXPECT_THROW(bake_scan(test_scene(), st, 1), std::exception);
}

}  // namespace
}  // namespace odam::synth
