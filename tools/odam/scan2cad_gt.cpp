#include "tools/odam/scan2cad_gt.h"

#include <map>

#include "host/core/classes.h"
#include "host/io/axis_alignment.h"

namespace odam::cli {

SceneGroundTruth scan2cad_ground_truth(const io::Scan2CadAnnotations& annotations, const std::string& scene,
                                       const io::Scan2CadOptions& options) {
  SceneGroundTruth out;
  out.scan2cad = annotations.scene(scene, options);
  for (const io::Scan2CadBox& b : out.scan2cad.boxes) out.boxes.push_back({scene, b.class_id, b.box});
  return out;
}

SceneGroundTruth scene_folder_ground_truth(const io::Scan2CadAnnotations& annotations, const std::string& scene,
                                           const std::filesystem::path& folder, io::Scan2CadOptions options) {
  const std::filesystem::path alignment = io::find_axis_alignment(folder, scene, options.axis_alignment);
  SceneGroundTruth gt = scan2cad_ground_truth(annotations, scene, options);
  gt.alignment = alignment;
  return gt;
}

std::string describe(const std::string& scene, const SceneGroundTruth& gt) {
  std::map<int, int> per_class;
  for (const auto& b : gt.boxes) ++per_class[b.class_id];
  std::string classes;
  for (const auto& [id, n] : per_class)
    classes += (classes.empty() ? "" : ", ") + std::string(kClassNames[size_t(id)]) + " " + std::to_string(n);
  return scene + ": " + std::to_string(gt.boxes.size()) + " boxes (" + (classes.empty() ? "none" : classes) +
         "); skipped " + std::to_string(gt.scan2cad.other_classes) + " of other classes, " +
         std::to_string(gt.scan2cad.degenerate) + " with min(scale) < 1e-3";
}

}  // namespace odam::cli
