// odam gt-from-scan2cad: Scan2CAD's full_annotations.json as GT.json boxes in each scene's
// axis-aligned world frame (docs/data.md, "Scan2CAD"), for one scene or every scene of a list.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/error.h"
#include "host/eval/files.h"
#include "host/io/axis_alignment.h"
#include "host/io/file.h"
#include "host/io/scene_list.h"
#include "tools/odam/cli.h"
#include "tools/odam/scan2cad_gt.h"

namespace odam::cli {

namespace {

// One scene: --scene ID [--meta FILE] --out GT.json.
int one_scene(const Args& a, const io::Scan2CadAnnotations& annotations, io::Scan2CadOptions options) {
  std::string alignment_from = "identity (no --meta)";
  if (a.has("meta")) {
    const auto found = io::read_axis_alignment(a.get("meta"));
    if (!found) throw Error(a.get("meta") + ": no axisAlignment line");
    options.axis_alignment = *found;
    alignment_from = "from " + a.get("meta");
  }
  const std::string scene = a.get("scene");
  const SceneGroundTruth gt = scan2cad_ground_truth(annotations, scene, options);
  eval::write_ground_truth(a.get("out"), scene, gt.boxes);
  double max_tilt = 0;
  for (const auto& b : gt.scan2cad.boxes) max_tilt = std::max(max_tilt, b.tilt_deg);
  std::printf("%s\n", describe(scene, gt).c_str());
  std::printf("axis alignment %s; largest tilt of a model's up axis from +z: %.1f deg\n", alignment_from.c_str(),
              max_tilt);
  std::printf("wrote %s\n", a.get("out").c_str());
  return kExitOk;
}

// Every scene of --list: ROOT/<scene>'s alignment, OUT/<scene>.json.
int list_of_scenes(const Args& a, const io::Scan2CadAnnotations& annotations, const io::Scan2CadOptions& options) {
  const std::vector<std::string> scenes = io::read_scene_list(a.get("list"));
  const std::filesystem::path root = a.get("root"), out = a.get("out");
  if (!std::filesystem::is_directory(root)) throw Error(root.string() + ": not a folder (--root holds the scenes)");
  io::create_folder(out);
  std::vector<std::string> absent, unaligned;
  for (const std::string& scene : scenes) {
    if (!annotations.has(scene)) {
      absent.push_back(scene);
      continue;
    }
    const SceneGroundTruth gt = scene_folder_ground_truth(annotations, scene, root / scene, options);
    if (gt.alignment.empty()) unaligned.push_back(scene);
    eval::write_ground_truth(out / (scene + ".json"), scene, gt.boxes);
    std::printf("%s\n", describe(scene, gt).c_str());
  }
  if (!unaligned.empty())
    std::printf("no axis alignment under %s for %zu scene(s) (%s): their boxes stay in the scan's frame\n",
                root.c_str(), unaligned.size(), first_of(unaligned).c_str());
  if (!absent.empty())
    std::printf("no Scan2CAD entry for %zu scene(s) (%s): no GT written for them\n", absent.size(),
                first_of(absent).c_str());
  std::printf("wrote %zu GT file(s) to %s\n", scenes.size() - absent.size(), out.c_str());
  return kExitOk;
}

}  // namespace

int cmd_gt_from_scan2cad(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "model-center"}, {"annotations", "scene", "meta", "out", "list", "root"});
  if (a.has("help")) {
    std::printf(
        "usage: odam gt-from-scan2cad --annotations full_annotations.json --scene ID [--meta SCENE.txt] --out GT.json\n"
        "       odam gt-from-scan2cad --annotations full_annotations.json --list LIST --root DIR --out OUTDIR\n"
        "       [--model-center]\n"
        "Converts the Scan2CAD models of one scene, or of every scene of a list, to GT.json boxes as the released\n"
        "ODAM evaluation does: the 8 evaluation classes, models with min(scale) < 1e-3 skipped, box size\n"
        "2 * bbox * scale, placed by the model's trs, then the inverse of the scan's trs, then ScanNet's\n"
        "axisAlignment. Boxes are upright and turned by yaw.\n"
        "  --meta SCENE.txt   ScanNet's meta file with the axisAlignment line (or a 4x4 axis_alignment.txt);\n"
        "                     without it the alignment is the identity: boxes stay in the scan's frame\n"
        "  --list LIST        scene ids, one per line (ScanNet's scannetv2_val.txt); the annotations are read\n"
        "                     once, each scene's alignment comes from DIR/<scene>/axis_alignment.txt or\n"
        "                     DIR/<scene>/<scene>.txt (ScanNet's scans/ layout), and OUTDIR/<scene>.json is written\n"
        "  --model-center     centre each box on the model's bounding box; the released evaluation uses the model\n"
        "                     origin, which can put a box tens of centimetres off its object\n");
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional.front() + "'");
  const bool list = a.has("list");
  for (const char* key : {"annotations", "out"})
    if (!a.has(key)) throw std::invalid_argument(std::string("--") + key + " is required (see --help)");
  if (list && !a.has("root")) throw std::invalid_argument("--list needs --root DIR, the folder of the scenes");
  if (list && (a.has("scene") || a.has("meta")))
    throw std::invalid_argument("--list takes every scene of the list: leave out --scene and --meta");
  if (!list && !a.has("scene")) throw std::invalid_argument("--scene is required (see --help)");
  if (!list && a.has("root")) throw std::invalid_argument("--root goes with --list");

  io::Scan2CadOptions options;
  options.model_center = a.has("model-center");
  if (!list) io::check_output_file(a.get("out"));
  const io::Scan2CadAnnotations annotations(a.get("annotations"));
  return list ? list_of_scenes(a, annotations, options) : one_scene(a, annotations, options);
}

}  // namespace odam::cli
