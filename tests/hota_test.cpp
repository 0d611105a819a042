// HOTA (Luiten et al., IJCV 2021) on hand-worked sequences. Definitions used in the comments, at
// one alpha: a truth-track pair matched in a frame with similarity >= alpha is a TP; an unmatched
// truth an FN, an unmatched track an FP; DetA = TP / (TP + FN + FP). For a TP c of ids (g, k):
// TPA(c) = frames in which g and k are a TP, FNA(c) = frames of g not matched to k, FPA(c) =
// frames of k not matched to g, A(c) = TPA / (TPA + FNA + FPA), AssA = mean of A over all TPs,
// HOTA_alpha = sqrt(DetA·AssA), and HOTA = the mean over the 19 alphas 0.05, 0.10, ..., 0.95.
#include <gtest/gtest.h>

#include <cmath>

#include "detections_builder.h"
#include "engine/core/error.h"
#include "eval/evaluation.h"
#include "eval/hota.h"

namespace vkp {
namespace {

HotaFrame frame(std::vector<int> truths, std::vector<int> tracks, const std::vector<std::vector<double>>& sim) {
  HotaFrame f;
  f.truth_ids = std::move(truths);
  f.track_ids = std::move(tracks);
  f.similarity = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(f.truth_ids.size()),
                                       static_cast<Eigen::Index>(f.track_ids.size()));
  for (size_t i = 0; i < sim.size(); ++i)
    for (size_t j = 0; j < sim[i].size(); ++j) f.similarity(i, j) = sim[i][j];
  return f;
}

// Index of alpha = 0.05 (k + 1) in by_alpha.
constexpr int kAlphaHalf = 9;        // 0.50
constexpr int kAlphaSixTenths = 11;  // 0.60

TEST(HotaScores, AlphasAreTrackEvalsNineteen) {
  const std::vector<double> a = hota_alphas();
  ASSERT_EQ(a.size(), 19u);
  EXPECT_DOUBLE_EQ(a.front(), 0.05);
  EXPECT_NEAR(a[kAlphaHalf], 0.5, 1e-15);
  EXPECT_NEAR(a[kAlphaSixTenths], 0.6, 1e-15);
  EXPECT_NEAR(a.back(), 0.95, 1e-15);
}

TEST(HotaScores, PerfectSequenceIsOne) {
  // Two persons, each always found exactly by its own track: at every alpha TP = 6, FN = FP = 0,
  // and each TP's A = 3 / (3 + 0 + 0) = 1.
  std::vector<HotaFrame> frames(3, frame({1, 2}, {10, 20}, {{1, 0}, {0, 1}}));
  const HotaScores s = hota_scores(frames);
  EXPECT_DOUBLE_EQ(s.hota, 1.0);
  EXPECT_DOUBLE_EQ(s.deta, 1.0);
  EXPECT_DOUBLE_EQ(s.assa, 1.0);
  EXPECT_DOUBLE_EQ(s.loca, 1.0);
  for (double v : {s.detre, s.detpr, s.assre, s.asspr}) EXPECT_DOUBLE_EQ(v, 1.0);
  for (const auto& a : s.by_alpha) EXPECT_EQ(a.tp, 6);
}

TEST(HotaScores, TrackThatChangesIdHalfwayHasAssAOneHalf) {
  // Person 1 in frames 0-3, found exactly by track 10 in frames 0-1 and track 11 in 2-3.
  // Every alpha: TP = 4, DetA = 1. For (1, 10): TPA 2, FNA 2 (frames 2-3), FPA 0: A = 1/2;
  // (1, 11) likewise: AssA = 1/2, HOTA = sqrt(1/2). AssRe = 2/4 = 1/2, AssPr = 2/2 = 1.
  const std::vector<HotaFrame> frames = {frame({1}, {10}, {{1}}), frame({1}, {10}, {{1}}), frame({1}, {11}, {{1}}),
                                         frame({1}, {11}, {{1}})};
  const HotaScores s = hota_scores(frames);
  EXPECT_DOUBLE_EQ(s.deta, 1.0);
  EXPECT_DOUBLE_EQ(s.assa, 0.5);
  EXPECT_DOUBLE_EQ(s.hota, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(s.assre, 0.5);
  EXPECT_DOUBLE_EQ(s.asspr, 1.0);
}

TEST(HotaScores, TwoTracksSwappingOnTwoFramesHaveAssAOneThird) {
  // Frame 0: 10 on person 1, 20 on 2; frame 1: swapped. Every pair is a TP once: TPA 1,
  // FNA 1, FPA 1, A = 1/3; DetA = 1, AssA = 1/3, HOTA = sqrt(1/3).
  const std::vector<HotaFrame> frames = {frame({1, 2}, {10, 20}, {{1, 0}, {0, 1}}),
                                         frame({1, 2}, {10, 20}, {{0, 1}, {1, 0}})};
  const HotaScores s = hota_scores(frames);
  EXPECT_DOUBLE_EQ(s.deta, 1.0);
  EXPECT_NEAR(s.assa, 1.0 / 3, 1e-12);
  EXPECT_NEAR(s.hota, std::sqrt(1.0 / 3), 1e-12);
}

// Person 1 in frames 0-3, track 10 on it in all four, a second track 20 beside it in frame 3:
//   frames 0-2: sim(1, 10) = 0.8          frame 3: sim(1, 10) = 0.55, sim(1, 20) = 0.9
// Global alignment: potential matches (1, 10) = 3·0.8 / (0.8 + 0.8 − 0.8) + 0.55 / (1.45 + 0.55 −
// 0.55) = 3 + 11/29 = 98/29, so GAS(1, 10) = (98/29) / (4 + 4 − 98/29) = 49/67 ≈ 0.731;
// (1, 20) = 0.9 / 1.45 = 18/29, GAS(1, 20) = (18/29) / (4 + 1 − 18/29) = 18/127 ≈ 0.142.
// Frame 3 matches by GAS·sim: 0.731·0.55 = 0.402 against 0.142·0.9 = 0.128, so (1, 10) although
// track 20 is nearer.
std::vector<HotaFrame> second_track_in_the_last_frame() {
  std::vector<HotaFrame> frames(3, frame({1}, {10}, {{0.8}}));
  frames.push_back(frame({1}, {10, 20}, {{0.55, 0.9}}));
  return frames;
}

TEST(HotaScores, WorkedExampleAtOneAlphaFollowsThePaper) {
  // At alpha = 0.5 both of frame 3's pairs are allowed and the paper's matching (most matches,
  // then alignment) also takes (1, 10). TP = 4, FN = 0, FP = 1 (track 20): DetA = 4/5,
  // DetRe = 4/4, DetPr = 4/5. The TPs' A: TPA(1, 10) = 4, FNA = 4 − 4 = 0, FPA = 4 − 4 = 0:
  // A = 1, AssA = AssRe = AssPr = 1. HOTA_0.5 = sqrt(4/5). LocA = (3·0.8 + 0.55) / 4 = 0.7375.
  const HotaAtAlpha a = hota_scores(second_track_in_the_last_frame()).by_alpha[kAlphaHalf];
  EXPECT_EQ(a.tp, 4);
  EXPECT_EQ(a.fn, 0);
  EXPECT_EQ(a.fp, 1);
  EXPECT_DOUBLE_EQ(a.deta, 0.8);
  EXPECT_DOUBLE_EQ(a.detre, 1.0);
  EXPECT_DOUBLE_EQ(a.detpr, 0.8);
  EXPECT_DOUBLE_EQ(a.assa, 1.0);
  EXPECT_DOUBLE_EQ(a.assre, 1.0);
  EXPECT_DOUBLE_EQ(a.asspr, 1.0);
  EXPECT_DOUBLE_EQ(a.hota, std::sqrt(0.8));
  EXPECT_NEAR(a.loca, 0.7375, 1e-12);
}

TEST(HotaScores, OneMatchingPerFrameServesEveryAlpha) {
  // TrackEval matches each frame once and thresholds the pairs per alpha. At alpha = 0.6 frame
  // 3's chosen pair (1, 10) has 0.55 < 0.6: TP = 3, FN = 1, FP = 2 (both tracks of frame 3),
  // DetA = 3/6. TPA(1, 10) = 3, FNA = 1, FPA = 1: A = 3/5 = AssA; AssRe = AssPr = 3/4;
  // HOTA = sqrt(0.5·0.6). (Matching anew at this alpha would have taken (1, 20) in frame 3.)
  const HotaAtAlpha a = hota_scores(second_track_in_the_last_frame()).by_alpha[kAlphaSixTenths];
  EXPECT_EQ(a.tp, 3);
  EXPECT_EQ(a.fn, 1);
  EXPECT_EQ(a.fp, 2);
  EXPECT_DOUBLE_EQ(a.deta, 0.5);
  EXPECT_DOUBLE_EQ(a.assa, 0.6);
  EXPECT_DOUBLE_EQ(a.assre, 0.75);
  EXPECT_DOUBLE_EQ(a.asspr, 0.75);
  EXPECT_DOUBLE_EQ(a.hota, std::sqrt(0.3));
  EXPECT_DOUBLE_EQ(a.loca, 0.8);
}

TEST(HotaScores, OneFrameAveragesOverTheAlphas) {
  // Track 10 on person 1 at similarity 0.62, track 20 on person 2 at 0.33.
  //   alpha 0.05-0.30 (6 alphas): TP 2: DetA 1, AssA 1, HOTA 1, LocA 0.475, DetRe = DetPr = 1
  //   alpha 0.35-0.60 (6): TP 1, FN 1, FP 1: DetA 1/3, AssA 1 (A = 1/1), HOTA sqrt(1/3),
  //                        LocA 0.62, DetRe = DetPr = 1/2
  //   alpha 0.65-0.95 (7): TP 0: DetA 0, AssA 0, HOTA 0, LocA 1 (TrackEval's value), DetRe 0
  const HotaScores s = hota_scores({frame({1, 2}, {10, 20}, {{0.62, 0}, {0, 0.33}})});
  EXPECT_NEAR(s.hota, (6 + 6 * std::sqrt(1.0 / 3)) / 19, 1e-12);
  EXPECT_NEAR(s.deta, (6 + 6.0 / 3) / 19, 1e-12);
  EXPECT_NEAR(s.assa, 12.0 / 19, 1e-12);
  EXPECT_NEAR(s.loca, (6 * 0.475 + 6 * 0.62 + 7) / 19, 1e-12);
  EXPECT_NEAR(s.detre, (6 + 6 * 0.5) / 19, 1e-12);
  EXPECT_NEAR(s.detpr, (6 + 6 * 0.5) / 19, 1e-12);
  EXPECT_EQ(s.by_alpha[5].tp, 2);
  EXPECT_EQ(s.by_alpha[6].tp, 1);
  EXPECT_EQ(s.by_alpha[11].tp, 1);
  EXPECT_EQ(s.by_alpha[12].tp, 0);
}

TEST(HotaScores, OnlyFalsePositivesScoreZero) {
  // Track 10 never near person 1: at every alpha TP 0, FN 2, FP 2.
  const HotaScores s = hota_scores(std::vector<HotaFrame>(2, frame({1}, {10}, {{0}})));
  EXPECT_EQ(s.by_alpha[0].fn, 2);
  EXPECT_EQ(s.by_alpha[0].fp, 2);
  for (double v : {s.hota, s.deta, s.assa, s.detre, s.detpr, s.assre, s.asspr}) EXPECT_DOUBLE_EQ(v, 0.0);
  EXPECT_TRUE(std::isnan(s.loca));  // no match at any alpha
}

TEST(HotaScores, NoTracksScoreZeroAndHaveNoPrecision) {
  // TP 0, FN 3: DetA = 0/3, HOTA 0; DetPr = 0/0.
  const HotaScores s = hota_scores({frame({1, 2}, {}, {}), frame({1}, {}, {})});
  EXPECT_EQ(s.by_alpha[0].fn, 3);
  EXPECT_DOUBLE_EQ(s.hota, 0.0);
  EXPECT_DOUBLE_EQ(s.deta, 0.0);
  EXPECT_DOUBLE_EQ(s.detre, 0.0);
  EXPECT_TRUE(std::isnan(s.detpr));
}

TEST(HotaScores, EmptyTruthScoresZeroAndHasNoRecall) {
  // TP 0, FP 2: DetA = 0/2, HOTA 0; DetRe = 0/0.
  const HotaScores s = hota_scores({frame({}, {10}, {}), frame({}, {10}, {})});
  EXPECT_EQ(s.by_alpha[0].fp, 2);
  EXPECT_DOUBLE_EQ(s.hota, 0.0);
  EXPECT_DOUBLE_EQ(s.deta, 0.0);
  EXPECT_DOUBLE_EQ(s.detpr, 0.0);
  EXPECT_TRUE(std::isnan(s.detre));
}

TEST(HotaScores, NothingToScoreIsUndefined) {
  for (const auto& frames : {std::vector<HotaFrame>{}, std::vector<HotaFrame>{frame({}, {}, {})}}) {
    const HotaScores s = hota_scores(frames);
    EXPECT_TRUE(std::isnan(s.hota));
    EXPECT_TRUE(std::isnan(s.deta));
    EXPECT_EQ(s.by_alpha.size(), 19u);
  }
}

TEST(HotaScores, RejectsASimilarityOfTheWrongShape) {
  HotaFrame f = frame({1, 2}, {10}, {{1}, {0}});
  f.similarity.resize(1, 1);
  EXPECT_THROW(hota_scores({f}), Error);
}

TEST(HotaScores, FloorSimilarityFallsLinearlyToTheMatchDistance) {
  EXPECT_DOUBLE_EQ(floor_similarity(0.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(floor_similarity(0.25, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(floor_similarity(0.5, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(floor_similarity(2.0, 0.5), 0.0);
  EXPECT_THROW(floor_similarity(0.1, 0.0), Error);
}

// ---- HOTA of `eval`'s lined-up files ----

Detection person(double x, int id, double visible = 1.0) {
  Detection d;
  d.center = {x, 0.1, 5};
  d.box = {100 * x + 300, 100, 10, 10};
  d.id = id;
  d.visible = visible;
  return d;
}

Detection track(double x, std::optional<int> track_id) {
  Detection d;
  d.center = {x, 0.1, 5};
  d.box = {100 * x + 300, 100, 10, 10};
  d.track_id = track_id;
  return d;
}

DetectionsFile file(const std::vector<std::vector<Detection>>& frames) { return test::detections_file(frames); }

HotaResult hota_of(const DetectionsFile& truth, const DetectionsFile& pred, EvalOptions o = {}) {
  return evaluate(truth, pred, o, {"T.json", "P.json"}).hota;
}

TEST(HotaEvaluation, SimilarityFromFloorDistanceAndTheMatchDistance) {
  // 0.12 m off: similarity 1 − 0.12/0.5 = 0.76, a match at alpha 0.05-0.75 (15 of 19), where
  // HOTA_alpha = 1, and none above (HOTA_alpha 0): HOTA = 15/19. At 1 m: 1 − 0.12 = 0.88, a
  // match up to alpha 0.85 (17 of 19).
  const auto truth = file({{person(0, 1)}});
  const auto pred = file({{track(0.12, 10)}});
  const HotaResult r = hota_of(truth, pred);
  ASSERT_TRUE(r.scores) << r.skipped_because;
  EXPECT_NEAR(r.scores->hota, 15.0 / 19, 1e-12);
  EXPECT_NEAR(r.scores->loca, (15 * 0.76 + 4) / 19, 1e-12);
  EvalOptions wide;
  wide.rule.max_distance_m = 1.0;
  const HotaResult w = hota_of(truth, pred, wide);
  ASSERT_TRUE(w.scores) << w.skipped_because;
  EXPECT_NEAR(w.scores->hota, 17.0 / 19, 1e-12);
}

TEST(HotaEvaluation, BoxMatchingUsesTheBoxIou) {
  // Boxes 10x10 and 10x7.7 at the same corner: IoU 0.77, a match at alpha 0.05-0.75.
  EvalOptions o;
  o.rule.kind = MatchRule::Kind::box_iou;
  Detection t = track(0, 10);
  t.box.h = 7.7;
  const HotaResult r = hota_of(file({{person(0, 1)}}), file({{t}}), o);
  ASSERT_TRUE(r.scores) << r.skipped_because;
  EXPECT_NEAR(r.scores->hota, 15.0 / 19, 1e-12);
}

TEST(HotaEvaluation, DontCarePersonsAndUntrackedPredictionsAreLeftOut) {
  // Person 2 has no pixel read (don't care): track 20 on it is dropped, not an FP; the untracked
  // prediction is a tracker's unconfirmed detection, dropped too. What is left is exact.
  const auto truth = file({{person(0, 1), person(3, 2, 0.0)}});
  const auto pred = file({{track(0, 10), track(3.1, 20), track(-3, std::nullopt)}});
  const HotaResult r = hota_of(truth, pred);
  ASSERT_TRUE(r.scores) << r.skipped_because;
  EXPECT_EQ(r.scores->by_alpha[0].tp, 1);
  EXPECT_EQ(r.scores->by_alpha[0].fp, 0);
  EXPECT_EQ(r.scores->by_alpha[0].fn, 0);
  EXPECT_DOUBLE_EQ(r.scores->hota, 1.0);
}

TEST(HotaEvaluation, EmptyTruthScoresZero) {
  // gt = 0: MOTA is undefined; HOTA is 0 (DetA = 0 / FP) and DetRe undefined.
  const Evaluation e = evaluate(file({{}, {}}), file({{track(0, 10)}, {track(0, 10)}}), {}, {"T.json", "P.json"});
  ASSERT_TRUE(e.hota.scores) << e.hota.skipped_because;
  EXPECT_DOUBLE_EQ(e.hota.scores->hota, 0.0);
  EXPECT_TRUE(std::isnan(e.hota.scores->detre));
  ASSERT_TRUE(e.tracking.scores);
  EXPECT_TRUE(std::isnan(e.tracking.scores->mota));
}

TEST(HotaEvaluation, OnlyDontCareIsNothingToScore) {
  const HotaResult r = hota_of(file({{person(0, 1, 0.0)}}), file({{track(0, 10)}}));
  ASSERT_TRUE(r.scores) << r.skipped_because;
  EXPECT_TRUE(std::isnan(r.scores->hota));
}

TEST(HotaEvaluation, SkippedWithAReason) {
  const auto truth = file({{person(0, 1)}});
  HotaResult r = hota_of(truth, file({{track(0, std::nullopt)}}));
  EXPECT_FALSE(r.scores);
  EXPECT_NE(r.skipped_because.find("track_id"), std::string::npos) << r.skipped_because;

  EvalOptions zero;
  zero.rule.max_distance_m = 0;
  const Evaluation e = evaluate(truth, file({{track(0, 10)}}), zero, {"T.json", "P.json"});
  EXPECT_TRUE(e.tracking.scores);
  EXPECT_FALSE(e.hota.scores);
  EXPECT_NE(e.hota.skipped_because.find("match distance"), std::string::npos) << e.hota.skipped_because;

  EvalOptions recorded;
  recorded.rule = MatchRule::recorded();
  r = hota_of(truth, file({{track(0, 10)}}), recorded);
  EXPECT_FALSE(r.scores);
  EXPECT_NE(r.skipped_because.find("recorded truth"), std::string::npos) << r.skipped_because;
}

TEST(HotaEvaluation, RejectsATrackIdTwiceInOneFrame) {
  const EvalSources sources{"T.json", "P.json"};
  const EvalFrames frames =
      line_up_frames(file({{person(0, 1)}}), file({{track(0, 10), track(3, 10)}}), {}, sources);
  try {
    evaluate_hota(frames, MatchRule{}, sources);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("P.json: frame 0: track_id 10 appears twice"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vkp
