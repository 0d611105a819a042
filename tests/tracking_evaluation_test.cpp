// Tracking scores of `eval` on hand-worked sequences: ID switches (a track swap mid-sequence,
// a person's last match across a gap), CLEAR MOT's kept correspondences, MOTA, MOTP and IDF1,
// and one sequence scored by hand from the published definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "detections_builder.h"
#include "engine/core/error.h"
#include "eval/evaluation.h"

namespace vkp {
namespace {

Detection person(double x, int id, double z = 5) {
  Detection d;
  d.center = {x, 0.1, z};
  d.id = id;
  return d;
}

Detection track(double x, int track_id, double z = 5) {
  Detection d;
  d.center = {x, 0.1, z};
  d.track_id = track_id;
  return d;
}

DetectionsFile file(const std::vector<std::vector<Detection>>& frames) { return test::detections_file(frames); }

TrackingScores scores(const DetectionsFile& truth, const DetectionsFile& pred, EvalOptions o = {}) {
  const Evaluation e = evaluate(truth, pred, o, {"T.json", "P.json"});
  EXPECT_TRUE(e.tracking.scores.has_value()) << e.tracking.skipped_because;
  return e.tracking.scores.value_or(TrackingScores{});
}

TEST(TrackingScores, TrackSwapMidSequence) {
  // Persons 1 (x = -1) and 2 (x = +1) in frames 0..3.
  //   f0: track 10 on 1, 20 on 2 (0.1 m off)       matches 2
  //   f1: track 10 on 1 (0.2 m off), 20 missing     matches 1, FN 1
  //   f2: tracks swap: 20 on 1, 10 on 2 (0.2 m)     matches 2, switches 2 (1: 10->20; 2: 20->10,
  //                                                 its last match being frame 0's)
  //   f3: same as f2, and track 30 far away         matches 2, FP 1
  // GT 8: MOTA = 1 - (1 + 1 + 2) / 8 = 0.5; MOTP = (2·0.1 + 5·0.2) / 7 = 1.2 / 7.
  // Overlaps: (1,10) 2, (2,20) 1, (1,20) 2, (2,10) 2: the best mapping 1-20, 2-10 gives IDTP 4;
  // hypotheses 2 + 1 + 2 + 3 = 8: IDF1 = 2·4 / (8 + 8) = 0.5.
  const auto truth = file({{person(-1, 1), person(1, 2)},
                           {person(-1, 1), person(1, 2)},
                           {person(-1, 1), person(1, 2)},
                           {person(-1, 1), person(1, 2)}});
  const auto pred = file({{track(-0.9, 10), track(1.1, 20)},
                          {track(-0.8, 10)},
                          {track(-0.8, 20), track(1.2, 10)},
                          {track(-0.8, 20), track(1.2, 10), track(5, 30)}});
  const TrackingScores s = scores(truth, pred);
  EXPECT_EQ(s.gt, 8);
  EXPECT_EQ(s.matches, 7);
  EXPECT_EQ(s.fn, 1);
  EXPECT_EQ(s.fp, 1);
  EXPECT_EQ(s.id_switches, 2);
  EXPECT_DOUBLE_EQ(s.mota, 0.5);
  EXPECT_NEAR(s.motp, 1.2 / 7.0, 1e-12);
  EXPECT_EQ(s.hypotheses, 8);
  EXPECT_EQ(s.idtp, 4);
  EXPECT_DOUBLE_EQ(s.idf1, 0.5);
  EXPECT_DOUBLE_EQ(s.idp, 0.5);
  EXPECT_DOUBLE_EQ(s.idr, 0.5);
}

TEST(TrackingScores, HandWorkedSequenceGivesThePublishedScores) {
  // Persons 1, 2, 3 at x = -2, 0, +2 in frames 0..3 (match distance 0.5 m); each prediction's
  // floor distance from its person in brackets.
  //   f0: 10 on 1 (0.1), 20 on 2 (0.2), 30 on 3 (0.0)
  //   f1: 10 on 1 (0.1), 20 on 2 (0.1), 30 on 3 (0.3)
  //   f2: 10 on 1 (0.0), 40 on 2 (0.2), 30 on 3 (0.1), and 50 at x = 5, near no one
  //   f3: 10 on 1 (0.2), 40 on 2 (0.1); person 3 not found
  // CLEAR MOT (Bernardin and Stiefelhagen 2008): GT = sum of g_t = 12; c_t = 3, 3, 3, 2, so
  // 11 matches; misses m = 1 (person 3 in f3), false positives fp = 1 (50 in f2), mismatches
  // mme = 1 (person 2's correspondence changes from 20 to 40 in f2, contradicting f1's).
  //   MOTA = 1 - (m + fp + mme) / GT = 1 - 3/12 = 0.75
  //   MOTP = sum of d / sum of c_t = (0.3 + 0.5 + 0.3 + 0.3) / 11 = 1.4 / 11
  // Identity scores (Ristani et al. 2016): truth trajectories 1, 2, 3 of 4 frames each (12);
  // computed trajectories 10 (4 frames), 20 (2), 30 (3), 40 (2), 50 (1): 12. The bipartite
  // match of most agreeing frames is 1-10 (4), 3-30 (3) and 2 with 20 or 40 (2): IDTP = 9,
  // IDFN = 12 - 9 = 3, IDFP = 12 - 9 = 3.
  //   IDF1 = 2 IDTP / (2 IDTP + IDFP + IDFN) = 18 / 24 = 0.75, IDP = 9/12, IDR = 9/12
  const auto truth = file({{person(-2, 1), person(0, 2), person(2, 3)},
                           {person(-2, 1), person(0, 2), person(2, 3)},
                           {person(-2, 1), person(0, 2), person(2, 3)},
                           {person(-2, 1), person(0, 2), person(2, 3)}});
  const auto pred = file({{track(-1.9, 10), track(0.2, 20), track(2.0, 30)},
                          {track(-2.1, 10), track(-0.1, 20), track(2.3, 30)},
                          {track(-2.0, 10), track(0.2, 40), track(1.9, 30), track(5, 50)},
                          {track(-1.8, 10), track(0.1, 40)}});
  const TrackingScores s = scores(truth, pred);
  EXPECT_EQ(s.gt, 12);
  EXPECT_EQ(s.matches, 11);
  EXPECT_EQ(s.fn, 1);
  EXPECT_EQ(s.fp, 1);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_DOUBLE_EQ(s.mota, 0.75);
  EXPECT_NEAR(s.motp, 1.4 / 11, 1e-12);
  EXPECT_EQ(s.hypotheses, 12);
  EXPECT_EQ(s.idtp, 9);
  EXPECT_DOUBLE_EQ(s.idf1, 0.75);
  EXPECT_DOUBLE_EQ(s.idp, 0.75);
  EXPECT_DOUBLE_EQ(s.idr, 0.75);
}

TEST(TrackingScores, KeepsThePreviousCorrespondenceWhileWithinDistance) {
  // Frame 1 brings track 20 nearer person 1 than its track 10 (0.05 m against 0.4 m): CLEAR MOT
  // keeps 1-10, so 20 is a false positive and there is no switch (plain per-frame optimal
  // matching would take 20 and count one).
  const auto truth = file({{person(0, 1)}, {person(0, 1)}});
  const auto pred = file({{track(0.4, 10)}, {track(0.4, 10), track(0.05, 20)}});
  const TrackingScores s = scores(truth, pred);
  EXPECT_EQ(s.id_switches, 0);
  EXPECT_EQ(s.fp, 1);
  EXPECT_DOUBLE_EQ(s.mota, 0.5);
  EXPECT_DOUBLE_EQ(s.motp, 0.4);
}

TEST(TrackingScores, ASwitchIsAgainstTheLastMatchEvenAcrossAGap) {
  // Person 1: track 10, absent, then track 20 (a switch). Person 2: track 30, unmatched, 30 again
  // (no switch: same track as its last match).
  const auto truth = file({{person(0, 1), person(3, 2)}, {person(3, 2)}, {person(0, 1), person(3, 2)}});
  const auto pred = file({{track(0, 10), track(3, 30)}, {}, {track(0, 20), track(3, 30)}});
  const TrackingScores s = scores(truth, pred);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_EQ(s.fn, 1);
  EXPECT_DOUBLE_EQ(s.mota, 1.0 - (1.0 + 0 + 1) / 5);
}

TEST(TrackingScores, Idf1MapsIdsOptimallyNotGreedily) {
  // Persons 1 (x = -2), 2 (x = +2) in 7 frames; track 10 on 1 in f0-2, track 20 on 1 in f3-4,
  // track 10 on 2 in f5-6. Overlaps (1,10) 3, (1,20) 2, (2,10) 2. Greedy takes (1,10) = 3 and
  // then nothing; the optimum (1,20) + (2,10) = 4. IDF1 = 2·4 / (14 + 7) = 8/21.
  // MOTA: 7 matches of 14, 1 switch (person 1, 10 -> 20): 1 - (7 + 0 + 1) / 14 = 6/14.
  std::vector<std::vector<Detection>> t(7), p(7);
  for (int f = 0; f < 7; ++f) {
    t[f] = {person(-2, 1), person(2, 2)};
    p[f] = {f < 3 ? track(-2, 10) : f < 5 ? track(-2, 20) : track(2, 10)};
  }
  const TrackingScores s = scores(file(t), file(p));
  EXPECT_EQ(s.idtp, 4);
  EXPECT_NEAR(s.idf1, 8.0 / 21.0, 1e-12);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_NEAR(s.mota, 6.0 / 14.0, 1e-12);
}

TEST(TrackingScores, DontCarePersonsAreLeftOut) {
  EvalOptions o;
  o.min_visible = 0.5;
  Detection hidden = person(0, 1);
  hidden.visible = 0.1;
  Detection seen = person(3, 2);
  seen.visible = 1.0;
  const TrackingScores s = scores(file({{hidden, seen}}), file({{track(0, 10), track(3, 20)}}), o);
  EXPECT_EQ(s.gt, 1);
  EXPECT_EQ(s.hypotheses, 1);
  EXPECT_EQ(s.fp, 0);
  EXPECT_DOUBLE_EQ(s.mota, 1.0);
  EXPECT_DOUBLE_EQ(s.idf1, 1.0);
}

TEST(TrackingScores, PredictionsWithoutTrackIdsAreLeftOut) {
  Detection untracked = track(3, 0);
  untracked.track_id.reset();
  const TrackingScores s = scores(file({{person(0, 1)}}), file({{track(0, 10), untracked}}));
  EXPECT_EQ(s.hypotheses, 1);
  EXPECT_EQ(s.fp, 0);
}

TEST(TrackingScores, SkippedWithAReason) {
  Detection plain = track(0, 0);
  plain.track_id.reset();
  Evaluation e = evaluate(file({{person(0, 1)}}), file({{plain}}), {}, {"T.json", "P.json"});
  EXPECT_FALSE(e.tracking.scores);
  EXPECT_NE(e.tracking.skipped_because.find("track_id"), std::string::npos);
  Detection anonymous = person(0, 1);
  anonymous.id.reset();
  e = evaluate(file({{anonymous}}), file({{track(0, 10)}}), {}, {"T.json", "P.json"});
  EXPECT_FALSE(e.tracking.scores);
  EXPECT_NE(e.tracking.skipped_because.find("T.json: frame 0"), std::string::npos) << e.tracking.skipped_because;
  EXPECT_EQ(e.tp, 1);  // the detection scores are still given
}

TEST(TrackingScores, RejectsATrackIdTwiceInOneFrame) {
  try {
    evaluate(file({{person(0, 1)}}), file({{track(0, 10), track(3, 10)}}), {}, {"T.json", "P.json"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("P.json: frame 0: track_id 10 appears twice"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vkp
