#include "host/pipeline/batch_folder.h"

#include <algorithm>
#include <cstdio>

#include "host/core/error.h"
#include "host/eval/files.h"
#include "host/eval/map_boxes.h"
#include "host/eval/table.h"
#include "host/io/atomic_file.h"
#include "host/io/file.h"
#include "host/io/json_fields.h"

namespace odam::pipeline {

namespace fs = std::filesystem;

bool BatchFolder::finished(const std::string& id) const { return fs::is_regular_file(scene(id) / "map.json"); }

std::vector<std::string> BatchFolder::finished_scenes() const {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (entry.is_directory() && finished(entry.path().filename().string()))
      found.push_back(entry.path().filename().string());
  if (ec) throw Error(dir_.string() + ": cannot list the folder (" + ec.message() + ")");
  std::sort(found.begin(), found.end());
  return found;
}

void BatchFolder::claim(const nlohmann::json& settings) const {
  io::create_folder(dir_);
  const fs::path record = dir_ / "batch.json";
  if (fs::exists(record)) {
    const nlohmann::json earlier = this->settings();
    for (const auto& [key, value] : settings.items())
      if (!earlier.contains(key) || earlier[key] != value)
        throw Error(record.string() + ": its scenes were run with " + key + " " +
                    (earlier.contains(key) ? earlier[key].dump() : "unset") + ", this batch asks for " + value.dump() +
                    " (use another --out, or the same settings)");
    return;
  }
  io::write_file_atomically(record, settings.dump(1) + "\n");
}

nlohmann::json BatchFolder::settings() const {
  const fs::path record = dir_ / "batch.json";
  if (!fs::is_regular_file(record)) throw Error(dir_.string() + ": not an odam batch folder (no batch.json)");
  const nlohmann::json j = io::parse_json_file(record);
  if (!j.is_object()) throw Error(record.string() + ": expected a JSON object (written by odam batch)");
  return j;
}

BatchScores score_scenes(const std::vector<fs::path>& scene_folders, const eval::AnnotationNoise& noise) {
  BatchScores out;
  std::vector<eval::Prediction> all_pred;
  std::vector<eval::GroundTruth> all_gt;
  for (const fs::path& folder : scene_folders) {
    SceneScores s;
    s.scene = folder.filename().string();
    std::vector<eval::Prediction> pred = eval::read_predictions(folder / "map.json");
    for (auto& p : pred) p.scene = s.scene;
    s.objects = pred.size();
    if (fs::exists(folder / "gt.json")) {
      std::vector<eval::GroundTruth> gt = eval::read_ground_truth(folder / "gt.json");
      for (auto& g : gt) g.scene = s.scene;
      eval::perturb(gt, noise);
      s.gt_boxes = gt.size();
      s.evaluation = eval::score_boxes(pred, gt);
      all_pred.insert(all_pred.end(), pred.begin(), pred.end());
      all_gt.insert(all_gt.end(), gt.begin(), gt.end());
      ++out.scored;
    }
    out.scenes.push_back(std::move(s));
  }
  out.pooled = eval::score_boxes(all_pred, all_gt);
  return out;
}

std::string format_scores(const BatchScores& scores) {
  std::string text = "| scene | objects | GT boxes | F1@0.25 | F1@0.5 |\n| --- | --- | --- | --- | --- |\n";
  char line[256];
  for (const SceneScores& s : scores.scenes) {
    if (s.gt_boxes)
      std::snprintf(line, sizeof line, "| %s | %zu | %zu | %.1f | %.1f |\n", s.scene.c_str(), s.objects, *s.gt_boxes,
                    100 * s.evaluation[0].average.f1(), 100 * s.evaluation[1].average.f1());
    else
      std::snprintf(line, sizeof line, "| %s | %zu | - | - | - |\n", s.scene.c_str(), s.objects);
    text += line;
  }
  std::snprintf(line, sizeof line, "\npooled over %zu scene(s) with ground truth", scores.scored);
  text += line;
  if (scores.scored < scores.scenes.size())
    text += " (" + std::to_string(scores.scenes.size() - scores.scored) + " without, not scored)";
  text += ":\n";
  for (const auto& e : scores.pooled) text += "\n" + eval::format_table(e, eval::Protocol::Released);
  return text;
}

nlohmann::ordered_json scores_json(const BatchScores& scores) {
  nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
  for (const SceneScores& s : scores.scenes) {
    nlohmann::ordered_json j = {{"scene", s.scene}, {"objects", s.objects}};
    if (s.gt_boxes) {
      j["gt_boxes"] = *s.gt_boxes;
      j.update(eval::results_json(s.evaluation));
    }
    scenes.push_back(j);
  }
  nlohmann::ordered_json j = {{"scored", scores.scored}, {"scenes", scenes}};
  j["pooled"] = eval::results_json(scores.pooled);
  return j;
}

}  // namespace odam::pipeline
