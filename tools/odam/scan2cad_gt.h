#pragma once
// Scan2CAD annotations as the ground truth odam scores against: what odam gt-from-scan2cad
// writes and odam batch --scan2cad scores each scene of a list with.
#include <filesystem>
#include <string>
#include <vector>

#include "host/eval/protocol.h"
#include "host/io/scan2cad.h"

namespace odam::cli {

struct SceneGroundTruth {
  std::vector<eval::GroundTruth> boxes;  // of the 8 evaluation classes, in annotation order
  io::Scan2CadScene scan2cad;            // with the counts of what was skipped
  std::filesystem::path alignment;       // scene_folder_ground_truth's alignment file, "" for none
};

// The scene's boxes under `options` (its axis alignment among them). Throws Error as
// Scan2CadAnnotations::scene does.
SceneGroundTruth scan2cad_ground_truth(const io::Scan2CadAnnotations& annotations, const std::string& scene,
                                       const io::Scan2CadOptions& options);

// The same, aligned as the scene's folder says (io::find_axis_alignment: FOLDER/axis_alignment.txt,
// else ScanNet's FOLDER/<scene>.txt); without either, the boxes stay in the scan's frame.
SceneGroundTruth scene_folder_ground_truth(const io::Scan2CadAnnotations& annotations, const std::string& scene,
                                           const std::filesystem::path& folder, io::Scan2CadOptions options);

// "scene0011_00: 7 boxes (table 1, chair 6); skipped 3 of other classes, 0 with min(scale) < 1e-3"
std::string describe(const std::string& scene, const SceneGroundTruth& gt);

}  // namespace odam::cli
