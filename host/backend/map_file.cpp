#include "host/backend/map_file.h"

#include "host/core/classes.h"
#include "host/detector/output_files.h"
#include "host/io/atomic_file.h"

namespace odam::backend {
namespace {

nlohmann::ordered_json three(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::ordered_json map_json(std::span<const MappedObject> objects, const nlohmann::ordered_json& meta) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const MappedObject& o : objects) {
    const SuperQuadric& q = o.fit.shape;
    const Box3D& b = o.fit.box;
    nlohmann::ordered_json j = {{"id", o.id},
                                {"class", odam::class_name(o.class_id)},
                                {"class_id", o.class_id},
                                {"center", three(q.center)},
                                {"yaw", q.yaw()},
                                {"axes", three(q.axes)},
                                {"epsilon", {q.epsilon.x(), q.epsilon.y()}},
                                {"box", {{"center", b.center}, {"size", b.size}, {"yaw", b.yaw}}},
                                {"observations", o.frames},
                                {"tracks", o.tracks},
                                {"n_views", o.fit.usable_views},
                                {"optimised", o.fit.optimised}};
    if (q.rotation.head<2>().norm() > 1e-12) j["rotation"] = three(q.rotation);  // only a full-rotation fit tilts
    if (o.score >= 0) j["score"] = o.score;
    list.push_back(std::move(j));
  }
  return {{"objects", list}, {"meta", meta}};
}

void write_map(const std::filesystem::path& path, std::span<const MappedObject> objects,
               const nlohmann::ordered_json& meta) {
  io::write_file_atomically(path, map_json(objects, meta).dump(2) + "\n");
}

}  // namespace odam::backend
