#include "host/synth/mesh.h"

#include <stdexcept>

namespace odam::synth {

uint16_t Mesh::add_material(const Material& m) {
  if (materials.size() >= 0xffff) throw std::invalid_argument("synth: more than 65535 materials in one mesh");
  materials.push_back(m);
  return uint16_t(materials.size() - 1);
}

void Mesh::append(const Mesh& m, const Eigen::Isometry3f& pose, int instance) {
  const uint32_t v0 = uint32_t(vertices.size());
  const size_t m0 = materials.size();
  if (m0 + m.materials.size() > 0xffff) throw std::invalid_argument("synth: more than 65535 materials in one mesh");
  materials.insert(materials.end(), m.materials.begin(), m.materials.end());
  vertices.reserve(vertices.size() + m.vertices.size());
  for (Vertex v : m.vertices) {
    v.position = pose * v.position;
    v.normal = pose.linear() * v.normal;
    vertices.push_back(v);
  }
  triangles.reserve(triangles.size() + m.triangles.size());
  for (Triangle t : m.triangles) {
    for (auto& i : t.v) i += v0;
    t.material = uint16_t(t.material + m0);
    if (instance >= 0) t.instance = uint16_t(instance);
    triangles.push_back(t);
  }
}

}  // namespace odam::synth
