#include "host/backend/ply_file.h"

#include "host/backend/mesh.h"
#include "host/core/class_colors.h"

namespace odam::backend {
namespace {

constexpr const char* kComment = "odam objects: one super-quadric mesh per map object, coloured by class";

}  // namespace

io::PlyMesh objects_mesh(std::span<const MappedObject> objects) {
  io::PlyMesh out;
  for (const MappedObject& o : objects) {
    const Mesh m = mesh(o.fit.shape);
    const uint32_t base = uint32_t(out.positions.size());
    const Rgb c = class_color(o.class_id);
    for (const Eigen::Vector3d& v : m.vertices) {
      out.positions.push_back(v);
      out.colours.push_back(Eigen::Vector3f(c[0], c[1], c[2]) / 255.f);
      out.labels.push_back(int32_t(o.id));
    }
    for (const auto& t : m.triangles) out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  return out;
}

std::string ply_contents(std::span<const MappedObject> objects, io::PlyEncoding encoding) {
  return io::ply_contents(objects_mesh(objects), encoding, kComment, "object");
}

void write_ply(const std::filesystem::path& path, std::span<const MappedObject> objects, io::PlyEncoding encoding) {
  io::write_ply(path, objects_mesh(objects), encoding, kComment, "object");
}

}  // namespace odam::backend
