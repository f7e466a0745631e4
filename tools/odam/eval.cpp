// odam eval: Scan2CAD-protocol precision/recall/F1 of a map against ground-truth boxes, and a
// run's association scored by identity.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/error.h"
#include "host/eval/assignments_file.h"
#include "host/eval/association_report.h"
#include "host/eval/files.h"
#include "host/eval/table.h"
#include "host/io/atomic_file.h"
#include "host/io/number_text.h"
#include "tools/odam/cli.h"
#include "tools/odam/gt_noise_args.h"

namespace odam::cli {
namespace {

// "0.25,0.5": each strictly between 0 and 1, none twice.
std::vector<double> parse_thresholds(const std::string& list) {
  std::vector<double> out;
  std::set<std::string> seen;
  for (const std::string& item : comma_list(list)) {
    const std::optional<double> parsed = io::parse_number(item);
    const double t = parsed.value_or(0);
    if (!(t > 0 && t < 1))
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

// Scores the map's boxes: prints the tables, returns them as the result JSON.
nlohmann::ordered_json score_boxes(const Args& a) {
  const std::vector<double> thresholds = parse_thresholds(a.get("iou", "0.25,0.5"));
  const eval::Protocol protocol = parse_protocol(a.get("protocol", "released"));
  std::vector<eval::Prediction> pred = eval::read_predictions(a.get("pred"));
  std::vector<eval::GroundTruth> gt = eval::read_ground_truth(a.get("gt"));
  eval::reconcile_scenes(pred, gt);
  eval::perturb(gt, gt_noise(a));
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
  return eval::results_json(results);
}

// Scores a run's association by its assignments file: prints it, returns its JSON.
nlohmann::ordered_json score_association(const std::string& path) {
  const std::vector<eval::AssignedDetection> dets = eval::read_assignments(path);
  if (std::none_of(dets.begin(), dets.end(), [](const auto& d) { return d.instance != kNoInstance; }))
    throw Error(path + ": no detection has a ground-truth instance (every \"instances\" entry is 0); the " +
                "association is scored on detections that carry instances, such as odam oracle's");
  const auto accuracy = eval::association_accuracy(dets);
  const auto identity = eval::identity_scores(dets);
  std::printf("%s", eval::format_association(accuracy, identity).c_str());
  return eval::association_json(accuracy, identity);
}

}  // namespace

int cmd_eval(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help"}, {"pred", "gt", "iou", "protocol", "json", "assignments", "gt-noise", "gt-seed"});
  if (a.has("help")) {
    std::printf(
        "usage: odam eval --pred map.json --gt GT.json [--iou 0.25,0.5] [--protocol released|best]\n"
        "                 [--assignments A.json] [--json OUT]\n"
        "       odam eval --assignments A.json [--json OUT]\n"
        "Scores the map's boxes against ground-truth boxes as the Scan2CAD benchmark does: per scene and class,\n"
        "a prediction is a true positive when its yaw-oriented 3D IoU with a not-yet-used ground-truth box of its\n"
        "class is above the threshold. Prints precision, recall and F1 per class and pooled over the classes.\n"
        "  --protocol released  as the released code: predictions in file order, each taking every eligible\n"
        "                       box, a TP apiece (so precision can exceed 100%%; default)\n"
        "  --protocol best      one-to-one: predictions by descending score, each taking the eligible box of\n"
        "                       highest IoU (the figure to quote for a map's quality)\n"
        "  --assignments A.json the association of a run (DIR/assignments.json of odam run or odam ablate):\n"
        "                       its matching accuracy and, per ground-truth object, IDF1, ID switches and\n"
        "                       fragmentations; needs detections with ground-truth instances (docs/evaluation.md)\n"
        "  --json OUT           also write the counts and ratios (fractions; see above for precision) as JSON\n"
        "%s"
        "Classes other than the 8 evaluation classes are left out, and counted in the output.\n",
        kGtNoiseHelp);
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional.front() + "'");
  const bool boxes = a.has("pred") || a.has("gt") || !a.has("assignments");
  if (boxes && !a.has("pred")) throw std::invalid_argument("--pred map.json is required");
  if (boxes && !a.has("gt")) throw std::invalid_argument("--gt GT.json is required");
  for (const char* k : {"iou", "protocol", "gt-noise", "gt-seed"})
    if (!boxes && a.has(k))
      throw std::invalid_argument(std::string("--") + k + " scores boxes: give --pred and --gt too");

  nlohmann::ordered_json result = boxes ? score_boxes(a) : nlohmann::ordered_json::object();
  if (a.has("assignments")) {
    if (boxes) std::printf("\n");
    result["association"] = score_association(a.get("assignments"));
  }
  if (a.has("json")) {
    io::write_file_atomically(a.get("json"), result.dump(2) + "\n");
    std::printf("\nwrote %s\n", a.get("json").c_str());
  }
  return kExitOk;
}

}  // namespace odam::cli
