#include "host/backend/observations_file.h"

#include <cmath>
#include <string>

#include "host/backend/json_matrix.h"
#include "host/core/classes.h"
#include "host/core/limits.h"
#include "host/io/json_fields.h"

namespace odam::backend {
namespace {

using io::JsonWhere;
using nlohmann::json;

// "class" (an evaluation class name or "class_<id>") and/or "class_id", agreeing when both are given.
uint32_t object_class(const json& o, const JsonWhere& w) {
  const json* name = io::json_optional(io::json_object(o, w), "class");
  const json* id = io::json_optional(o, "class_id");
  if (!name && !id) w.fail("expected \"class\" or \"class_id\"");
  int64_t from_id = -1, from_name = -1;
  if (id) {
    from_id = io::json_integer(*id, w / "class_id");
    if (from_id < 0) (w / "class_id").fail("expected a class id >= 0");
  }
  if (name) {
    const std::string n = io::json_text(*name, w / "class");
    from_name = odam::class_id_of(n);
    if (from_name < 0 && n.rfind("class_", 0) == 0 && n.size() > 6 &&
        n.find_first_not_of("0123456789", 6) == std::string::npos)
      from_name = std::stoll(n.substr(6));
    if (from_name < 0) (w / "class").fail("unknown class '" + n + "'");
  }
  if (name && id && from_name != from_id) w.fail("\"class\" and \"class_id\" " + std::to_string(from_id) + " disagree");
  return uint32_t(id ? from_id : from_name);
}

mapping::TrackEstimate average_of(const json& init, const JsonWhere& w) {
  mapping::TrackEstimate e;
  e.t_wo = io::json_bounded<3>(io::json_member(init, "center", w), w / "center", kMaxDistance, "m");
  e.dims = io::json_bounded<3>(io::json_member(init, "size", w), w / "size", kMaxObjectSize, "m");
  for (const double s : e.dims)
    if (!(s > 0)) (w / "size").fail("expected sizes > 0");
  e.yaw_wo = io::json_angle(io::json_member(init, "yaw", w), w / "yaw");
  return e;
}

View view_of(const json& obs, size_t index, const JsonWhere& w) {
  View v;
  v.t_wc = json_matrix(io::json_member(obs, "T_wc", w), 4, 4, w / "T_wc");
  if (!v.t_wc.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-9))
    (w / "T_wc").fail("expected a last row of 0 0 0 1");
  if (!(v.t_wc.block<3, 3>(0, 0).transpose() * v.t_wc.block<3, 3>(0, 0)).isIdentity(1e-4))
    (w / "T_wc").fail("expected a rotation in the upper-left 3x3");
  if (v.t_wc.block<3, 1>(0, 3).norm() > kMaxDistance) (w / "T_wc").fail("expected a camera within 1e5 m of the origin");
  v.box = io::json_bounded<4>(io::json_member(obs, "box", w), w / "box", kMaxPixelCoordinate, "px");
  if (v.box[2] < v.box[0] || v.box[3] < v.box[1]) (w / "box").fail("expected x1 <= x2 and y1 <= y2");
  const json* frame = io::json_optional(obs, "frame");
  const int64_t f = frame ? io::json_integer(*frame, w / "frame") : int64_t(index);
  if (f < 0 || f > int64_t(UINT32_MAX)) (w / "frame").fail("expected a frame id >= 0");
  v.frame = uint32_t(f);
  return v;
}

}  // namespace

FitInput read_fit_input(const std::filesystem::path& path) {
  const json root = io::parse_json_file(path);
  const JsonWhere top{path.string(), ""};
  FitInput in;
  in.camera.k = json_matrix(io::json_member(root, "K", top), 3, 3, top / "K");
  if (in.camera.k(1, 0) != 0 || in.camera.k(2, 0) != 0 || in.camera.k(2, 1) != 0 || in.camera.k(2, 2) != 1 ||
      !(in.camera.k(0, 0) > 0) || !(in.camera.k(1, 1) > 0))
    (top / "K").fail("expected pinhole intrinsics [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0");
  for (const char* key : {"width", "height"}) {
    const int64_t v = io::json_integer(io::json_member(root, key, top), top / key);
    if (v <= 0 || v > 1 << 20) (top / key).fail("expected a positive image size");
    (std::string(key) == "width" ? in.camera.width : in.camera.height) = uint32_t(v);
  }
  const json& objects = io::json_array(io::json_member(root, "objects", top), top / "objects");
  for (size_t i = 0; i < objects.size(); ++i) {
    const JsonWhere w = (top / "objects")[i];
    const json& o = objects[i];
    ObjectObservations obj;
    obj.class_id = object_class(o, w);
    obj.average = average_of(io::json_member(o, "init", w), w / "init");
    const json& list = io::json_array(io::json_member(o, "observations", w), w / "observations");
    for (size_t k = 0; k < list.size(); ++k) obj.views.push_back(view_of(list[k], k, (w / "observations")[k]));
    in.objects.push_back(std::move(obj));
  }
  return in;
}

}  // namespace odam::backend
