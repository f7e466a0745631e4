#pragma once
// The building blocks of the furniture: boxes, cylinders and super-quadrics, added to a mesh in
// place. `pose` moves the primitive's own frame into the mesh's frame; the solid-texture
// coordinate is the position in the mesh's frame, so a texture runs on across an object's parts.
#include <Eigen/Geometry>
#include <array>

#include "host/synth/mesh.h"

namespace odam::synth {

struct Surface {
  Eigen::Vector3f colour;
  uint16_t material = 0;
};

// The box [lo, hi] of its own frame (flat-shaded faces).
void add_box(Mesh& mesh, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Surface& s,
             const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity());

// The flat quad a, b, c, d (in order around it) facing `normal`.
void add_quad(Mesh& mesh, const std::array<Eigen::Vector3f, 4>& corners, const Eigen::Vector3f& normal,
              const Surface& s);

// A closed cylinder of its own z axis from z = 0 to `height`, around x = y = 0.
void add_cylinder(Mesh& mesh, float radius, float height, const Surface& s,
                  const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity(), int segments = 16);

// The super-quadric |x/a1|^(2/e2) + |y/a2|^(2/e2))^(e2/e1) + |z/a3|^(2/e1) = 1 around the origin
// (e1 shapes the vertical profile, e2 the horizontal one: 1 is round, near 0 is boxy).
void add_superquadric(Mesh& mesh, const Eigen::Vector3f& semi_axes, float e1, float e2, const Surface& s,
                      const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity(), int rings = 10, int segments = 16);

// A new material in `mesh`, and the surface of that material in `colour`.
inline Surface make_surface(Mesh& mesh, const Eigen::Vector3f& colour, Pattern pattern = Pattern::Plain,
                            float scale = 1) {
  return {colour, mesh.add_material({pattern, scale, colour * 0.5f})};
}

// A translation, the common pose.
inline Eigen::Isometry3f at(float x, float y, float z) { return Eigen::Isometry3f(Eigen::Translation3f(x, y, z)); }

}  // namespace odam::synth
