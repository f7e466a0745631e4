#include "host/eval/protocol.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "host/core/error.h"

namespace odam::eval {
namespace {

double ratio(int num, int den) { return den == 0 ? 0.0 : static_cast<double>(num) / den; }

template <typename T>
bool names_no_scene(const std::vector<T>& items) {
  return std::all_of(items.begin(), items.end(), [](const T& x) { return x.scene.empty(); });
}

// Puts every item of `unnamed` in the only scene of `named`, when `unnamed` names none.
template <typename From, typename To>
void adopt_scene(const std::vector<From>& named, std::vector<To>& unnamed, const std::string& too_many) {
  if (unnamed.empty() || !names_no_scene(unnamed) || names_no_scene(named)) return;
  std::set<std::string> scenes;
  for (const auto& x : named) scenes.insert(x.scene);
  if (scenes.size() > 1) throw Error(std::to_string(scenes.size()) + too_many);
  for (auto& x : unnamed) x.scene = *scenes.begin();
}

// The bucket of each prediction of an evaluation class that took no ground truth in `e`.
FalsePositives explain(std::span<const Prediction> pred, std::span<const GroundTruth> gt, const Evaluation& e) {
  std::vector<bool> took(pred.size(), false);
  for (const int p : e.taken_by)
    if (p >= 0) took[size_t(p)] = true;
  FalsePositives f;
  for (size_t p = 0; p < pred.size(); ++p) {
    const Prediction& q = pred[p];
    if (took[p] || q.class_id < 0 || q.class_id >= kNumClasses) continue;
    double own = 0, other = 0;  // the best IoU with a box of its class, and of another class
    for (const GroundTruth& g : gt) {
      if (g.scene != q.scene || g.class_id < 0 || g.class_id >= kNumClasses) continue;
      double& best = g.class_id == q.class_id ? own : other;
      best = std::max(best, iou(q.box, g.box));
    }
    if (own > e.threshold)
      ++f.duplicate;
    else if (own > 0)
      ++f.mislocated;
    else if (other > 0)
      ++f.wrong_class;
    else
      ++f.on_nothing;
  }
  return f;
}

}  // namespace

const char* protocol_name(Protocol p) { return p == Protocol::Released ? "released" : "best"; }

std::string threshold_name(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

double Counts::precision() const { return ratio(tp, n_pred); }
double Counts::recall() const { return ratio(tp, n_gt); }
// Equal to 2PR/(P+R) wherever that is defined, and 0 where P+R is 0.
double Counts::f1() const { return ratio(2 * tp, n_pred + n_gt); }

Evaluation evaluate(std::span<const Prediction> pred, std::span<const GroundTruth> gt, double threshold,
                    Protocol protocol) {
  Evaluation e;
  e.threshold = threshold;
  e.taken_by.assign(gt.size(), -1);

  // Ground-truth indices in file order, per (scene, class).
  std::map<std::pair<std::string, int>, std::vector<int>> gt_of;
  for (size_t g = 0; g < gt.size(); ++g) {
    if (gt[g].class_id < 0 || gt[g].class_id >= kNumClasses) {
      ++e.ignored_gt;
      continue;
    }
    gt_of[{gt[g].scene, gt[g].class_id}].push_back(static_cast<int>(g));
    ++e.classes[gt[g].class_id].n_gt;
  }

  std::vector<int> order(pred.size());
  std::iota(order.begin(), order.end(), 0);
  if (protocol == Protocol::BestIou)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return pred[a].score > pred[b].score; });

  std::vector<bool> used(gt.size(), false);
  for (const int p : order) {
    const Prediction& q = pred[p];
    if (q.class_id < 0 || q.class_id >= kNumClasses) {
      ++e.ignored_pred;
      continue;
    }
    Counts& c = e.classes[q.class_id];
    ++c.n_pred;
    const auto it = gt_of.find({q.scene, q.class_id});
    if (it == gt_of.end()) continue;
    // Released: every unused box above the threshold (the released loop has no break). Best: the
    // one of highest IoU, where the strict comparison keeps the earlier box of two equal ones.
    std::vector<int> takes;
    double floor_iou = threshold;
    for (const int g : it->second) {
      if (used[g]) continue;
      const double v = iou(q.box, gt[g].box);
      if (v <= floor_iou) continue;
      if (protocol == Protocol::BestIou) {
        takes.clear();
        floor_iou = v;
      }
      takes.push_back(g);
    }
    for (const int g : takes) {
      used[g] = true;
      e.taken_by[g] = p;
      ++c.tp;
    }
  }

  for (const Counts& c : e.classes) {
    e.average.tp += c.tp;
    e.average.n_pred += c.n_pred;
    e.average.n_gt += c.n_gt;
  }
  e.false_positives = explain(pred, gt, e);
  return e;
}

void reconcile_scenes(std::vector<Prediction>& pred, std::vector<GroundTruth>& gt) {
  adopt_scene(gt, pred,
              " scenes in the ground truth but the predictions name none: give each a \"scene\" or set meta.scene");
  adopt_scene(pred, gt, " scenes in the predictions but the ground truth names none: give each a \"scene\"");
}

}  // namespace odam::eval
