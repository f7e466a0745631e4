#include "host/backend/gltf_file.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "host/backend/mesh.h"
#include "host/core/class_colors.h"
#include "host/core/classes.h"
#include "host/detector/output_files.h"
#include "host/io/atomic_file.h"

namespace odam::backend {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian, written in host order");

// glTF constants (glTF 2.0 specification, 3.6 and 3.7).
constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963, kTriangles = 4;
constexpr uint32_t kGlbMagic = 0x46546C67, kChunkJson = 0x4E4F534A, kChunkBin = 0x004E4942;

template <typename T>
void put(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

// The sRGB transfer function undone: glTF base colours are linear.
double linear(uint8_t srgb) {
  const double c = srgb / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

nlohmann::ordered_json material(int64_t class_id) {
  const Rgb c = odam::class_color(class_id);
  return {{"name", odam::class_name(uint32_t(class_id))},
          {"pbrMetallicRoughness",
           {{"baseColorFactor", {linear(c[0]), linear(c[1]), linear(c[2]), 1.0}},
            {"metallicFactor", 0.0},
            {"roughnessFactor", 1.0}}}};
}

}  // namespace

std::string glb_contents(std::span<const MappedObject> objects) {
  using json = nlohmann::ordered_json;
  json nodes = json::array(), meshes = json::array(), materials = json::array(), accessors = json::array(),
       views = json::array();
  std::map<uint32_t, size_t> material_of_class;
  std::string bin;
  json children = json::array();
  for (const MappedObject& o : objects) {
    const Mesh m = mesh(o.fit.shape);
    std::array<float, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    const size_t position_offset = bin.size();
    for (const Eigen::Vector3d& v : m.vertices)
      for (int k = 0; k < 3; ++k) {
        const float f = float(v[k]);
        lo[size_t(k)] = std::min(lo[size_t(k)], f);
        hi[size_t(k)] = std::max(hi[size_t(k)], f);
        put(bin, f);
      }
    const size_t index_offset = bin.size();
    for (const auto& t : m.triangles)
      for (const uint32_t i : t) put(bin, i);
    views.push_back({{"buffer", 0},
                     {"byteOffset", position_offset},
                     {"byteLength", index_offset - position_offset},
                     {"target", kArrayBuffer}});
    views.push_back({{"buffer", 0},
                     {"byteOffset", index_offset},
                     {"byteLength", bin.size() - index_offset},
                     {"target", kElementArrayBuffer}});
    accessors.push_back({{"bufferView", views.size() - 2},
                         {"componentType", kFloat},
                         {"count", m.vertices.size()},
                         {"type", "VEC3"},
                         {"min", lo},
                         {"max", hi}});
    accessors.push_back({{"bufferView", views.size() - 1},
                         {"componentType", kUnsignedInt},
                         {"count", 3 * m.triangles.size()},
                         {"type", "SCALAR"}});

    if (!material_of_class.count(o.class_id)) {
      material_of_class[o.class_id] = materials.size();
      materials.push_back(material(o.class_id));
    }
    const std::string cls = odam::class_name(o.class_id);
    meshes.push_back({{"name", cls},
                      {"primitives",
                       {{{"attributes", {{"POSITION", accessors.size() - 2}}},
                         {"indices", accessors.size() - 1},
                         {"material", material_of_class[o.class_id]},
                         {"mode", kTriangles}}}}});
    json extras = {{"id", o.id}, {"class", cls}, {"class_id", o.class_id}, {"n_views", o.fit.usable_views}};
    if (o.score >= 0) extras["score"] = o.score;
    children.push_back(1 + nodes.size());
    nodes.push_back({{"name", cls + " " + std::to_string(o.id)}, {"mesh", meshes.size() - 1}, {"extras", extras}});
  }
  // Rotation by -90 degrees about x as a quaternion (x, y, z, w): z-up to y-up.
  json root = {{"name", "odam map"}, {"rotation", {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}}};
  if (!children.empty()) root["children"] = children;
  nodes.insert(nodes.begin(), root);

  json gltf = {{"asset", {{"version", "2.0"}, {"generator", "odam"}}},
               {"scene", 0},
               {"scenes", {{{"nodes", {0}}}}},
               {"nodes", nodes}};
  if (!objects.empty()) {
    gltf["meshes"] = meshes;
    gltf["materials"] = materials;
    gltf["accessors"] = accessors;
    gltf["bufferViews"] = views;
    gltf["buffers"] = {{{"byteLength", bin.size()}}};
  }
  // GLB: a 12-byte header, then the JSON chunk padded with spaces and the binary chunk padded
  // with zeros, each to a multiple of 4 bytes (glTF 2.0 specification, 4.4).
  std::string text = gltf.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  bin.append((4 - bin.size() % 4) % 4, '\0');
  const size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  std::string out;
  put(out, kGlbMagic);
  put(out, uint32_t(2));
  put(out, uint32_t(total));
  put(out, uint32_t(text.size()));
  put(out, kChunkJson);
  out += text;
  if (!bin.empty()) {
    put(out, uint32_t(bin.size()));
    put(out, kChunkBin);
    out += bin;
  }
  return out;
}

void write_glb(const std::filesystem::path& path, std::span<const MappedObject> objects) {
  io::write_file_atomically(path, glb_contents(objects));
}

}  // namespace odam::backend
