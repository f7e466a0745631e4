// odam eval: Scan2CAD-protocol precision/recall/F1 of a map against ground-truth boxes.
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/eval/files.h"
#include "host/eval/table.h"
#include "tools/odam/cli.h"

namespace odam::cli {
namespace {

// "0.25,0.5": each strictly between 0 and 1, none twice.
std::vector<double> parse_thresholds(const std::string& list) {
  std::vector<double> out;
  std::set<std::string> seen;
  for (const std::string& item : comma_list(list)) {
    char* end = nullptr;
    const double t = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(t > 0 && t < 1))
      throw std::invalid_argument("--iou expects comma-separated thresholds in (0,1), got '" + list + "'");
    if (!seen.insert(eval::threshold_name(t)).second)
      throw std::invalid_argument("--iou lists " + eval::threshold_name(t) + " twice");
    out.push_back(t);
  }
  return out;
}

eval::Protocol parse_protocol(const std::string& name) {
  if (name == "released") return eval::Protocol::Released;
  if (name == "best") return eval::Protocol::BestIou;
  throw std::invalid_argument("--protocol expects released or best, got '" + name + "'");
}

}  // namespace

int cmd_eval(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help"}, {"pred", "gt", "iou", "protocol", "json"});
  if (a.has("help")) {
    std::printf(
        "usage: odam eval --pred map.json --gt GT.json [--iou 0.25,0.5] [--protocol released|best] [--json OUT]\n"
        "Scores the map's boxes against ground-truth boxes as the Scan2CAD benchmark does: per scene and class,\n"
        "a prediction is a true positive when its yaw-oriented 3D IoU with a not-yet-used ground-truth box of its\n"
        "class is above the threshold. Prints precision, recall and F1 per class and pooled over the classes.\n"
        "  --protocol released  predictions in file order, each taking the first eligible box (default)\n"
        "  --protocol best      predictions by descending score, each taking the eligible box of highest IoU\n"
        "  --json OUT           also write the counts and ratios (fractions in [0,1]) as JSON\n"
        "Classes other than the 8 evaluation classes are left out, and counted in the output.\n");
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional.front() + "'");
  if (!a.has("pred")) throw std::invalid_argument("--pred map.json is required");
  if (!a.has("gt")) throw std::invalid_argument("--gt GT.json is required");
  const std::vector<double> thresholds = parse_thresholds(a.get("iou", "0.25,0.5"));
  const eval::Protocol protocol = parse_protocol(a.get("protocol", "released"));

  std::vector<eval::Prediction> pred = eval::read_predictions(a.get("pred"));
  std::vector<eval::GroundTruth> gt = eval::read_ground_truth(a.get("gt"));
  eval::reconcile_scenes(pred, gt);
  std::vector<eval::Evaluation> results;
  for (const double t : thresholds) results.push_back(eval::evaluate(pred, gt, t, protocol));

  std::set<std::string> scenes;
  for (const auto& p : pred) scenes.insert(p.scene);
  for (const auto& g : gt) scenes.insert(g.scene);
  std::printf("%zu predictions, %zu ground-truth boxes, %zu scene(s)\n", pred.size(), gt.size(), scenes.size());
  const eval::Evaluation& first = results.front();
  if (first.ignored_pred > 0 || first.ignored_gt > 0)
    std::printf("ignored, not of the 8 evaluation classes: %d prediction(s), %d ground-truth box(es)\n",
                first.ignored_pred, first.ignored_gt);
  for (const auto& r : results) std::printf("\n%s", eval::format_table(r, protocol).c_str());
  if (a.has("json")) {
    eval::write_results(a.get("json"), results);
    std::printf("\nwrote %s\n", a.get("json").c_str());
  }
  return kExitOk;
}

}  // namespace odam::cli
