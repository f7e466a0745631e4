#include "host/backend/map_reader.h"

#include <string>

#include "host/core/limits.h"
#include "host/io/json_fields.h"

namespace odam::backend {
namespace {

using nlohmann::json;
using Where = io::JsonWhere;

Eigen::Vector3d vector3(const json& v, const Where& w, double bound, const char* unit) {
  const auto a = io::json_bounded<3>(v, w, bound, unit);
  return {a[0], a[1], a[2]};
}

uint32_t index_value(const json& v, const Where& w) {
  const std::int64_t i = io::json_integer(v, w);
  if (i < 0 || i > std::int64_t(UINT32_MAX)) w.fail("expected an integer from 0 to 2^32 - 1");
  return uint32_t(i);
}

Box3D box(const json& v, const Where& w) {
  Box3D b;
  b.center = io::json_bounded<3>(io::json_member(v, "center", w), w / "center", kMaxDistance, "m");
  b.size = io::json_bounded<3>(io::json_member(v, "size", w), w / "size", kMaxObjectSize, "m");
  for (const double s : b.size)
    if (s < 0) (w / "size").fail("expected sizes >= 0");
  b.yaw = io::json_angle(io::json_member(v, "yaw", w), w / "yaw");
  return b;
}

MappedObject object(const json& o, const Where& w) {
  MappedObject m;
  m.id = index_value(io::json_member(o, "id", w), w / "id");
  m.class_id = index_value(io::json_member(o, "class_id", w), w / "class_id");
  SuperQuadric& q = m.fit.shape;
  q.center = vector3(io::json_member(o, "center", w), w / "center", kMaxDistance, "m");
  q.axes = vector3(io::json_member(o, "axes", w), w / "axes", kMaxObjectSize, "m");
  if (q.axes.minCoeff() <= 0) (w / "axes").fail("expected semi-axes > 0");
  const auto e = io::json_numbers<2>(io::json_member(o, "epsilon", w), w / "epsilon");
  if (e[0] <= 0 || e[1] <= 0) (w / "epsilon").fail("expected exponents > 0");
  q.epsilon = {e[0], e[1]};
  // A full-rotation fit writes its angle-axis; an upright one only its yaw.
  if (const json* r = io::json_optional(o, "rotation"))
    q.rotation = vector3(*r, w / "rotation", kMaxAngle, "rad");
  else
    q.rotation = {0, 0, io::json_angle(io::json_member(o, "yaw", w), w / "yaw")};
  m.fit.box = box(io::json_member(o, "box", w), w / "box");
  const json& frames = io::json_array(io::json_member(o, "observations", w), w / "observations");
  for (size_t k = 0; k < frames.size(); ++k) m.frames.push_back(index_value(frames[k], (w / "observations")[k]));
  m.fit.usable_views = int(io::json_integer(io::json_member(o, "n_views", w), w / "n_views"));
  const json& optimised = io::json_member(o, "optimised", w);
  if (!optimised.is_boolean()) (w / "optimised").fail("expected true or false");
  m.fit.optimised = optimised.get<bool>();
  if (const json* s = io::json_optional(o, "score")) m.score = io::json_number(*s, w / "score");
  return m;
}

}  // namespace

MapFile read_map(const std::filesystem::path& path) {
  const Where file{path.string(), ""};
  const json root = io::parse_json_file(path);
  if (!root.is_object()) file.fail("expected a JSON object at the top level");
  const json& objects = io::json_array(io::json_member(root, "objects", file), file / "objects");
  MapFile out;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Where w = (file / "objects")[i];
    if (!objects[i].is_object()) w.fail("expected an object");
    out.objects.push_back(object(objects[i], w));
  }
  if (const json* meta = io::json_optional(root, "meta")) {
    io::json_object(*meta, file / "meta");
    out.meta = nlohmann::ordered_json::parse(meta->dump());
  }
  return out;
}

}  // namespace odam::backend
