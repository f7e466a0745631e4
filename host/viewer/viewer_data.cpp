#include "host/viewer/viewer_data.h"

#include <cmath>

#include "host/backend/mesh.h"
#include "host/core/box_corners.h"
#include "host/core/class_colors.h"
#include "host/core/classes.h"
#include "host/detector/output_files.h"
#include "host/eval/files.h"
#include "host/eval/map_boxes.h"

namespace odam::viewer {
namespace {

using json = nlohmann::ordered_json;

// Millimetres are plenty on screen, and shorten the page.
double rounded(double v) { return std::round(v * 1e4) / 1e4; }

json color(int64_t class_id) {
  const Rgb c = odam::class_color(class_id);
  return {c[0], c[1], c[2]};
}

json box_json(const Box3D& b) { return {{"center", b.center}, {"size", b.size}, {"yaw", b.yaw}}; }

json classes_json() {
  json out = json::array();
  for (int c = 0; c < kNumClasses; ++c)
    out.push_back({{"id", c}, {"name", kClassNames[size_t(c)]}, {"color", color(c)}});
  return out;
}

// Every mesh of host/backend/mesh.h at one resolution has the same triangles; the page gets
// them once.
json shared_triangles(const backend::Mesh& m) {
  json out = json::array();
  for (const auto& t : m.triangles)
    for (const uint32_t i : t) out.push_back(i);
  return out;
}

json positions(const backend::Mesh& m) {
  json out = json::array();
  for (const Eigen::Vector3d& v : m.vertices)
    for (int k = 0; k < 3; ++k) out.push_back(rounded(v[k]));
  return out;
}

struct Scores {
  std::vector<eval::Evaluation> evaluations;  // at eval::kThresholds
  std::vector<eval::Prediction> predictions;
  std::vector<eval::GroundTruth> truth;
};

std::optional<Scores> scores(const ViewerInput& in) {
  if (in.ground_truth.empty()) return std::nullopt;
  Scores s;
  s.predictions = eval::predictions(in.objects, "");
  s.truth.assign(in.ground_truth.begin(), in.ground_truth.end());
  eval::reconcile_scenes(s.predictions, s.truth);
  s.evaluations = eval::score_boxes(s.predictions, s.truth);
  return s;
}

json objects_json(const ViewerInput& in, const std::optional<Scores>& s, json& triangles) {
  json out = json::array();
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const backend::MappedObject& o = in.objects[i];
    const backend::Mesh m = backend::mesh(o.fit.shape);
    if (triangles.is_null()) triangles = shared_triangles(m);
    json j = {{"id", o.id},
              {"class", odam::class_name(o.class_id)},
              {"class_id", o.class_id},
              {"color", color(o.class_id)},
              {"n_views", o.fit.usable_views},
              {"optimised", o.fit.optimised},
              {"observations", o.frames},
              {"axes", {o.fit.shape.axes.x(), o.fit.shape.axes.y(), o.fit.shape.axes.z()}},
              {"epsilon", {o.fit.shape.epsilon.x(), o.fit.shape.epsilon.y()}},
              {"box", box_json(o.fit.box)},
              {"positions", positions(m)}};
    if (o.score >= 0) j["score"] = o.score;
    if (s) {
      // The ground-truth boxes it took (the released protocol lets one object take several).
      json matches = json::object();
      for (const eval::Evaluation& e : s->evaluations) {
        json taken = json::array();
        for (size_t g = 0; g < e.taken_by.size(); ++g)
          if (e.taken_by[g] == int(i))
            taken.push_back({{"gt", g}, {"iou", odam::iou(s->predictions[i].box, s->truth[g].box)}});
        matches[eval::threshold_name(e.threshold)] = taken;
      }
      j["matches"] = matches;
    }
    out.push_back(std::move(j));
  }
  return out;
}

json ground_truth_json(const ViewerInput& in, const Scores& s) {
  json out = json::array();
  for (size_t g = 0; g < s.truth.size(); ++g) {
    const eval::GroundTruth& t = s.truth[g];
    json corners = json::array();
    for (const Eigen::Vector3d& c : odam::box_corners(t.box)) corners.push_back({c.x(), c.y(), c.z()});
    json matched_by = json::object();
    for (const eval::Evaluation& e : s.evaluations) {
      const int by = e.taken_by[g];
      matched_by[eval::threshold_name(e.threshold)] = by < 0 ? json(nullptr) : json(in.objects[size_t(by)].id);
    }
    out.push_back({{"class", t.class_id < 0 ? std::string("other") : std::string(kClassNames[size_t(t.class_id)])},
                   {"class_id", t.class_id},
                   {"box", box_json(t.box)},
                   {"corners", corners},
                   {"matched_by", matched_by}});
  }
  return out;
}

json frames_json(std::span<const ViewerFrame> frames) {
  json out = json::array();
  for (const ViewerFrame& f : frames) {
    json pose = json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose.push_back(f.t_wc(r, c));
    out.push_back({{"id", f.id}, {"stem", f.stem}, {"t_wc", pose}, {"image", f.image}, {"frustum", f.frustum}});
  }
  return out;
}

}  // namespace

json viewer_data(const ViewerInput& in) {
  const std::optional<Scores> s = scores(in);
  json triangles;
  json data = {{"title", in.title}, {"meta", in.meta}, {"classes", classes_json()}};
  data["objects"] = objects_json(in, s, triangles);
  data["triangles"] = triangles.is_null() ? json::array() : triangles;
  json edges = json::array();
  for (const auto& e : kBoxEdges) edges.push_back({e[0], e[1]});
  data["box_edges"] = edges;
  data["ground_truth"] = s ? ground_truth_json(in, *s) : json::array();
  data["evaluation"] = s ? json(eval::results_json(s->evaluations)) : json(nullptr);
  data["frames"] = frames_json(in.frames);
  if (in.camera)
    data["camera"] = {{"fx", in.camera->k(0, 0)}, {"fy", in.camera->k(1, 1)},  {"cx", in.camera->k(0, 2)},
                      {"cy", in.camera->k(1, 2)}, {"width", in.camera->width}, {"height", in.camera->height}};
  else
    data["camera"] = nullptr;
  return data;
}

}  // namespace odam::viewer
