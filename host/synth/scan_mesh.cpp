#include "host/synth/scan_mesh.h"

#include <cmath>
#include <string>

#include "host/core/error.h"

namespace odam::synth {
namespace {

float linear_light(float srgb) { return srgb <= 0.04045f ? srgb / 12.92f : std::pow((srgb + 0.055f) / 1.055f, 2.4f); }

}  // namespace

ScanMesh read_scan(const std::filesystem::path& path) { return scan_from_ply(io::read_ply(path), path.string()); }

ScanMesh scan_from_ply(const io::PlyMesh& ply, const std::string& source) {
  ScanMesh out;
  out.has_colour = !ply.colours.empty();
  out.has_instance = !ply.labels.empty();
  Mesh& mesh = out.mesh;
  mesh.add_material({Pattern::Unlit, 1, {0, 0, 0}});
  mesh.vertices.resize(ply.positions.size());
  for (size_t n = 0; n < ply.positions.size(); ++n) {
    const std::string where = source + ": vertex " + std::to_string(n);
    Vertex& vert = mesh.vertices[n];
    vert.position = ply.positions[n].cast<float>();
    if (!vert.position.allFinite()) throw Error(where + ": a coordinate is not finite");
    vert.normal = Eigen::Vector3f::UnitZ();
    vert.tex = vert.position;
    vert.colour = Eigen::Vector3f(0.7f, 0.7f, 0.7f);
    if (out.has_colour)
      for (int c = 0; c < 3; ++c) vert.colour[c] = linear_light(ply.colours[n][c]);
    if (out.has_instance && (ply.labels[n] < 0 || ply.labels[n] > 65535))
      throw Error(where + ": instance " + std::to_string(ply.labels[n]) + " is not in 0..65535");
  }
  for (const auto& v : ply.triangles) {
    Triangle t{v, 0, 0};
    if (out.has_instance) {
      const int32_t a = ply.labels[v[0]], b = ply.labels[v[1]], c = ply.labels[v[2]];
      t.instance = uint16_t(b == c ? b : a);  // the majority, else the first vertex's
    }
    mesh.triangles.push_back(t);
  }
  return out;
}

}  // namespace odam::synth
