#pragma once
// odam batch's output folder (docs/pipeline.md, "Batches"):
//   DIR/batch.json                the settings every scene in DIR was run with
//   DIR/<scene>/                  odam run's output folder for the scene (map.json, gt.json, ...)
//   DIR/<scene>/run.log           what odam run printed
//   DIR/pooled.md, DIR/pooled.json  the scores pooled over the finished scenes
// A scene is finished when DIR/<scene>/map.json exists: odam run moves its outputs in only
// when it has written them all, so a scene cut short leaves none.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "host/eval/annotation_noise.h"
#include "host/eval/protocol.h"

namespace odam::pipeline {

class BatchFolder {
 public:
  explicit BatchFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path scene(const std::string& id) const { return dir_ / id; }
  std::filesystem::path log(const std::string& id) const { return scene(id) / "run.log"; }
  bool finished(const std::string& id) const;
  // The scene folders holding a map.json, by name.
  std::vector<std::string> finished_scenes() const;

  // Makes DIR and records `settings` in DIR/batch.json; when DIR already holds a batch, throws
  // Error unless it was run with the same settings (its maps would not pool with new ones).
  void claim(const nlohmann::json& settings) const;
  // DIR/batch.json; throws Error naming DIR when it is not a batch folder.
  nlohmann::json settings() const;

 private:
  std::filesystem::path dir_;
};

struct SceneScores {
  std::string scene;
  size_t objects = 0;
  std::optional<size_t> gt_boxes;            // none: the scene had no ground truth
  std::vector<eval::Evaluation> evaluation;  // at eval::kThresholds, when it had
};

struct BatchScores {
  std::vector<SceneScores> scenes;
  // Every scene with ground truth pooled, as the released evaluation pools its scenes: each
  // scene's predictions matched within the scene, the counts summed (released protocol).
  std::vector<eval::Evaluation> pooled;
  size_t scored = 0;  // scenes with ground truth
};

// Scores finished scene folders by their map.json and gt.json (its absence: no ground truth),
// the ground truth perturbed by `noise` (none by default). Throws Error naming the file on a
// missing or malformed map.
BatchScores score_scenes(const std::vector<std::filesystem::path>& scene_folders,
                         const eval::AnnotationNoise& noise = {});

// A row per scene, then the pooled tables (eval::format_table).
std::string format_scores(const BatchScores& scores);
nlohmann::ordered_json scores_json(const BatchScores& scores);

}  // namespace odam::pipeline
