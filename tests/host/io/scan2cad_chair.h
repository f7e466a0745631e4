#pragma once
// A full_annotations.json of one scan holding one chair, for the CLI tests of gt-from-scan2cad
// and batch --scan2cad. Under the scan's usual -90 degree turn about x ((x, y, z) -> (x, -z, y)
// back into the scan), the chair at (1, 0.5, -2) lands at (1, 2, 0.5); its depth axis (model z)
// points along scan -y, yaw 90 degrees; its size is 2 * bbox along model (z, x, y): (0.5, 0.6, 0.9).
#include <string>

namespace odam::test {

inline std::string scan2cad_chair(const std::string& scene) {
  return R"([{"id_scan": ")" + scene + R"(",
  "trs": {"translation": [0, 0, 0], "rotation": [0.7071067811865476, -0.7071067811865476, 0, 0], "scale": [1, 1, 1]},
  "aligned_models": [{"catid_cad": "03001627", "bbox": [0.3, 0.45, 0.25], "center": [0, 0, 0],
    "trs": {"translation": [1, 0.5, -2], "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}}]}])";
}

}  // namespace odam::test
