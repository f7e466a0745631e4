#include "host/io/arkit_annotation.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <utility>

#include "host/core/classes.h"
#include "host/core/limits.h"
#include "host/io/json_fields.h"
#include "host/io/upright_box.h"

namespace odam::io {
namespace {

using nlohmann::json;

// ARKitScenes' labels (threedod/benchmark_scripts/utils/taxonomy.py) that name an odam class.
constexpr std::array<std::pair<std::string_view, std::string_view>, 7> kLabelClasses = {{{"tv_monitor", "display"},
                                                                                         {"table", "table"},
                                                                                         {"bathtub", "bathtub"},
                                                                                         {"sofa", "sofa"},
                                                                                         {"chair", "chair"},
                                                                                         {"cabinet", "cabinet"},
                                                                                         {"shelf", "bookshelf"}}};

// The file's numbers are rounded; axes further from orthonormal than this are not a rotation.
constexpr double kAxesTolerance = 1e-2;

ArkitBox read_box(const json& entry, const JsonWhere& w) {
  const JsonWhere wo = w / "segments" / "obbAligned";
  const json& obb = json_member(json_member(entry, "segments", w), "obbAligned", w / "segments");
  const std::array<double, 3> centroid =
      json_bounded<3>(json_member(obb, "centroid", wo), wo / "centroid", kMaxDistance, "m");
  const std::array<double, 3> lengths =
      json_bounded<3>(json_member(obb, "axesLengths", wo), wo / "axesLengths", kMaxObjectSize, "m");
  if (std::any_of(lengths.begin(), lengths.end(), [](double l) { return l <= 0; }))
    (wo / "axesLengths").fail("expected lengths > 0, got " + obb["axesLengths"].dump());
  const std::array<double, 9> a = json_numbers<9>(json_member(obb, "normalizedAxes", wo), wo / "normalizedAxes");
  const Eigen::Matrix3d rows = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data());
  // A box is its own mirror image, so a determinant of -1 is as good as +1.
  if ((rows * rows.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kAxesTolerance)
    (wo / "normalizedAxes")
        .fail("expected 9 numbers of an orthonormal 3x3 matrix (row-major), got " + obb["normalizedAxes"].dump());
  std::array<Eigen::Vector3d, 3> directions = {rows.row(0).transpose(), rows.row(1).transpose(),
                                               rows.row(2).transpose()};
  // An axis's sign says nothing about a box; the third is taken upwards so that the tilt is its
  // angle from vertical, not 180 degrees for an axis stored pointing down.
  if (directions[2].z() < 0) directions[2] = -directions[2];
  const UprightBox upright =
      upright_box_of_axes(Eigen::Vector3d(centroid[0], centroid[1], centroid[2]), directions, lengths);
  ArkitBox b;
  b.box = upright.box;
  b.tilt_deg = upright.tilt_deg;
  return b;
}

}  // namespace

int class_of_arkit_label(std::string_view label) {
  std::string spelled(label);
  std::replace_if(
      spelled.begin(), spelled.end(), [](char c) { return c == ' ' || c == '-' || c == '/'; }, '_');
  for (const auto& [name, odam_class] : kLabelClasses)
    if (spelled == name) return class_id_of(odam_class);
  return -1;
}

ArkitAnnotation read_arkit_annotation(const std::filesystem::path& path) {
  const JsonWhere top{path.string(), ""};
  const json root = parse_json_file(path);
  const json& data = json_array(json_member(root, "data", top), top / "data");
  ArkitAnnotation out;
  for (size_t i = 0; i < data.size(); ++i) {
    const JsonWhere w = (top / "data")[i];
    const std::string label = json_text(json_member(data[i], "label", w), w / "label");
    const int class_id = class_of_arkit_label(label);
    if (class_id < 0) {
      ++out.other_labels;
      continue;
    }
    ArkitBox b = read_box(data[i], w);
    b.class_id = class_id;
    b.label = label;
    if (const json* uid = json_optional(data[i], "uid")) b.uid = json_text(*uid, w / "uid");
    out.boxes.push_back(std::move(b));
  }
  return out;
}

}  // namespace odam::io
