#include "host/io/scan2cad.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>

#include "host/core/classes.h"
#include "host/core/limits.h"
#include "host/io/cad_box.h"
#include "host/io/json_fields.h"
#include "runtime/error.h"

namespace odam::io {
namespace {

using nlohmann::json;

// docs/released-code.md, "Classes": the synsets of class ids 0..7.
constexpr std::array<std::string_view, kNumClasses> kSynsets = {"03211117", "04379243", "02808440", "02747177",
                                                                "04256520", "03001627", "02933112", "02871439"};

struct Trs {
  std::array<double, 3> translation{}, scale{};
  std::array<double, 4> rotation{};
};

Trs read_trs(const json& parent, const JsonWhere& where) {
  const JsonWhere w = where / "trs";
  const json& trs = json_member(parent, "trs", where);
  Trs t;
  t.translation = json_numbers<3>(json_member(trs, "translation", w), w / "translation");
  t.rotation = json_numbers<4>(json_member(trs, "rotation", w), w / "rotation");
  t.scale = json_numbers<3>(json_member(trs, "scale", w), w / "scale");
  if (Eigen::Vector4d(t.rotation[0], t.rotation[1], t.rotation[2], t.rotation[3]).norm() < 1e-9)
    (w / "rotation").fail("expected a quaternion [w, x, y, z] of non-zero norm");
  return t;
}

Eigen::Matrix4d matrix(const Trs& t) { return trs_matrix(t.translation, t.rotation, t.scale); }

}  // namespace

int class_of_synset(std::string_view synset) {
  const auto it = std::find(kSynsets.begin(), kSynsets.end(), synset);
  return it == kSynsets.end() ? -1 : int(it - kSynsets.begin());
}

Scan2CadAnnotations::Scan2CadAnnotations(const std::filesystem::path& annotations)
    : path_(annotations), root_(parse_json_file(annotations)) {
  const JsonWhere top{path_.string(), ""};
  json_array(root_, top);
  for (size_t i = 0; i < root_.size(); ++i)
    index_.emplace(json_text(json_member(root_[i], "id_scan", top[i]), top[i] / "id_scan"), i);
}

Scan2CadScene read_scan2cad(const std::filesystem::path& annotations, const std::string& scene,
                            const Scan2CadOptions& options) {
  return Scan2CadAnnotations(annotations).scene(scene, options);
}

Scan2CadScene Scan2CadAnnotations::scene(const std::string& scene, const Scan2CadOptions& options) const {
  const JsonWhere top{path_.string(), ""};
  const auto found = index_.find(scene);
  if (found == index_.end())
    top.fail("no entry with \"id_scan\" '" + scene + "' (" + std::to_string(root_.size()) + " entries)");
  const json& entry = root_[found->second];
  const JsonWhere we = top[found->second];
  const Trs scan = read_trs(entry, we);
  if (*std::min_element(scan.scale.begin(), scan.scale.end()) <= 0)
    (we / "trs" / "scale").fail("expected positive scales (the scan's trs is inverted)");
  const Eigen::Matrix4d scan_to_world = options.axis_alignment * matrix(scan).inverse();

  Scan2CadScene out;
  const json& models = json_array(json_member(entry, "aligned_models", we), we / "aligned_models");
  for (size_t m = 0; m < models.size(); ++m) {
    const JsonWhere w = (we / "aligned_models")[m];
    const int class_id = class_of_synset(json_text(json_member(models[m], "catid_cad", w), w / "catid_cad"));
    if (class_id < 0) {
      ++out.other_classes;
      continue;
    }
    const Trs cad = read_trs(models[m], w);
    const std::array<double, 3> bbox = json_numbers<3>(json_member(models[m], "bbox", w), w / "bbox");
    if (std::any_of(bbox.begin(), bbox.end(), [](double b) { return b < 0; }))
      (w / "bbox").fail("expected half extents >= 0");
    if (*std::min_element(cad.scale.begin(), cad.scale.end()) < 1e-3) {
      ++out.degenerate;
      continue;
    }
    Eigen::Matrix4d model_to_world = scan_to_world * matrix(cad);
    if (options.model_center) {
      const std::array<double, 3> c = json_numbers<3>(json_member(models[m], "center", w), w / "center");
      model_to_world.block<3, 1>(0, 3) += model_to_world.block<3, 3>(0, 0) * Eigen::Vector3d(c[0], c[1], c[2]);
    }
    const UprightBox placed = upright_box(model_to_world, bbox);
    const auto beyond = [](const std::array<double, 3>& v, double bound) {
      return !std::all_of(v.begin(), v.end(), [&](double x) { return std::abs(x) <= bound; });
    };
    if (beyond(placed.box.center, kMaxDistance) || beyond(placed.box.size, kMaxObjectSize))
      w.fail(
          "its box lands beyond 1e5 m from the origin or is larger than 1e3 m (the scan's or the model's trs is "
          "absurd)");
    Scan2CadBox b;
    b.class_id = class_id;
    b.box = placed.box;
    b.tilt_deg = placed.tilt_deg;
    if (const json* id = json_optional(models[m], "id_cad")) b.cad_id = json_text(*id, w / "id_cad");
    out.boxes.push_back(std::move(b));
  }
  return out;
}

}  // namespace odam::io
