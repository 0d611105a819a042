// The Kalman tracker's life cycle on hand-made sequences: birth after n hits within T seconds,
// death after T seconds unseen, longer life when occluded, crossings without an id switch,
// dropped frames, weak detections in the second pass, out-of-order time, and the empty cases.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <map>
#include <set>

#include "engine/core/error.h"
#include "host/tracking/greedy_tracker.h"
#include "host/tracking/kalman_tracker.h"
#include "host/tracking/people_tracker.h"

#include <vkpeople/io.hpp>

namespace vkp::tracking {
namespace {

Measurement at(double x, double y, double score = 1, int index = 0) {
  return {Eigen::Vector2d(x, y), Eigen::Matrix2d::Identity() * 0.01, score, index};
}

// Ids reported at each step, for a person walking at 1 m/s along x from the origin, seen at
// 10 Hz in the steps that `seen` returns true for.
std::vector<std::vector<int>> walk(KalmanTracker& tracker, int steps, const std::function<bool(int)>& seen,
                                   const OcclusionTest& occluded = {}) {
  std::vector<std::vector<int>> ids;
  for (int k = 0; k < steps; ++k) {
    std::vector<Measurement> z;
    if (seen(k)) z.push_back(at(0.1 * k, 2));
    std::vector<int> step_ids;
    for (const TrackReport& r : tracker.step(0.1 * k, z, occluded)) step_ids.push_back(r.id);
    ids.push_back(step_ids);
  }
  return ids;
}

TEST(KalmanTracker, ConfirmsATrackAfterBirthHitsAndNotBefore) {
  KalmanTracker tracker;  // 3 hits within 1 s
  const auto ids = walk(tracker, 5, [](int) { return true; });
  EXPECT_TRUE(ids[0].empty());
  EXPECT_TRUE(ids[1].empty());
  ASSERT_EQ(ids[2].size(), 1u);
  EXPECT_EQ(ids[2][0], 1);
  EXPECT_EQ(ids[4], ids[2]);
}

TEST(KalmanTracker, HitsSpreadOverMoreThanTheBirthWindowStartNoTrack) {
  KalmanTracker tracker;
  // Seen every 0.6 s: the third hit comes 1.2 s after the first.
  const auto ids = walk(tracker, 13, [](int k) { return k % 6 == 0; });
  for (const auto& s : ids) EXPECT_TRUE(s.empty());
  EXPECT_EQ(tracker.alive(), 0u);
}

TEST(KalmanTracker, BridgesADroppedFrameAndDiesAfterMaxUnseen) {
  TrackerOptions o;
  o.max_unseen_s = 0.5;
  KalmanTracker tracker(o);
  // Seen in steps 0-9, missed at 10, seen at 11-14, then never again.
  const auto ids = walk(tracker, 30, [](int k) { return k < 15 && k != 10; });
  EXPECT_EQ(ids[9], std::vector<int>{1});
  EXPECT_EQ(ids[10], std::vector<int>{1}) << "a missed frame is bridged by the prediction";
  EXPECT_EQ(ids[11], std::vector<int>{1}) << "and the same track takes the person back";
  EXPECT_EQ(tracker.alive(), 0u) << "unseen for 1.5 s, more than max_unseen_s";
  EXPECT_TRUE(ids[29].empty());
}

TEST(KalmanTracker, AnOccludedTrackOutlivesOneInPlainView) {
  TrackerOptions o;
  o.max_unseen_s = 0.5;
  o.max_occluded_s = 2.0;
  const auto seen = [](int k) { return k < 10 || k >= 22; };  // hidden for 1.2 s
  KalmanTracker plain(o), hidden(o);
  const auto in_view = walk(plain, 25, seen);
  const auto behind = walk(hidden, 25, seen, [](const Eigen::Vector2d&) { return true; });
  EXPECT_NE(in_view[24], std::vector<int>{1}) << "in plain view, the track died and a new one began";
  EXPECT_EQ(behind[24], std::vector<int>{1}) << "occluded, the track lived through the gap and took the person back";
}

TEST(KalmanTracker, TwoPeopleCrossingKeepTheirIds) {
  KalmanTracker tracker;
  std::map<int, std::set<int>> person_to_ids;
  // Person 0 walks +x, person 1 walks -x on lines 0.3 m apart; they pass at t = 1.5 s.
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k;
    std::vector<Measurement> z = {at(-1.5 + t, 2.0, 1, 0), at(1.5 - t, 2.3, 1, 1)};
    for (const TrackReport& r : tracker.step(t, z))
      if (r.measurement >= 0) person_to_ids[r.measurement].insert(r.id);
  }
  ASSERT_EQ(person_to_ids.size(), 2u);
  EXPECT_EQ(person_to_ids[0].size(), 1u);
  EXPECT_EQ(person_to_ids[1].size(), 1u);
  EXPECT_NE(*person_to_ids[0].begin(), *person_to_ids[1].begin());
}

TEST(KalmanTracker, TheGreedyBaselineSwapsIdsWhereTheKalmanTrackerDoesNot) {
  // Two people pass 0.2 m apart at 1.5 m/s seen at 5 Hz: the nearest detection in the frame
  // where they are closest is the other person's.
  KalmanTracker kalman;
  GreedyTracker greedy;
  std::map<int, std::set<int>> kalman_ids, greedy_ids;
  for (int k = 0; k < 15; ++k) {
    const double t = 0.2 * k;
    std::vector<Measurement> z = {at(-2.25 + 1.5 * t, 2.0, 1, 0), at(2.25 - 1.5 * t, 2.2, 1, 1)};
    for (const TrackReport& r : kalman.step(t, z)) kalman_ids[r.measurement].insert(r.id);
    for (const TrackReport& r : greedy.step(t, z)) greedy_ids[r.measurement].insert(r.id);
  }
  EXPECT_EQ(kalman_ids[0].size(), 1u);
  EXPECT_EQ(kalman_ids[1].size(), 1u);
  EXPECT_GT(greedy_ids[0].size() + greedy_ids[1].size(), 2u);
}

TEST(KalmanTracker, WeakDetectionsKeepATrackButNeverStartOne) {
  TrackerOptions o;
  o.high_score = 10;
  o.low_score = 2;
  o.max_unseen_s = 0.25;
  KalmanTracker tracker(o);
  for (int k = 0; k < 5; ++k) tracker.step(0.1 * k, {at(0.1 * k, 2, 20)});
  ASSERT_EQ(tracker.alive(), 1u);
  for (int k = 5; k < 15; ++k) {
    const auto r = tracker.step(0.1 * k, {at(0.1 * k, 2, 5)});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].measurement, 0) << "the weak detection was taken at step " << k;
  }
  KalmanTracker fresh(o);
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(fresh.step(0.1 * k, {at(0.1 * k, 2, 5)}).empty());
  EXPECT_EQ(fresh.alive(), 0u);
}

TEST(KalmanTracker, TheVelocityIsTheWalk) {
  KalmanTracker tracker;
  std::vector<TrackReport> last;
  for (int k = 0; k < 30; ++k) last = tracker.step(0.1 * k, {at(0.1 * k, 2)});
  ASSERT_EQ(last.size(), 1u);
  EXPECT_NEAR(last[0].velocity.x(), 1.0, 0.05);
  EXPECT_NEAR(last[0].velocity.y(), 0.0, 0.05);
}

TEST(KalmanTracker, TimeGoingBackwardsIsAnErrorThatKeepsTheTracks) {
  KalmanTracker tracker;
  for (int k = 0; k < 5; ++k) tracker.step(0.1 * k, {at(0.1 * k, 2)});
  EXPECT_THROW(tracker.step(0.2, {at(0.2, 2)}), Error);
  EXPECT_EQ(tracker.alive(), 1u);
  EXPECT_EQ(tracker.step(0.5, {at(0.5, 2)}).size(), 1u);
}

TEST(KalmanTracker, OneFrameAndNoDetections) {
  KalmanTracker one;
  EXPECT_TRUE(one.step(0, {at(0, 2)}).empty()) << "one hit does not confirm a track";
  KalmanTracker none;
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(none.step(0.1 * k, {}).empty());
  TrackerOptions o;
  o.birth_hits = 1;
  KalmanTracker at_once(o);
  EXPECT_EQ(at_once.step(0, {at(0, 2)}).size(), 1u) << "birth_hits 1 confirms at the first hit";
}

}  // namespace
}  // namespace vkp::tracking

namespace vkp::tracking {
namespace {

// A detections file whose frames are stored out of time order is tracked in time order: the
// same tracks as the ordered file.
TEST(TrackDetections, FramesOutOfOrderAreTrackedInTimeOrder) {
  DetectionsFile ordered;
  ordered.ground_plane = FloorPlane{{0, -1, 0, 1}};
  for (int k = 0; k < 12; ++k) {
    FrameDetections f;
    f.frame = k;
    f.time_s = 0.1 * k;
    Detection d;
    d.center = {-1 + 0.1 * k, 0.15, 3};  // 0.85 m above a floor 1 m below the camera
    d.score = 1;
    f.detections = {d};
    ordered.frames.push_back(f);
  }
  DetectionsFile shuffled = ordered;
  std::swap(shuffled.frames[3], shuffled.frames[7]);
  std::swap(shuffled.frames[0], shuffled.frames[11]);
  const DetectionsFile a = track_detections(ordered, {}, "ordered");
  const DetectionsFile b = track_detections(shuffled, {}, "shuffled");
  EXPECT_EQ(detections_to_json(a), detections_to_json(b));
  ASSERT_EQ(b.frames.size(), 12u);
  EXPECT_EQ(b.frames[5].frame, 5);
  EXPECT_EQ(b.frames[5].detections.at(0).track_id, 1);
}

// Options that are not numbers, or out of their range, are refused naming the field, NaN too
// (a comparison alone would let it through).
TEST(TrackerOptionsCheck, EveryBadValueIsRefusedNamingItsField) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::function<void(TrackingOptions&)>, std::string>> cases = {
      {[&](TrackingOptions& o) { o.kalman.gate = nan; }, "TrackerOptions::gate"},
      {[&](TrackingOptions& o) { o.kalman.accel_sigma = 0; }, "TrackerOptions::accel_sigma"},
      {[&](TrackingOptions& o) { o.kalman.coast_report_s = nan; }, "TrackerOptions::coast_report_s"},
      {[&](TrackingOptions& o) { o.kalman.appearance_weight = -1; }, "TrackerOptions::appearance_weight"},
      {[&](TrackingOptions& o) { o.kalman.max_unseen_s = inf; }, "TrackerOptions::max_unseen_s"},
      {[&](TrackingOptions& o) { o.kalman.high_score = inf; }, "TrackerOptions::high_score"},
      {[&](TrackingOptions& o) { o.kalman.birth_window_s = nan; }, "TrackerOptions::birth_window_s"},
      {[&](TrackingOptions& o) { o.noise.base_m = nan; }, "MeasurementNoise::base_m"},
      {[&](TrackingOptions& o) { o.noise.per_range2 = -1; }, "MeasurementNoise::per_range2"},
      {[&](TrackingOptions& o) { o.fps = nan; }, "TrackingOptions::fps"},
  };
  for (const auto& [harm, field] : cases) {
    TrackingOptions o;
    harm(o);
    try {
      PeopleTracker tracker(o);
      ADD_FAILURE() << field << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(TrackDetections, AFrameWithoutTimeNeedsTheFrameRate) {
  DetectionsFile f;
  f.ground_plane = FloorPlane{};
  f.frames.push_back({});
  EXPECT_THROW(track_detections(f, {}, "file"), Error);
  TrackingOptions o;
  o.fps = 10;
  EXPECT_EQ(track_detections(f, o, "file").frames.at(0).time_s, 0.0);
}

}  // namespace
}  // namespace vkp::tracking

namespace vkp::tracking {
namespace {

// A thermal camera's bearings keep a track alive with no detection and pull it sideways; a
// bearing alone never starts a track.
TEST(KalmanTracker, BearingsKeepATrackAliveAndPullItSideways) {
  TrackerOptions o;
  o.max_unseen_s = 0.3;
  KalmanTracker tracker(o);
  const Eigen::Vector2d sensor(0, 0);
  for (int k = 0; k < 5; ++k) tracker.step(0.1 * k, {at(0, 3)});  // standing at (0, 3)
  ASSERT_EQ(tracker.alive(), 1u);
  // It steps to x = 0.5 and only bearings see it: atan2(3, 0.5).
  std::vector<TrackReport> r;
  for (int k = 5; k < 25; ++k) r = tracker.step(0.1 * k, {}, {}, {{sensor, std::atan2(3.0, 0.5), 0.01, 7}});
  ASSERT_EQ(r.size(), 1u) << "alive after 2 s of bearings, though max_unseen_s is 0.3 s";
  EXPECT_EQ(r[0].bearing, 7);
  EXPECT_EQ(r[0].measurement, -1);
  EXPECT_NEAR(std::atan2(r[0].position.y(), r[0].position.x()), std::atan2(3.0, 0.5), 0.02);
  KalmanTracker fresh;
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(fresh.step(0.1 * k, {}, {}, {{sensor, 1.0, 0.01, 0}}).empty());
}

}  // namespace
}  // namespace vkp::tracking
