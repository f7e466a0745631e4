// odam gt-from-scan2cad: one scene of Scan2CAD's full_annotations.json as GT.json boxes in the
// scene's axis-aligned world frame (docs/data.md, "Scan2CAD").
#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/classes.h"
#include "host/core/error.h"
#include "host/io/atomic_file.h"
#include "host/io/axis_alignment.h"
#include "host/io/scan2cad.h"
#include "tools/odam/cli.h"

namespace odam::cli {

int cmd_gt_from_scan2cad(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "model-center"}, {"annotations", "scene", "meta", "out"});
  if (a.has("help")) {
    std::printf(
        "usage: odam gt-from-scan2cad --annotations full_annotations.json --scene ID [--meta SCENE.txt] --out GT.json\n"
        "       [--model-center]\n"
        "Converts the Scan2CAD models of one scene to GT.json boxes as the released ODAM evaluation does: the 8\n"
        "evaluation classes, models with min(scale) < 1e-3 skipped, box size 2 * bbox * scale, placed by the model's\n"
        "trs, then the inverse of the scan's trs, then ScanNet's axisAlignment. Boxes are upright and turned by yaw.\n"
        "  --meta SCENE.txt   ScanNet's meta file with the axisAlignment line (or a 4x4 axis_alignment.txt);\n"
        "                     without it the alignment is the identity: boxes stay in the scan's frame\n"
        "  --model-center     centre each box on the model's bounding box; the released evaluation uses the model\n"
        "                     origin, which can put a box tens of centimetres off its object\n");
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional.front() + "'");
  for (const char* key : {"annotations", "scene", "out"})
    if (!a.has(key)) throw std::invalid_argument(std::string("--") + key + " is required (see --help)");

  io::Scan2CadOptions options;
  options.model_center = a.has("model-center");
  std::string alignment_from = "identity (no --meta)";
  if (a.has("meta")) {
    const auto found = io::read_axis_alignment(a.get("meta"));
    if (!found) throw Error(a.get("meta") + ": no axisAlignment line");
    options.axis_alignment = *found;
    alignment_from = "from " + a.get("meta");
  }
  const std::string scene = a.get("scene");
  const io::Scan2CadScene s = io::read_scan2cad(a.get("annotations"), scene, options);

  // One object per line, as the detections file writes its frames.
  std::string text = "{\"scene\": " + nlohmann::json(scene).dump() + ", \"objects\": [";
  std::map<int, int> per_class;
  double max_tilt = 0;
  for (size_t i = 0; i < s.boxes.size(); ++i) {
    const io::Scan2CadBox& b = s.boxes[i];
    const nlohmann::ordered_json o = {{"class", kClassNames[size_t(b.class_id)]},
                                      {"class_id", b.class_id},
                                      {"center", b.box.center},
                                      {"size", b.box.size},
                                      {"yaw", b.box.yaw}};
    text += (i == 0 ? "\n  " : ",\n  ") + o.dump();
    ++per_class[b.class_id];
    max_tilt = std::max(max_tilt, b.tilt_deg);
  }
  io::write_file_atomically(a.get("out"), text + "]}\n");

  std::string classes;
  for (const auto& [id, n] : per_class)
    classes += (classes.empty() ? "" : ", ") + std::string(kClassNames[size_t(id)]) + " " + std::to_string(n);
  std::printf("%s: %zu boxes (%s); skipped %zu of other classes, %zu with min(scale) < 1e-3\n", scene.c_str(),
              s.boxes.size(), classes.empty() ? "none" : classes.c_str(), s.other_classes, s.degenerate);
  std::printf("axis alignment %s; largest tilt of a model's up axis from +z: %.1f deg\n", alignment_from.c_str(),
              max_tilt);
  std::printf("wrote %s\n", a.get("out").c_str());
  return kExitOk;
}

}  // namespace odam::cli
