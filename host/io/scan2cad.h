#pragma once
// Ground truth from Scan2CAD's full_annotations.json, by the released evaluation's transform
// chain (docs/released-code.md, "Evaluation"; docs/data.md): for each aligned model of the 8
// evaluation classes with min(scale) >= 1e-3, the box of half extents `bbox` scaled by the
// model's trs, placed by it, taken into the scan by the inverse of the scan's trs and into the
// aligned world by ScanNet's axisAlignment.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "host/core/box3d.h"

namespace odam::io {

// The evaluation class of a ShapeNet synset ("03001627" -> chair), or -1.
int class_of_synset(std::string_view synset);

struct Scan2CadBox {
  int class_id = -1;
  Box3D box;            // world frame, the box convention of docs/files.md
  double tilt_deg = 0;  // the model's up axis against world +z
  std::string cad_id;   // id_cad, for messages
};

struct Scan2CadScene {
  std::vector<Scan2CadBox> boxes;  // in annotation order
  size_t other_classes = 0;        // aligned models of classes outside the 8
  size_t degenerate = 0;           // of the 8 classes, skipped for min(scale) < 1e-3
};

struct Scan2CadOptions {
  Eigen::Matrix4d axis_alignment = Eigen::Matrix4d::Identity();
  // Centre each box on the model's bounding box ("center", model coordinates) instead of the
  // model origin. The released evaluation does not, which puts some boxes tens of centimetres
  // off their object (docs/data.md); false reproduces the benchmark.
  bool model_center = false;
};

// full_annotations.json, parsed once for the scenes of a list (odam batch, gt-from-scan2cad --list).
class Scan2CadAnnotations {
 public:
  // Throws Error naming the file when it is not a JSON array of entries with a text "id_scan".
  explicit Scan2CadAnnotations(const std::filesystem::path& annotations);
  bool has(const std::string& scene) const { return index_.count(scene) != 0; }
  // The first entry with "id_scan" == scene. Throws Error naming the file and the key (e.g.
  // "full_annotations.json: [4].aligned_models[2].trs.rotation: expected 4 numbers") on a
  // malformed entry, and when no entry has that scene.
  Scan2CadScene scene(const std::string& scene, const Scan2CadOptions& options = {}) const;

 private:
  std::filesystem::path path_;
  nlohmann::json root_;
  std::map<std::string, size_t> index_;  // id_scan -> its first entry
};

// One scene of a file: Scan2CadAnnotations(annotations).scene(scene, options).
Scan2CadScene read_scan2cad(const std::filesystem::path& annotations, const std::string& scene,
                            const Scan2CadOptions& options = {});

}  // namespace odam::io
