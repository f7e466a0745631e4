#pragma once
// The Scan2CAD detection protocol (docs/released-code.md, "Evaluation"): per scene and per
// class, a prediction is a true positive when it takes a not-yet-used ground-truth box of its
// class whose IoU with it is above (strictly) the threshold. Precision is TP/predictions and
// recall TP/GT, per class and pooled over the classes (a micro average); a ratio with a zero
// denominator is 0.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "host/core/box3d.h"
#include "host/core/classes.h"

namespace odam::eval {

// class_id is one of the kNumClasses evaluation classes, or -1 for any other class (ignored).
struct Prediction {
  std::string scene;
  int class_id = -1;
  Box3D box;
  double score = 0;  // only orders the best-IoU protocol
};

struct GroundTruth {
  std::string scene;
  int class_id = -1;
  Box3D box;
};

enum class Protocol {
  // The released code (match_sequence of the authors' eval_scan2cad.py): predictions in file
  // order, each taking EVERY eligible ground truth, one TP apiece (its loop has no break). Where
  // boxes overlap, a class's TP can exceed its predictions: precision, and F1, above 1.
  Released,
  // Predictions by descending score (file order among equal scores), each taking the eligible
  // ground truth of highest IoU (the first in file order among equal IoUs).
  BestIou,
};
const char* protocol_name(Protocol p);  // "released" or "best"

// A threshold as tables and the result JSON name it: "0.25", "0.5".
std::string threshold_name(double t);

struct Counts {
  int tp = 0, n_pred = 0, n_gt = 0;
  double precision() const;
  double recall() const;
  double f1() const;
};

// Why the predictions that took no ground truth took none, each in the first bucket that fits
// (docs/evaluation.md, "False positives"): a box of its class above the threshold, taken by
// another prediction; a box of its class that it overlaps, at or below the threshold; no box of
// its class but one of another class that it overlaps; no box at all.
struct FalsePositives {
  int duplicate = 0, mislocated = 0, wrong_class = 0, on_nothing = 0;
  int total() const { return duplicate + mislocated + wrong_class + on_nothing; }
};

struct Evaluation {
  double threshold = 0;
  std::array<Counts, kNumClasses> classes{};
  Counts average;                        // the counts of all classes summed
  FalsePositives false_positives;        // of the evaluation classes' predictions
  std::vector<int> taken_by;             // per ground truth: the index of the prediction that took it, or -1
  int ignored_pred = 0, ignored_gt = 0;  // of classes outside the evaluation classes
};

Evaluation evaluate(std::span<const Prediction> pred, std::span<const GroundTruth> gt, double threshold,
                    Protocol protocol);

// Where one side names no scene at all (every scene is ""), it is put in the other side's only
// scene, so a single-scene map and a single-scene GT.json match whichever of them names it.
// Throws Error when that side would have to be split among several scenes.
void reconcile_scenes(std::vector<Prediction>& pred, std::vector<GroundTruth>& gt);

}  // namespace odam::eval
