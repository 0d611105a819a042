// Detection scores of `eval` on hand-worked examples: matching (duplicates, misses, false
// detections, the distance bound, optimal vs greedy), AP, the seed's Table 1 rates, the distance
// breakdown, don't-care persons, the floor plane, frame pairing and IoU matching.
#include <gtest/gtest.h>

#include <cmath>

#include "detections_builder.h"
#include "engine/core/error.h"
#include "eval/evaluation.h"

namespace vkp {
namespace {

// A person standing on the floor of a level camera 1 m high (y down): centre 0.1 m below the
// optical axis. With no ground plane the floor distance is the x-z distance.
Detection at(double x, double z, double score = 1.0) {
  Detection d;
  d.center = {x, 0.1, z};
  d.height = 1.8;
  d.score = score;
  return d;
}

Detection visible(Detection d, double fraction) {
  d.visible = fraction;
  return d;
}

DetectionsFile file(const std::vector<std::vector<Detection>>& frames) { return test::detections_file(frames); }

Evaluation eval(const DetectionsFile& truth, const DetectionsFile& pred, EvalOptions o = {}) {
  return evaluate(truth, pred, o, {"T.json", "P.json"});
}

TEST(EvaluationMatching, TwoPredictionsOnOnePersonAreOneTrueOneFalse) {
  const Evaluation e = eval(file({{at(0, 4)}}), file({{at(0.1, 4), at(-0.1, 4.1)}}));
  EXPECT_EQ(e.tp, 1);
  EXPECT_EQ(e.fp, 1);
  EXPECT_EQ(e.fn, 0);
  EXPECT_DOUBLE_EQ(e.precision, 0.5);
  EXPECT_DOUBLE_EQ(e.recall, 1.0);
  EXPECT_DOUBLE_EQ(e.f1, 2.0 / 3.0);  // 2·1 / (2·1 + 1 + 0)
}

TEST(EvaluationMatching, MissesAndFalseDetectionsAcrossFrames) {
  // Frame 0: 3 persons, 2 found, 1 false detection far away; frame 1: 1 person, missed.
  const auto truth = file({{at(-2, 5), at(0, 5), at(2, 5)}, {at(0, 3)}});
  const auto pred = file({{at(-2.2, 5), at(0.1, 4.9), at(0, 9)}, {}});
  const Evaluation e = eval(truth, pred);
  EXPECT_EQ(e.frames, 2);
  EXPECT_EQ(e.truths, 4);
  EXPECT_EQ(e.preds, 3);
  EXPECT_EQ(e.tp, 2);
  EXPECT_EQ(e.fp, 1);
  EXPECT_EQ(e.fn, 2);
  EXPECT_DOUBLE_EQ(e.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(e.recall, 0.5);
  EXPECT_DOUBLE_EQ(e.f1, 4.0 / 7.0);  // 2·2 / (2·2 + 1 + 2)
}

TEST(EvaluationMatching, MatchDistanceBoundIsInclusive) {
  const auto truth = file({{at(0, 4)}});
  EXPECT_EQ(eval(truth, file({{at(0.499, 4)}})).tp, 1);
  const Evaluation outside = eval(truth, file({{at(0.501, 4)}}));
  EXPECT_EQ(outside.tp, 0);
  EXPECT_EQ(outside.fp, 1);
  EXPECT_EQ(outside.fn, 1);
  EvalOptions tight;
  tight.rule.max_distance_m = 0.3;  // the distance DESIGN.md's checks use
  EXPECT_EQ(eval(truth, file({{at(0.299, 4)}}), tight).tp, 1);
  EXPECT_EQ(eval(truth, file({{at(0.301, 4)}}), tight).tp, 0);
}

TEST(EvaluationMatching, HeightDoesNotCountInTheFloorDistance) {
  Detection crouching = at(0.2, 4);
  crouching.center.y() = 0.6;  // 0.5 m lower, same floor point
  EXPECT_EQ(eval(file({{at(0, 4)}}), file({{crouching}})).tp, 1);
}

TEST(EvaluationMatching, OptimalWhereNearestFirstWouldPairWrongly) {
  // Persons at x = 0 and 0.7; predictions at 0.45 (0.45 m from the first, 0.25 m from the
  // second) and 1.1 (0.4 m from the second only). Nearest-first takes (second, 0.45) and leaves
  // 1 TP, 1 FP, 1 FN; the optimal matching pairs both.
  const Evaluation e = eval(file({{at(0, 5), at(0.7, 5)}}), file({{at(0.45, 5), at(1.1, 5)}}));
  EXPECT_EQ(e.tp, 2);
  EXPECT_EQ(e.fp, 0);
  EXPECT_EQ(e.fn, 0);
}

TEST(EvaluationAp, WorkedExample) {
  // Frame 0: persons A (-2, 5), B (2, 5); frame 1: person C (0, 5). Predictions by score:
  //   0.9 on A       -> TP 1 FP 0: R 1/3, P 1
  //   0.8 false      -> TP 1 FP 1: R 1/3, P 1/2
  //   0.7 on C       -> TP 2 FP 1: R 2/3, P 2/3
  //   0.6 again on A -> TP 2 FP 2: R 2/3, P 1/2
  //   0.5 on B       -> TP 3 FP 2: R 1,   P 3/5
  // Envelope (best precision at this recall or beyond): 1, 2/3, 3/5 at R = 1/3, 2/3, 1.
  // AP = 1/3·1 + 1/3·2/3 + 1/3·3/5 = (15 + 10 + 9) / 45 = 34/45.
  const auto truth = file({{at(-2, 5), at(2, 5)}, {at(0, 5)}});
  const auto pred = file({{at(-2, 5, 0.9), at(0, 10, 0.8), at(-2.1, 5, 0.6), at(2, 5.1, 0.5)}, {at(0, 5.2, 0.7)}});
  const Evaluation e = eval(truth, pred);
  ASSERT_EQ(e.pr_curve.size(), 5u);
  const double r[] = {1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3, 1.0};
  const double p[] = {1.0, 0.5, 2.0 / 3, 0.5, 0.6};
  const double t[] = {0.9, 0.8, 0.7, 0.6, 0.5};
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(e.pr_curve[k].threshold, t[k]) << k;
    EXPECT_DOUBLE_EQ(e.pr_curve[k].recall, r[k]) << k;
    EXPECT_DOUBLE_EQ(e.pr_curve[k].precision, p[k]) << k;
  }
  EXPECT_NEAR(e.ap, 34.0 / 45.0, 1e-12);
  // The last point is the all-detections score.
  EXPECT_DOUBLE_EQ(e.pr_curve.back().precision, e.precision);
  EXPECT_DOUBLE_EQ(e.pr_curve.back().recall, e.recall);
}

TEST(EvaluationAp, RematchesAtEachThresholdInsteadOfGreedyByScore) {
  // Persons at x = 0 and 0.7. Score 0.9 at x = 0.45 (within 0.5 m of both, nearer the second),
  // score 0.8 at x = 1.1 (near the second only). VOC's greedy pass gives 0.9 the second person
  // and counts 0.8 false: R 1/2 at P 1/2, AP 1/2. Re-matching at threshold 0.8 pairs both:
  // points (R 1/2, P 1), (R 1, P 1), AP 1.
  const Evaluation e = eval(file({{at(0, 5), at(0.7, 5)}}), file({{at(0.45, 5, 0.9), at(1.1, 5, 0.8)}}));
  ASSERT_EQ(e.pr_curve.size(), 2u);
  EXPECT_DOUBLE_EQ(e.pr_curve[0].recall, 0.5);
  EXPECT_DOUBLE_EQ(e.pr_curve[1].recall, 1.0);
  EXPECT_DOUBLE_EQ(e.ap, 1.0);
}

TEST(EvaluationAp, TiedScoresMakeOnePoint) {
  const Evaluation e = eval(file({{at(0, 5), at(3, 5)}}), file({{at(0, 5, 0.5), at(9, 9, 0.5), at(3, 5, 0.2)}}));
  ASSERT_EQ(e.pr_curve.size(), 2u);
  EXPECT_DOUBLE_EQ(e.pr_curve[0].precision, 0.5);  // TP and FP enter together
  EXPECT_DOUBLE_EQ(e.ap, 0.5 * (2.0 / 3.0) + 0.5 * (2.0 / 3.0));  // envelope 2/3 over both halves
}

TEST(EvaluationAp, UndefinedWithoutTruthAndZeroWithoutPredictions) {
  EXPECT_TRUE(std::isnan(eval(file({{}}), file({{at(0, 5)}})).ap));
  const Evaluation none = eval(file({{at(0, 5)}}), file({{}}));
  EXPECT_DOUBLE_EQ(none.ap, 0.0);
  EXPECT_TRUE(std::isnan(none.precision));
  EXPECT_DOUBLE_EQ(none.recall, 0.0);
}

// A truth of `humans` persons (10 per frame, 2 m apart) of whom the first `found` are
// detected, plus `false_detections` predictions far from anyone.
Evaluation seed_case(int humans, int found, int false_detections) {
  std::vector<std::vector<Detection>> truth(humans / 10), pred(humans / 10);
  for (int h = 0; h < humans; ++h) {
    truth[h / 10].push_back(at(2.0 * (h % 10), 5));
    if (h < found) pred[h / 10].push_back(at(2.0 * (h % 10) + 0.1, 5));
  }
  for (int k = 0; k < false_detections; ++k) pred[k % pred.size()].push_back(at(2.0 * (k / pred.size()), 20));
  return eval(file(truth), file(pred));
}

TEST(EvaluationSeedRates, ReproduceTable1OfSeed000) {
  // seed 000 Table 1 (TP rate %, FD rate %, precision %): FD rate is false detections over the
  // number of humans, so precision = TP rate / (TP rate + FD rate). With 1000 humans the rows'
  // counts are 10x the percentages. The table rounds all three to 0.1 %, so its precision
  // can differ from one recomputed from its rounded rates by up to about 0.1 %
  // (Template(full scan): 73.6 / 88.8 = 82.88 against the printed 82.8).
  const struct {
    const char* row;
    double tp_rate, fd_rate, precision;
  } table1[] = {{"HOG(full scan)", 79.4, 9.6, 89.2},      {"Template(full scan)", 73.6, 15.2, 82.8},
                {"Template(proposed)", 72.3, 8.2, 89.8},  {"asc(full scan)", 82.9, 37.9, 68.6},
                {"asc(proposed)", 81.4, 12.8, 86.4},      {"Both(full scan)", 82.9, 15.0, 84.7},
                {"Both(proposed)", 80.5, 7.9, 91.1}};
  for (const auto& row : table1) {
    const Evaluation e = seed_case(1000, static_cast<int>(std::lround(row.tp_rate * 10)),
                                   static_cast<int>(std::lround(row.fd_rate * 10)));
    EXPECT_NEAR(100 * e.tp_rate, row.tp_rate, 1e-9) << row.row;
    EXPECT_NEAR(100 * e.fd_rate, row.fd_rate, 1e-9) << row.row;
    EXPECT_NEAR(100 * e.seed_precision, row.precision, 0.1) << row.row;
    EXPECT_DOUBLE_EQ(e.seed_precision, e.precision) << row.row;
  }
}

TEST(EvaluationSeedRates, FdRateCanExceedOne) {
  const Evaluation e = eval(file({{at(0, 5)}}), file({{at(0, 5), at(3, 5), at(6, 5)}}));
  EXPECT_DOUBLE_EQ(e.tp_rate, 1.0);
  EXPECT_DOUBLE_EQ(e.fd_rate, 2.0);  // against every human, not every detection
  EXPECT_DOUBLE_EQ(e.seed_precision, 1.0 / 3.0);
}

TEST(EvaluationByDistance, BinsByTruthDistanceAndFalseDetectionsByTheirOwn) {
  // Truths: 1.5 m (found), 3.2 m (missed), 5.9 m (found by a prediction at 6.1 m).
  // False detections at 0.5 m and at (2, 3) = 3.61 m.
  const auto truth = file({{at(0, 1.5), at(0, 3.2), at(0, 5.9)}});
  const auto pred = file({{at(0, 1.6), at(0, 6.1), at(0, 0.5), at(2, 3)}});
  const Evaluation e = eval(truth, pred);
  ASSERT_EQ(e.by_distance.size(), 4u);
  const auto& b0 = e.by_distance[0];
  EXPECT_EQ(b0.min_m, 0);
  EXPECT_EQ(b0.fp, 1);
  EXPECT_EQ(b0.truths, 0);
  EXPECT_TRUE(std::isnan(b0.recall));
  EXPECT_DOUBLE_EQ(b0.precision, 0.0);
  const auto& b1 = e.by_distance[1];
  EXPECT_EQ(b1.min_m, 1);
  EXPECT_EQ(b1.tp, 1);
  EXPECT_DOUBLE_EQ(b1.recall, 1.0);
  EXPECT_DOUBLE_EQ(b1.precision, 1.0);
  const auto& b3 = e.by_distance[2];
  EXPECT_EQ(b3.min_m, 3);
  EXPECT_EQ(b3.fn, 1);
  EXPECT_EQ(b3.fp, 1);
  EXPECT_DOUBLE_EQ(b3.recall, 0.0);
  EXPECT_DOUBLE_EQ(b3.precision, 0.0);
  const auto& b5 = e.by_distance[3];
  EXPECT_EQ(b5.min_m, 5);  // the truth's bin, not the prediction's 6 m
  EXPECT_EQ(b5.tp, 1);
  EXPECT_EQ(b5.fp, 0);
}

TEST(EvaluationDontCare, MatchedOrNotTheyAreNotCounted) {
  EvalOptions o;
  o.min_visible = 0.5;
  const auto truth = file({{visible(at(0, 3), 0.2), visible(at(0, 6), 0.9), visible(at(0, 9), 0.1)}});
  const Evaluation e = eval(truth, file({{at(0, 3.1), at(0, 6.1)}}), o);
  EXPECT_EQ(e.truths, 1);
  EXPECT_EQ(e.dont_care, 2);
  EXPECT_EQ(e.tp, 1);
  EXPECT_EQ(e.fp, 0);
  EXPECT_EQ(e.fn, 0);
  EXPECT_EQ(e.ignored, 1);
  EXPECT_DOUBLE_EQ(e.precision, 1.0);
  // With the default threshold 0 every person counts.
  const Evaluation all = eval(truth, file({{at(0, 3.1), at(0, 6.1)}}));
  EXPECT_EQ(all.truths, 3);
  EXPECT_EQ(all.fn, 1);
}

// A person not one pixel of which has a reading (the simulator's visible 0: hidden, or beyond the
// sensor's range) is don't care even with the default minimum: no detector could find it.
TEST(EvaluationDontCare, APersonWithNoPixelReadIsDontCareWhateverTheMinimum) {
  const auto truth = file({{visible(at(0, 3), 0.0), visible(at(0, 6), 0.05)}});
  const Evaluation e = eval(truth, file({{at(0, 6.1)}}));
  EXPECT_EQ(e.truths, 1);
  EXPECT_EQ(e.dont_care, 1);
  EXPECT_EQ(e.tp, 1);
  EXPECT_EQ(e.fn, 0);
}

TEST(EvaluationDontCare, ACountedPersonIsMatchedFirst) {
  // The prediction at 4.3 m is nearer the don't-care person (4.4 m) than the counted one
  // (4.0 m); it must go to the counted one, or that person would be a miss.
  EvalOptions o;
  o.min_visible = 0.5;
  const auto truth = file({{visible(at(0, 4.0), 1.0), visible(at(0, 4.4), 0.1)}});
  const Evaluation e = eval(truth, file({{at(0, 4.3)}}), o);
  EXPECT_EQ(e.tp, 1);
  EXPECT_EQ(e.fn, 0);
  EXPECT_EQ(e.ignored, 0);
}

TEST(EvaluationDontCare, ASecondPredictionOnADontCarePersonIsFalse) {
  EvalOptions o;
  o.min_visible = 0.5;
  const Evaluation e = eval(file({{visible(at(0, 4), 0.1)}}), file({{at(0, 4.1), at(0.1, 4)}}), o);
  EXPECT_EQ(e.ignored, 1);
  EXPECT_EQ(e.fp, 1);
}

// A camera looking down: up is (0, -0.8, -0.6) in its frame. A prediction 1 m "higher" along
// that normal stands on the same floor point, but is 0.6 m away in x-z.
FloorPlane tilted() { return FloorPlane{{0, -0.8, -0.6, 2.0}}; }

TEST(EvaluationFloor, UsesTheTruthPlaneElseThePredictionsElseLevel) {
  const Detection t = at(0.5, 4);
  Detection p = t;
  p.center += tilted().normal();
  DetectionsFile truth = file({{t}}), pred = file({{p}});
  EXPECT_EQ(eval(truth, pred).tp, 0);  // no plane: x-z distance 0.6 m
  pred.ground_plane = tilted();
  EXPECT_EQ(eval(truth, pred).tp, 1);
  EXPECT_EQ(eval(truth, pred).floor_source, "pred");
  truth.ground_plane = tilted();
  pred.ground_plane = FloorPlane{};  // level: would give 0.6 m
  EXPECT_EQ(eval(truth, pred).tp, 1);
  EXPECT_EQ(eval(truth, pred).floor_source, "truth");
}

TEST(EvaluationFloor, RejectsANormalThatIsNotUnit) {
  DetectionsFile truth = file({{at(0, 4)}});
  truth.ground_plane = FloorPlane{{0, -2, 0, 1}};
  try {
    eval(truth, file({{}}));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("T.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ground_plane"), std::string::npos) << e.what();
  }
}

std::string error_of(const DetectionsFile& truth, const DetectionsFile& pred, EvalOptions o = {}) {
  try {
    eval(truth, pred, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(EvaluationFrames, PairedByFrameNumber) {
  DetectionsFile truth = file({{at(0, 4)}, {at(0, 5)}, {at(0, 6)}});
  DetectionsFile pred = file({{at(0, 6)}});
  pred.frames[0].frame = 2;  // frames 0 and 1 absent: their persons are misses
  const Evaluation e = eval(truth, pred);
  EXPECT_EQ(e.frames, 3);
  EXPECT_EQ(e.tp, 1);
  EXPECT_EQ(e.fn, 2);
  pred.frames[0].frame = 7;
  const std::string err = error_of(truth, pred);
  EXPECT_NE(err.find("P.json: frame 7"), std::string::npos) << err;
  truth.frames[1].frame = 0;
  EXPECT_NE(error_of(truth, file({{}})).find("T.json: frame 0 appears twice"), std::string::npos);
}

TEST(EvaluationFrames, RejectsABadMatchDistance) {
  EvalOptions o;
  o.rule.max_distance_m = -0.1;
  EXPECT_NE(error_of(file({{}}), file({{}}), o).find("match distance"), std::string::npos);
}

Detection boxed(double u, double v, double w, double h, double x) {
  Detection d = at(x, 5);
  d.box = {u, v, w, h};
  return d;
}

TEST(EvaluationIou, MatchesBoxesAtHalfOverlap) {
  EvalOptions o;
  o.rule.kind = MatchRule::Kind::box_iou;
  const auto truth = file({{boxed(100, 100, 50, 100, 0)}});
  // Shifted 10 px: intersection 40·100, union 5000 + 5000 - 4000: IoU 2/3, though 3 m away.
  EXPECT_EQ(eval(truth, file({{boxed(110, 100, 50, 100, 3)}}), o).tp, 1);
  // Shifted 30 px: IoU 2000 / 8000 = 0.25.
  EXPECT_EQ(eval(truth, file({{boxed(130, 100, 50, 100, 0)}}), o).tp, 0);
  EXPECT_NEAR(box_iou({0, 0, 2, 2}, {1, 1, 2, 2}), 1.0 / 7.0, 1e-12);
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 2, 2}, {2, 0, 2, 2}), 0.0);
}

TEST(EvaluationIou, NeedsBoxes) {
  EvalOptions o;
  o.rule.kind = MatchRule::Kind::box_iou;
  const std::string err = error_of(file({{boxed(100, 100, 50, 100, 0)}}), file({{at(0, 5)}}), o);
  EXPECT_NE(err.find("P.json: frame 0: detections[0]"), std::string::npos) << err;
}

}  // namespace
}  // namespace vkp
