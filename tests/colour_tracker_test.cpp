// Seed 003's colour tracking: hue histograms of a person's region, the unique assignment that
// settles clashes by the least difference, and tracks that follow colours, not positions.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "host/tracking/colour_tracker.h"
#include "host/tracking/hue_histogram.h"
#include "host/tracking/kalman_tracker.h"

namespace vkp::tracking {
namespace {

// A 40 x 40 frame at 2 m depth whose left half is red and right half blue; the right half's
// depth is 3 m.
DepthFrame two_colours() {
  DepthFrame f;
  f.width = f.height = 40;
  f.depth_m.assign(1600, 2.0f);
  f.rgb.assign(1600 * 3, 0);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      uint8_t* p = &f.rgb[3 * (y * 40 + x)];
      if (x < 20) {
        p[0] = 200;
      } else {
        p[2] = 200;
        f.depth_m[y * 40 + x] = 3.0f;
      }
    }
  return f;
}

TEST(HueHistogram, CountsTheColoursOfTheRegionAtThePersonsDepth) {
  const DepthFrame f = two_colours();
  const auto near = hue_histogram(f, {0, 0, 40, 40}, 2.0);  // only the red half is at 2 m
  ASSERT_EQ(near.size(), 32u);
  EXPECT_FLOAT_EQ(near[0], 1.0f) << "red: hue 0";
  const auto far = hue_histogram(f, {0, 0, 40, 40}, 3.0);
  EXPECT_FLOAT_EQ(far[static_cast<size_t>(32 * 2 / 3)], 1.0f) << "blue: hue 2/3";
  EXPECT_DOUBLE_EQ(hue_difference(near, far), 2.0);
  EXPECT_DOUBLE_EQ(hue_difference(near, near), 0.0);
  DepthFrame grey = f;
  grey.rgb.clear();
  EXPECT_TRUE(hue_histogram(grey, {0, 0, 40, 40}, 2.0).empty()) << "no colour, no histogram";
  EXPECT_TRUE(hue_histogram(f, {0, 0, 3, 3}, 2.0).empty()) << "too few pixels";
}

TEST(UniqueAssignment, AClashIsWonByTheLeastDifferenceAndTheLoserChoosesAgain) {
  // Two tracks (rows), three detections (columns). Detections 0 and 1 both like track 0 best;
  // 1 differs less, keeps it, and 0 falls back to track 1; detection 2 exceeds the limit.
  const std::vector<std::vector<double>> d = {{0.3, 0.1, 1.5}, {0.5, 0.6, 1.6}};
  EXPECT_EQ(unique_assignment(d, 3, 1.0), (std::vector<int>{1, 0, -1}));
  EXPECT_EQ(unique_assignment({}, 2, 1.0), (std::vector<int>{-1, -1}));
}

std::vector<float> colour(int bin) {
  std::vector<float> h(32, 0.0f);
  h[static_cast<size_t>(bin)] = 1.0f;
  return h;
}

Measurement coloured(double x, int bin, int index) {
  return {Eigen::Vector2d(x, 2), Eigen::Matrix2d::Identity() * 0.01, 1, index, colour(bin)};
}

TEST(ColourTracker, FollowsColoursWhenPeopleSwapPlaces) {
  ColourTracker tracker;
  const auto first = tracker.step(0, {coloured(0, 0, 0), coloured(1, 20, 1)});
  ASSERT_EQ(first.size(), 2u);
  // The red person is now where the blue one was, and the other way round.
  const auto second = tracker.step(0.1, {coloured(1, 0, 0), coloured(0, 20, 1)});
  ASSERT_EQ(second.size(), 2u);
  for (const TrackReport& a : first)
    for (const TrackReport& b : second)
      if (a.measurement == b.measurement) {
        EXPECT_EQ(a.id, b.id) << "the same colour keeps its id";
      }
}

TEST(KalmanTracker, TheAppearanceTermKeepsIdsThroughAnAmbiguousCrossing) {
  // Two people meet at the same point and leave it, each turning back the way it came: motion
  // alone continues each track straight on (a swap); colour settles it.
  const auto ids_by_colour = [](double weight) {
    TrackerOptions o;
    o.appearance_weight = weight;
    KalmanTracker tracker(o);
    std::map<int, std::set<int>> ids;
    for (int k = 0; k <= 20; ++k) {
      const double t = 0.1 * k, x = k <= 10 ? -1 + 0.1 * k : 1 - 0.1 * k;
      for (const TrackReport& r : tracker.step(t, {coloured(x, 0, 0), coloured(-x, 20, 1)}))
        ids[r.measurement].insert(r.id);
    }
    return ids;
  };
  const auto with_colour = ids_by_colour(10);
  EXPECT_EQ(with_colour.at(0).size(), 1u);
  EXPECT_EQ(with_colour.at(1).size(), 1u);
  const auto without = ids_by_colour(0);
  EXPECT_GT(without.at(0).size() + without.at(1).size(), 2u) << "without colour the tracks swap";
}

}  // namespace
}  // namespace vkp::tracking
