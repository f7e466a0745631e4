// The Scan2CAD matching protocol on small constructed scenes with hand-counted answers.
#include "host/eval/protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host/core/error.h"

namespace odam::eval {
namespace {

constexpr int kTable = 1, kChair = 5;

Box3D cube_at(double x, double size = 1) { return {{x, 0, 0}, {size, size, size}, 0}; }
Prediction pred(int cls, Box3D b, double score = 0, const std::string& scene = "") { return {scene, cls, b, score}; }
GroundTruth truth(int cls, Box3D b, const std::string& scene = "") { return {scene, cls, b}; }

void expect_counts(const Counts& c, int tp, int n_pred, int n_gt) {
  EXPECT_EQ(c.tp, tp);
  EXPECT_EQ(c.n_pred, n_pred);
  EXPECT_EQ(c.n_gt, n_gt);
}

void expect_all_zero(const Counts& c) {
  for (const double v : {c.precision(), c.recall(), c.f1()}) {
    EXPECT_FALSE(std::isnan(v));
    EXPECT_EQ(v, 0.0);
  }
}

TEST(Protocol, FalsePositivesAreSortedByWhatTheyOverlap) {
  // A chair at x = 0 and a table at x = 5, unit cubes. A chair 0.8 m off the chair overlaps it by
  // 0.2 / 1.8 = 0.111 in IoU.
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0)), truth(kTable, cube_at(5))};
  const std::vector<Prediction> p = {
      pred(kChair, cube_at(0)),    // takes the chair
      pred(kChair, cube_at(0)),    // a second chair on it: duplicate
      pred(kChair, cube_at(0.8)),  // mislocated at 0.25, a duplicate at 0.1
      pred(kTable, cube_at(0.3)),  // a table on the chair: of another class
      pred(kChair, cube_at(20)),   // on nothing
      pred(kTable, cube_at(5)),    // takes the table
  };
  for (const Protocol protocol : {Protocol::Released, Protocol::BestIou}) {
    const FalsePositives at25 = evaluate(p, gt, 0.25, protocol).false_positives;
    EXPECT_EQ(at25.duplicate, 1);
    EXPECT_EQ(at25.mislocated, 1);
    EXPECT_EQ(at25.wrong_class, 1);
    EXPECT_EQ(at25.on_nothing, 1);
    EXPECT_EQ(at25.total(), 4);
    const FalsePositives at10 = evaluate(p, gt, 0.1, protocol).false_positives;
    EXPECT_EQ(at10.duplicate, 2);
    EXPECT_EQ(at10.mislocated, 0);
    EXPECT_EQ(at10.total(), 4);
  }
  // Every prediction that took nothing is in one bucket: predictions minus those that took a box.
  const Evaluation e = evaluate(p, gt, 0.5, Protocol::Released);
  EXPECT_EQ(e.false_positives.total(), e.average.n_pred - e.average.tp);
}

TEST(Protocol, DuplicatesArePenalised) {
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0))};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0)), pred(kChair, cube_at(0))};
  for (const Protocol protocol : {Protocol::Released, Protocol::BestIou}) {
    const Evaluation e = evaluate(p, gt, 0.5, protocol);
    expect_counts(e.classes[kChair], 1, 2, 1);
    EXPECT_EQ(e.classes[kChair].precision(), 0.5);
    EXPECT_EQ(e.classes[kChair].recall(), 1.0);
    EXPECT_DOUBLE_EQ(e.classes[kChair].f1(), 2.0 / 3);  // 2PR/(P+R) = 1/1.5
    EXPECT_EQ(e.taken_by, (std::vector<int>{0}));
  }
}

TEST(Protocol, TheWrongClassNeverMatches) {
  const Evaluation e =
      evaluate(std::vector{pred(kTable, cube_at(0))}, std::vector{truth(kChair, cube_at(0))}, 0.25, Protocol::Released);
  expect_counts(e.classes[kTable], 0, 1, 0);
  expect_counts(e.classes[kChair], 0, 0, 1);
  expect_counts(e.average, 0, 1, 1);
}

TEST(Protocol, NoPredictionsGiveZeroWithoutNaN) {
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0)), truth(kTable, cube_at(3))};
  const Evaluation e = evaluate({}, gt, 0.25, Protocol::Released);
  expect_counts(e.average, 0, 0, 2);
  expect_all_zero(e.average);
  for (const Counts& c : e.classes) expect_all_zero(c);
}

TEST(Protocol, EmptyGroundTruthDoesNotCrash) {
  const std::vector<Prediction> p = {pred(kChair, cube_at(0)), pred(kTable, cube_at(3))};
  for (const Protocol protocol : {Protocol::Released, Protocol::BestIou}) {
    const Evaluation e = evaluate(p, {}, 0.25, protocol);
    expect_counts(e.average, 0, 2, 0);
    expect_all_zero(e.average);
  }
  expect_all_zero(evaluate({}, {}, 0.25, Protocol::Released).average);
}

TEST(Protocol, IoUMustBeAboveTheThreshold) {
  // A unit cube centred in a 2 x 2 x 1 box: IoU exactly 1/4.
  const std::vector<GroundTruth> gt = {truth(kChair, {{0, 0, 0}, {2, 2, 1}, 0})};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0))};
  EXPECT_EQ(evaluate(p, gt, 0.25, Protocol::Released).average.tp, 0);
  EXPECT_EQ(evaluate(p, gt, 0.24, Protocol::Released).average.tp, 1);
}

// Two chairs that overlap each other, unit cubes A at x=0 and B at x=0.6, and one prediction P
// between them at x=0.3: it overlaps each over 0.7 of a unit, IoU 0.7/1.3 = 0.538 with both.
// The released loop has no break, so P takes A and B: TP 2 of 1 prediction, P = 2, R = 1,
// F1 = 2TP/(pred+GT) = 4/3. One-to-one, P takes A (equal IoUs: the first): P = 1, R = 1/2,
// F1 = 2/3. Above 0.6 neither overlap counts.
TEST(Protocol, ReleasedCountsOnePredictionOnceForEveryGroundTruthItOverlaps) {
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0)), truth(kChair, cube_at(0.6))};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0.3))};
  for (const double t : {0.25, 0.5}) {
    const Evaluation released = evaluate(p, gt, t, Protocol::Released);
    expect_counts(released.classes[kChair], 2, 1, 2);
    expect_counts(released.average, 2, 1, 2);
    EXPECT_EQ(released.taken_by, (std::vector<int>{0, 0}));
    EXPECT_EQ(released.average.precision(), 2.0);
    EXPECT_EQ(released.average.recall(), 1.0);
    EXPECT_DOUBLE_EQ(released.average.f1(), 4.0 / 3);

    const Evaluation best = evaluate(p, gt, t, Protocol::BestIou);
    expect_counts(best.classes[kChair], 1, 1, 2);
    EXPECT_EQ(best.taken_by, (std::vector<int>{0, -1}));
    EXPECT_DOUBLE_EQ(best.average.f1(), 2.0 / 3);
  }
  for (const Protocol protocol : {Protocol::Released, Protocol::BestIou})
    EXPECT_EQ(evaluate(p, gt, 0.6, protocol).average.tp, 0);
}

// Unit cubes: ground truth A at x=0 and B at x=0.6; prediction P1 at x=0.5 has IoU 1/3 with A
// and 0.9/1.1 with B, P2 at x=-0.1 has IoU 0.9/1.1 with A and 0.3/1.7 < 0.25 with B.
TEST(Protocol, ReleasedOrderLetsTheFirstPredictionTakeEveryOverlap) {
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0)), truth(kChair, cube_at(0.6))};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0.5), 0.9), pred(kChair, cube_at(-0.1), 0.8)};
  // File order: P1 takes both A and B; none is left for P2.
  const Evaluation released = evaluate(p, gt, 0.25, Protocol::Released);
  EXPECT_EQ(released.taken_by, (std::vector<int>{0, 0}));
  expect_counts(released.classes[kChair], 2, 2, 2);
  // Best IoU: P1 takes B, which leaves A to P2.
  const Evaluation best = evaluate(p, gt, 0.25, Protocol::BestIou);
  EXPECT_EQ(best.taken_by, (std::vector<int>{1, 0}));
  expect_counts(best.classes[kChair], 2, 2, 2);
}

// Three chairs in a row, A at x=0, B at x=0.6, C at x=1.2; P1 at x=0.3 overlaps A and B (IoU
// 0.538 each) and C over 0.1 (IoU 0.1/1.9 < 0.25); P2 at x=1.1 overlaps B (IoU 0.5/1.5 = 1/3) and
// C (0.9/1.1). Released: P1 takes A and B, P2 takes C: TP 3. The same file with P2 first: P2
// takes B and C, and P1 then takes A: TP 3 again, in another pairing.
TEST(Protocol, ReleasedFileOrderDecidesWhoTakesAnOverlap) {
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0)), truth(kChair, cube_at(0.6)),
                                       truth(kChair, cube_at(1.2))};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0.3)), pred(kChair, cube_at(1.1))};
  const Evaluation e = evaluate(p, gt, 0.25, Protocol::Released);
  EXPECT_EQ(e.taken_by, (std::vector<int>{0, 0, 1}));
  expect_counts(e.average, 3, 2, 3);
  const std::vector<Prediction> swapped = {p[1], p[0]};
  EXPECT_EQ(evaluate(swapped, gt, 0.25, Protocol::Released).taken_by, (std::vector<int>{1, 0, 0}));
}

TEST(Protocol, BestIoUTakesPredictionsByDescendingScore) {
  // Both predictions overlap only A; the one with the higher score takes it, wherever it is in
  // the file. The released protocol keeps file order.
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0))};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0.1), 0.3), pred(kChair, cube_at(0.2), 0.7)};
  EXPECT_EQ(evaluate(p, gt, 0.25, Protocol::BestIou).taken_by, (std::vector<int>{1}));
  EXPECT_EQ(evaluate(p, gt, 0.25, Protocol::Released).taken_by, (std::vector<int>{0}));
}

TEST(Protocol, AverageIsMicro) {
  // chair: 2 predictions, 1 TP, 1 GT. table: 1 prediction, 0 TP, 3 GT.
  // Pooled: P = 1/3, R = 1/4, F1 = 2/(3+4) = 2/7; the two classes' means would be P 1/4, R 1/2.
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0)), truth(kTable, cube_at(10)),
                                       truth(kTable, cube_at(20)), truth(kTable, cube_at(30))};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0)), pred(kChair, cube_at(5)), pred(kTable, cube_at(40))};
  const Evaluation e = evaluate(p, gt, 0.5, Protocol::Released);
  expect_counts(e.average, 1, 3, 4);
  EXPECT_DOUBLE_EQ(e.average.precision(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(e.average.recall(), 1.0 / 4);
  EXPECT_DOUBLE_EQ(e.average.f1(), 2.0 / 7);
}

TEST(Protocol, OtherClassesAreIgnoredAndCounted) {
  const std::vector<GroundTruth> gt = {truth(-1, cube_at(0)), truth(kChair, cube_at(0))};
  const std::vector<Prediction> p = {pred(-1, cube_at(0)), pred(-1, cube_at(0)), pred(kChair, cube_at(0))};
  const Evaluation e = evaluate(p, gt, 0.5, Protocol::Released);
  expect_counts(e.average, 1, 1, 1);
  EXPECT_EQ(e.ignored_pred, 2);
  EXPECT_EQ(e.ignored_gt, 1);
  EXPECT_EQ(e.taken_by, (std::vector<int>{-1, 2}));
}

TEST(Protocol, MatchingNeverCrossesScenes) {
  const std::vector<GroundTruth> gt = {truth(kChair, cube_at(0), "scene_a")};
  const std::vector<Prediction> p = {pred(kChair, cube_at(0), 0, "scene_b"), pred(kChair, cube_at(0), 0, "scene_a")};
  const Evaluation e = evaluate(p, gt, 0.5, Protocol::Released);
  EXPECT_EQ(e.taken_by, (std::vector<int>{1}));
  expect_counts(e.average, 1, 2, 1);
}

TEST(Protocol, ASideWithoutScenesJoinsTheOtherSidesOnlyScene) {
  std::vector<Prediction> p = {pred(kChair, cube_at(0))};
  std::vector<GroundTruth> gt = {truth(kChair, cube_at(0), "scene0011_00")};
  reconcile_scenes(p, gt);
  EXPECT_EQ(p[0].scene, "scene0011_00");

  std::vector<Prediction> named = {pred(kChair, cube_at(0), 0, "s1")};
  std::vector<GroundTruth> unnamed = {truth(kChair, cube_at(0))};
  reconcile_scenes(named, unnamed);
  EXPECT_EQ(unnamed[0].scene, "s1");
}

TEST(Protocol, ASideWithoutScenesCannotJoinSeveral) {
  std::vector<Prediction> p = {pred(kChair, cube_at(0))};
  std::vector<GroundTruth> gt = {truth(kChair, cube_at(0), "s1"), truth(kChair, cube_at(0), "s2")};
  try {
    reconcile_scenes(p, gt);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "2 scenes in the ground truth but the predictions name none: give each a \"scene\" or set meta.scene");
  }
}

}  // namespace
}  // namespace odam::eval
