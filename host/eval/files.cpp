#include "host/eval/files.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "host/core/limits.h"
#include "host/io/arkit_annotation.h"
#include "host/io/atomic_file.h"
#include "host/io/json_fields.h"
#include "host/io/sequence.h"
#include "runtime/error.h"

namespace odam::eval {
namespace {

using nlohmann::json;
using Where = io::JsonWhere;

// The "objects" array of the top-level object.
const json& objects_of(const json& root, const Where& file) {
  if (!root.is_object()) file.fail("expected a JSON object at the top level");
  return io::json_array(io::json_member(root, "objects", file), file / "objects");
}

// center, size and yaw, as members of `obj`.
Box3D box(const json& obj, const Where& w) {
  if (!obj.is_object()) w.fail("expected an object");
  Box3D b;
  b.center = io::json_bounded<3>(io::json_member(obj, "center", w), w / "center", kMaxDistance, "m");
  b.size = io::json_bounded<3>(io::json_member(obj, "size", w), w / "size", kMaxObjectSize, "m");
  for (const double s : b.size)
    if (s < 0) (w / "size").fail("expected sizes >= 0");
  b.yaw = io::json_angle(io::json_member(obj, "yaw", w), w / "yaw");
  return b;
}

std::string scene_of(const json& obj, const Where& w, const std::string& fallback) {
  const auto it = obj.find("scene");
  return it == obj.end() ? fallback : io::json_text(*it, w / "scene");
}

// A map object's class from "class" and/or "class_id", which must agree when both are given.
int prediction_class(const json& obj, const Where& w) {
  const auto name = obj.find("class"), id = obj.find("class_id");
  if (name == obj.end() && id == obj.end()) w.fail("expected \"class\" or \"class_id\"");
  int by_name = -1, by_id = -1;
  if (name != obj.end()) by_name = class_id_of(io::json_text(*name, w / "class"));
  if (id == obj.end()) return by_name;
  if (!id->is_number_integer()) (w / "class_id").fail("expected an integer");
  const std::int64_t v = id->get<std::int64_t>();
  if (v >= 0 && v < kNumClasses) by_id = static_cast<int>(v);
  if (name != obj.end() && by_name != by_id)
    w.fail("\"class\" '" + name->get<std::string>() + "' and \"class_id\" " + std::to_string(v) + " disagree");
  return by_id;
}

nlohmann::ordered_json counts_json(const Counts& c) {
  return {{"tp", c.tp},           {"n_pred", c.n_pred}, {"n_gt", c.n_gt}, {"precision", c.precision()},
          {"recall", c.recall()}, {"f1", c.f1()}};
}

}  // namespace

std::vector<Prediction> read_predictions(const std::filesystem::path& path) {
  const Where file{path.string(), ""};
  const json root = io::parse_json_file(path);
  const json& objects = objects_of(root, file);
  std::string meta_scene;
  if (const auto meta = root.find("meta"); meta != root.end() && meta->is_object())
    meta_scene = scene_of(*meta, file / "meta", "");
  std::vector<Prediction> out;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Where w = (file / "objects")[i];
    const json& o = objects[i];
    if (!o.is_object()) w.fail("expected an object");
    Prediction p;
    p.class_id = prediction_class(o, w);
    p.box = box(io::json_member(o, "box", w), w / "box");
    if (const auto s = o.find("score"); s != o.end()) p.score = io::json_number(*s, w / "score");
    p.scene = scene_of(o, w, meta_scene);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<GroundTruth> read_ground_truth(const std::filesystem::path& path) {
  const Where file{path.string(), ""};
  const json root = io::parse_json_file(path);
  const json& objects = objects_of(root, file);
  std::vector<GroundTruth> out;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Where w = (file / "objects")[i];
    const json& o = objects[i];
    if (!o.is_object()) w.fail("expected an object");
    GroundTruth g;
    g.class_id = class_id_of(io::json_text(io::json_member(o, "class", w), w / "class"));
    g.box = box(o, w);
    g.scene = scene_of(o, w, "");
    out.push_back(std::move(g));
  }
  return out;
}

void write_ground_truth(const std::filesystem::path& path, const std::string& scene, std::span<const GroundTruth> gt) {
  std::string text = "{\"scene\": " + json(scene).dump() + ", \"objects\": [";
  bool first = true;
  for (const GroundTruth& g : gt) {
    if (g.class_id < 0 || g.class_id >= kNumClasses) continue;
    const nlohmann::ordered_json o = {{"class", kClassNames[size_t(g.class_id)]},
                                      {"class_id", g.class_id},
                                      {"center", g.box.center},
                                      {"size", g.box.size},
                                      {"yaw", g.box.yaw}};
    text += (first ? "\n  " : ",\n  ") + o.dump();
    first = false;
  }
  io::write_file_atomically(path, text + "]}\n");
}

nlohmann::ordered_json results_json(std::span<const Evaluation> results) {
  nlohmann::ordered_json thresholds = nlohmann::ordered_json::object();
  for (const Evaluation& e : results) {
    nlohmann::ordered_json classes = nlohmann::ordered_json::object();
    for (int c = 0; c < kNumClasses; ++c) classes[std::string(kClassNames[c])] = counts_json(e.classes[c]);
    const FalsePositives& f = e.false_positives;
    thresholds[threshold_name(e.threshold)] = {{"classes", classes},
                                               {"average", counts_json(e.average)},
                                               {"false_positives",
                                                {{"total", f.total()},
                                                 {"duplicate", f.duplicate},
                                                 {"mislocated", f.mislocated},
                                                 {"wrong_class", f.wrong_class},
                                                 {"on_nothing", f.on_nothing}}}};
  }
  return {{"thresholds", thresholds}};
}

void write_results(const std::filesystem::path& path, std::span<const Evaluation> results) {
  io::write_file_atomically(path, results_json(results).dump(2) + "\n");
}

std::optional<std::vector<GroundTruth>> read_sequence_ground_truth(const io::Sequence& sequence) {
  if (sequence.has_gt_objects()) return read_ground_truth(sequence.gt_objects_path());
  if (sequence.arkit_annotation().empty()) return std::nullopt;
  std::vector<GroundTruth> out;
  for (const io::ArkitBox& b : io::read_arkit_annotation(sequence.arkit_annotation()).boxes)
    out.push_back({"", b.class_id, b.box});
  return out;
}

}  // namespace odam::eval
