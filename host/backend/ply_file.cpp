#include "host/backend/ply_file.h"

#include <bit>
#include <cstdio>
#include <cstring>
#include <vector>

#include "host/backend/mesh.h"
#include "host/eval/class_colors.h"
#include "host/io/atomic_file.h"

namespace odam::backend {
namespace {

static_assert(std::endian::native == std::endian::little, "the binary PLY is written in host byte order");

template <typename T>
void put(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

std::string ply_contents(std::span<const MappedObject> objects, PlyEncoding encoding) {
  std::vector<Mesh> meshes;
  size_t vertices = 0, faces = 0;
  for (const MappedObject& o : objects) {
    meshes.push_back(mesh(o.fit.shape));
    vertices += meshes.back().vertices.size();
    faces += meshes.back().triangles.size();
  }
  const bool ascii = encoding == PlyEncoding::Ascii;
  std::string out = std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") + " 1.0\n" +
                    "comment odam objects: one super-quadric mesh per map object, coloured by class\n" +
                    "element vertex " + std::to_string(vertices) + "\n" +
                    "property float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int object\n"
                    "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (size_t i = 0; i < objects.size(); ++i) {
    const eval::Rgb c = eval::class_color(objects[i].class_id);
    for (const Eigen::Vector3d& v : meshes[i].vertices) {
      if (ascii) {
        char line[160];
        std::snprintf(line, sizeof line, "%.6g %.6g %.6g %u %u %u %u\n", v.x(), v.y(), v.z(), c[0], c[1], c[2], objects[i].id);
        out += line;
      } else {
        put(out, float(v.x()));
        put(out, float(v.y()));
        put(out, float(v.z()));
        for (const uint8_t ch : c) put(out, ch);
        put(out, int32_t(objects[i].id));
      }
    }
  }
  uint32_t base = 0;
  for (const Mesh& m : meshes) {
    for (const auto& t : m.triangles) {
      if (ascii) {
        out += "3 " + std::to_string(base + t[0]) + " " + std::to_string(base + t[1]) + " " + std::to_string(base + t[2]) + "\n";
      } else {
        put(out, uint8_t(3));
        for (const uint32_t k : t) put(out, int32_t(base + k));
      }
    }
    base += uint32_t(m.vertices.size());
  }
  return out;
}

void write_ply(const std::filesystem::path& path, std::span<const MappedObject> objects, PlyEncoding encoding) {
  io::write_file_atomically(path, ply_contents(objects, encoding));
}

}  // namespace odam::backend
