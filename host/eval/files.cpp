#include "host/eval/files.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "host/io/atomic_file.h"
#include "host/io/file.h"
#include "runtime/error.h"

namespace odam::eval {
namespace {

using nlohmann::json;

// Where a value sits in a file, for error messages: "GT.json: objects[3].size".
struct Where {
  const std::string& file;
  std::string key;
  Where operator/(const std::string& k) const { return {file, key + "." + k}; }
  [[noreturn]] void fail(const std::string& what) const { throw rt::Error(file + ": " + key + ": " + what); }
};

json parse(const std::filesystem::path& path) {
  const auto bytes = io::read_file(path);
  try {
    return json::parse(bytes.begin(), bytes.end());
  } catch (const json::parse_error& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    const std::string what = e.what();
    const auto cut = what.find("] ");
    throw rt::Error(path.string() + ": not valid JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
  }
}

// The "objects" array of the top-level object.
const json& objects_of(const json& root, const std::string& file) {
  if (!root.is_object()) throw rt::Error(file + ": expected a JSON object at the top level");
  const auto it = root.find("objects");
  if (it == root.end()) throw rt::Error(file + ": missing \"objects\"");
  if (!it->is_array()) throw rt::Error(file + ": objects: expected an array");
  return *it;
}

const json& member(const json& obj, const std::string& key, const Where& w) {
  const auto it = obj.find(key);
  if (it == obj.end()) w.fail("missing \"" + key + "\"");
  return *it;
}

double number(const json& v, const Where& w) {
  if (!v.is_number()) w.fail("expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) w.fail("expected a finite number");
  return d;
}

std::string text(const json& v, const Where& w) {
  if (!v.is_string()) w.fail("expected a string");
  return v.get<std::string>();
}

std::array<double, 3> three(const json& v, const Where& w) {
  if (!v.is_array() || v.size() != 3) w.fail("expected 3 numbers");
  std::array<double, 3> a{};
  for (size_t i = 0; i < 3; ++i) {
    if (!v[i].is_number()) w.fail("expected 3 numbers");
    a[i] = v[i].get<double>();
    if (!std::isfinite(a[i])) w.fail("expected 3 finite numbers");
  }
  return a;
}

// center, size and yaw, as members of `obj`.
Box3D box(const json& obj, const Where& w) {
  if (!obj.is_object()) w.fail("expected an object");
  Box3D b;
  b.center = three(member(obj, "center", w), w / "center");
  b.size = three(member(obj, "size", w), w / "size");
  for (const double s : b.size)
    if (s < 0) (w / "size").fail("expected sizes >= 0");
  b.yaw = number(member(obj, "yaw", w), w / "yaw");
  return b;
}

std::string scene_of(const json& obj, const Where& w, const std::string& fallback) {
  const auto it = obj.find("scene");
  return it == obj.end() ? fallback : text(*it, w / "scene");
}

// A map object's class from "class" and/or "class_id", which must agree when both are given.
int prediction_class(const json& obj, const Where& w) {
  const auto name = obj.find("class"), id = obj.find("class_id");
  if (name == obj.end() && id == obj.end()) w.fail("expected \"class\" or \"class_id\"");
  int by_name = -1, by_id = -1;
  if (name != obj.end()) by_name = class_id_of(text(*name, w / "class"));
  if (id == obj.end()) return by_name;
  if (!id->is_number_integer()) (w / "class_id").fail("expected an integer");
  const std::int64_t v = id->get<std::int64_t>();
  if (v >= 0 && v < kNumClasses) by_id = static_cast<int>(v);
  if (name != obj.end() && by_name != by_id)
    w.fail("\"class\" '" + name->get<std::string>() + "' and \"class_id\" " + std::to_string(v) + " disagree");
  return by_id;
}

nlohmann::ordered_json counts_json(const Counts& c) {
  return {{"tp", c.tp},
          {"n_pred", c.n_pred},
          {"n_gt", c.n_gt},
          {"precision", c.precision()},
          {"recall", c.recall()},
          {"f1", c.f1()}};
}

}  // namespace

std::vector<Prediction> read_predictions(const std::filesystem::path& path) {
  const std::string file = path.string();
  const json root = parse(path);
  const json& objects = objects_of(root, file);
  std::string meta_scene;
  if (const auto meta = root.find("meta"); meta != root.end() && meta->is_object())
    meta_scene = scene_of(*meta, {file, "meta"}, "");
  std::vector<Prediction> out;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Where w{file, "objects[" + std::to_string(i) + "]"};
    const json& o = objects[i];
    if (!o.is_object()) w.fail("expected an object");
    Prediction p;
    p.class_id = prediction_class(o, w);
    p.box = box(member(o, "box", w), w / "box");
    if (const auto s = o.find("score"); s != o.end()) p.score = number(*s, w / "score");
    p.scene = scene_of(o, w, meta_scene);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<GroundTruth> read_ground_truth(const std::filesystem::path& path) {
  const std::string file = path.string();
  const json root = parse(path);
  const json& objects = objects_of(root, file);
  std::vector<GroundTruth> out;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Where w{file, "objects[" + std::to_string(i) + "]"};
    const json& o = objects[i];
    if (!o.is_object()) w.fail("expected an object");
    GroundTruth g;
    g.class_id = class_id_of(text(member(o, "class", w), w / "class"));
    g.box = box(o, w);
    g.scene = scene_of(o, w, "");
    out.push_back(std::move(g));
  }
  return out;
}

nlohmann::ordered_json results_json(std::span<const Evaluation> results) {
  nlohmann::ordered_json thresholds = nlohmann::ordered_json::object();
  for (const Evaluation& e : results) {
    nlohmann::ordered_json classes = nlohmann::ordered_json::object();
    for (int c = 0; c < kNumClasses; ++c) classes[std::string(kClassNames[c])] = counts_json(e.classes[c]);
    thresholds[threshold_name(e.threshold)] = {{"classes", classes}, {"average", counts_json(e.average)}};
  }
  return {{"thresholds", thresholds}};
}

void write_results(const std::filesystem::path& path, std::span<const Evaluation> results) {
  io::write_file_atomically(path, results_json(results).dump(2) + "\n");
}

}  // namespace odam::eval
