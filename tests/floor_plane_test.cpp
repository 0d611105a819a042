// The floor found automatically: on the real Kinect frame against PCL's plane, on that frame seen
// through turned cameras, at other resolutions, noisier and cropped; on ray-cast rooms across
// camera heights and tilts, with tables, boxes, walls and a ceiling that must not win; the
// tracker's reuse; and `vkpeople ground`.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/floor/floor_plane_estimator.h"
#include "engine/floor/floor_tracker.h"
#include <vkpeople/io.hpp>
#include "tests/floor_test_frames.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

using test::FloorFrame;

const Intrinsics kKinect{525, 525, 319.5, 239.5, 640, 480};

// PCL's plane for five_people.pcd (its unit test; PCL's sign), turned to ours: normal up, d = height.
FloorPlane pcl_floor() {
  FloorPlane g;
  g.coeffs << 0.0103586, -0.997011, -0.0765573, 1.26614;
  return g;
}

struct PlaneError {
  double angle_deg = 0;  // between the normals
  double height_m = 0;   // |camera height difference|: the planes' distance at the camera's foot
  double gap_m = 0;      // rms distance between the planes over the floor the frame shows
};

DepthSamples frame_samples(const DepthFrame& f) {
  return sample_depth_grid(f, frame_camera(f), grid_step_for(f.width, f.height, FloorPlaneOptions{}.target_samples));
}

// The camera height is the plane extrapolated back to the camera's foot, metres from the nearest
// floor in view; where people stand is the floor in view, so both are reported.
PlaneError plane_error(const FloorPlane& est, const FloorPlane& truth, const DepthFrame& frame) {
  const double c = std::clamp(est.normal().normalized().dot(truth.normal().normalized()), -1.0, 1.0);
  PlaneError e{std::acos(c) * 180 / M_PI, std::abs(est.camera_height() - truth.camera_height()), 0};
  const DepthSamples s = frame_samples(frame);
  const std::vector<uint32_t> floor = PlaneBand(s, InlierBand{}).supporters(truth.coeffs);
  double sq = 0;
  for (uint32_t i : floor) {
    const Eigen::Vector3d p(s.x[i], s.y[i], s.z[i]);
    sq += std::pow(est.height_of(p) - truth.height_of(p), 2);
  }
  e.gap_m = floor.empty() ? 0.0 : std::sqrt(sq / floor.size());
  return e;
}

struct Limits {
  double deg, height_m, gap_m;
};

double median_ms(const std::function<void()>& f, int runs = 7) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + runs / 2, ms.end());
  return ms[runs / 2];
}

// Estimates the floor of f, prints the errors (docs/methods/floor_plane.md quotes these lines)
// and checks them.
void expect_floor(const FloorFrame& f, const Limits& limits) {
  SCOPED_TRACE(f.name);
  std::optional<FloorPlaneEstimate> e;
  const double ms = median_ms([&] { e = estimate_floor_plane(f.frame); });
  ASSERT_TRUE(e.has_value()) << "no floor found";
  const PlaneError err = plane_error(e->plane, f.truth, f.frame);
  std::printf("[ floor    ] %-40s %dx%d: angle %.2f deg, height %.1f cm, gap %.1f cm (found %.3f m, tilt %.1f; "
              "truth %.3f m, tilt %.1f), %zu/%zu on it, %.2f ms\n",
              f.name.c_str(), f.frame.width, f.frame.height, err.angle_deg, 100 * err.height_m, 100 * err.gap_m,
              e->plane.camera_height(), e->plane.tilt_deg(), f.truth.camera_height(), f.truth.tilt_deg(), e->inliers,
              e->samples, ms);
  EXPECT_LT(err.angle_deg, limits.deg);
  EXPECT_LT(err.height_m, limits.height_m);
  EXPECT_LT(err.gap_m, limits.gap_m);
  EXPECT_NEAR(e->plane.normal().norm(), 1, 1e-9);
}

// five_people.pcd's points and frame, or nullopt (the test skips) without the shared data.
struct FivePeople {
  test::Points points;
  DepthFrame frame;
};

const FivePeople& five_people(const std::string& path) {
  static const FivePeople data = [&] {
    const OrganizedCloud cloud = read_pcd(path);
    FivePeople d{test::cloud_points(cloud), depth_from_cloud(cloud)};
    d.frame.camera = kKinect;  // the cloud's own (vkpeople recovers exactly these from it)
    return d;
  }();
  return data;
}

FloorFrame turned_five_people(const FivePeople& d, double tilt, double roll, const Intrinsics& k,
                              uint64_t noise_seed = 0) {
  const Eigen::Matrix3d r = test::camera_turn(tilt, roll);
  const test::Points pts = noise_seed ? test::with_depth_noise(d.points, noise_seed) : d.points;
  char name[96];
  std::snprintf(name, sizeof name, "five_people tilt %+.0f roll %+.0f%s", tilt, roll, noise_seed ? " +noise" : "");
  return {name, test::render(test::rotated(pts, r), k, name), test::turned(pcl_floor(), r)};
}

// PCL's plane for five_people.pcd, the reference: within 2 deg and 3 cm of it.
constexpr Limits kPcl{2.0, 0.03, 0.03};
// The same reference carried into re-rendered, noisier and cropped frames. PCL's plane lies 1 cm
// above the floor points nearest the camera and 1-2 cm below the farthest (it is tilted 0.4 deg
// from them), so at the camera's foot, 2.4 m short of the nearest floor in view, it sits 2.4 cm
// below the plane that fits the points best; frames that keep only part of that floor move the
// extrapolated height by up to 2 cm more. Over the floor in view both planes still agree to 3 cm.
constexpr Limits kPclDerived{2.0, 0.05, 0.03};

TEST(FloorPlane, FivePeopleMatchesPcl) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const FivePeople& d = five_people(path.string());
  expect_floor({"five_people.pcd", d.frame, pcl_floor()}, kPcl);
}

TEST(FloorPlane, FivePeopleThroughTurnedCameras) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const FivePeople& d = five_people(path.string());
  const std::array<std::pair<double, double>, 10> turns = {
      {{5, 0}, {-5, 0}, {10, 0}, {-10, 0}, {0, 5}, {0, -5}, {8, 5}, {-7, -5}, {10, -5}, {-10, 5}}};
  for (const auto& [tilt, roll] : turns) expect_floor(turned_five_people(d, tilt, roll, kKinect), kPclDerived);
}

TEST(FloorPlane, FivePeopleAtOtherResolutions) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const FivePeople& d = five_people(path.string());
  for (const auto& [w, h] : {std::pair{320, 240}, std::pair{176, 144}}) {
    expect_floor(turned_five_people(d, 0, 0, test::scaled(kKinect, w, h)), kPclDerived);
    expect_floor(turned_five_people(d, 7, -4, test::scaled(kKinect, w, h)), kPclDerived);
  }
}

TEST(FloorPlane, FivePeopleWithMoreDepthNoise) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const FivePeople& d = five_people(path.string());
  expect_floor(turned_five_people(d, 0, 0, kKinect, 11), kPclDerived);
  expect_floor(turned_five_people(d, 0, 0, kKinect, 12), kPclDerived);
  expect_floor(turned_five_people(d, -6, 3, kKinect, 13), kPclDerived);
  expect_floor(turned_five_people(d, 9, 0, test::scaled(kKinect, 320, 240), 14), kPclDerived);
}

TEST(FloorPlane, FivePeopleCropped) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const FivePeople& d = five_people(path.string());
  expect_floor({"five_people left half", test::crop(d.frame, 0, 0, 320, 480), pcl_floor()}, kPclDerived);
  expect_floor({"five_people right half", test::crop(d.frame, 320, 0, 320, 480), pcl_floor()}, kPclDerived);
  expect_floor({"five_people bottom 60%", test::crop(d.frame, 0, 192, 640, 288), pcl_floor()}, kPclDerived);
  const FloorFrame turned = turned_five_people(d, -8, 0, kKinect);
  expect_floor({turned.name + " bottom 60%", test::crop(turned.frame, 0, 192, 640, 288), turned.truth}, kPclDerived);
}

// A ray-cast room's plane is exact, so only sensor noise and sampling limit the fit.
constexpr Limits kRoom{1.0, 0.02, 0.01};

TEST(FloorPlane, RoomsAcrossHeightsAndTilts) {
  for (double height : {0.8, 1.2, 1.8, 2.5, 3.0})
    for (double tilt : {0.0, 15.0, 30.0, 45.0}) {
      if (tilt == 0 && height > 2) continue;  // sees no floor nearer than 5.5 m (NoFloorInViewGivesNone)
      test::Room room;
      room.camera_height = height;
      room.tilt_deg = tilt;
      room.noise_seed = static_cast<uint64_t>(100 * height + tilt);
      char name[64];
      std::snprintf(name, sizeof name, "room h %.1f tilt %.0f", height, tilt);
      expect_floor(test::render_room(room, kKinect, name), kRoom);
    }
}

TEST(FloorPlane, RoomsRolledAndSmall) {
  for (const auto& [tilt, roll] : {std::pair{20.0, 5.0}, std::pair{35.0, -5.0}, std::pair{5.0, 8.0}}) {
    test::Room room;
    room.camera_height = 2.0;
    room.tilt_deg = tilt;
    room.roll_deg = roll;
    for (const auto& k : {kKinect, test::scaled(kKinect, 176, 144)}) {
      char name[64];
      std::snprintf(name, sizeof name, "room h 2.0 tilt %.0f roll %+.0f", tilt, roll);
      expect_floor(test::render_room(room, k, name), kRoom);
    }
  }
}

// Samples on a world plane z = height of the room (camera frame), to show which surface dominates.
std::size_t samples_on(const FloorFrame& f, double height) {
  const DepthSamples s = frame_samples(f.frame);
  FloorPlane level = f.truth;
  level.coeffs[3] -= height;
  return PlaneBand(s, InlierBand{}).count(level.coeffs);
}

TEST(FloorPlane, TableTopBiggerThanTheVisibleFloorLoses) {
  test::Room room;
  room.camera_height = 1.3;
  room.tilt_deg = 40;
  room.boxes = {{{-1.0, 0.4, 0.72}, {1.0, 2.2, 0.75}}};  // a 2 x 1.8 m table right in front
  const FloorFrame f = test::render_room(room, kKinect, "room under a big table");
  const std::size_t table = samples_on(f, 0.75), floor = samples_on(f, 0);
  ASSERT_GT(table, floor) << "the table must dominate, or this test proves nothing";
  std::printf("[ floor    ] big table: %zu samples on the table top, %zu on the floor\n", table, floor);
  expect_floor(f, kRoom);
}

TEST(FloorPlane, CeilingAndWallsAreNotTheFloor) {
  test::Room room;
  room.camera_height = 1.0;
  room.tilt_deg = -5;  // looking up a little: much ceiling, some floor
  room.ceiling_z = 2.4;
  const FloorFrame f = test::render_room(room, kKinect, "room with ceiling, tilt -5");
  ASSERT_GT(samples_on(f, 2.4), samples_on(f, 0));
  expect_floor(f, kRoom);
}

TEST(FloorPlane, NoFloorInViewGivesNone) {
  test::Room wall;
  wall.back_wall_y = 1.0;  // a wall filling the view, floor and side wall out of it
  const FloorFrame f = test::render_room(wall, kKinect, "wall only");
  EXPECT_FALSE(estimate_floor_plane(f.frame).has_value());

  test::Room ceiling;
  ceiling.camera_height = 1.0;
  ceiling.tilt_deg = -60;  // looking up at the ceiling only
  ceiling.ceiling_z = 2.4;
  EXPECT_FALSE(estimate_floor_plane(test::render_room(ceiling, kKinect, "ceiling only").frame).has_value());

  test::Room level;
  level.camera_height = 3.0;  // level: the nearest floor in view is 3 * 525 / 240 = 6.6 m away, behind the wall
  EXPECT_FALSE(estimate_floor_plane(test::render_room(level, kKinect, "level 3 m up").frame).has_value());

  DepthFrame empty = f.frame;
  std::fill(empty.depth_m.begin(), empty.depth_m.end(), 0.0f);
  EXPECT_FALSE(estimate_floor_plane(empty).has_value());
}

TEST(FloorPlane, FrameWithoutCameraIsAnErrorNamingIt) {
  DepthFrame f;
  f.width = 4;
  f.height = 4;
  f.depth_m.assign(16, 1.0f);
  f.source = "nocam.pcd";
  try {
    estimate_floor_plane(f);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nocam.pcd"), std::string::npos) << e.what();
  }
}

TEST(FloorPlane, SameFrameSamePlane) {
  test::Room room;
  const FloorFrame f = test::render_room(room, kKinect, "room");
  const auto a = estimate_floor_plane(f.frame), b = estimate_floor_plane(f.frame);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->plane.coeffs, b->plane.coeffs);
  EXPECT_EQ(a->inliers, b->inliers);
}

TEST(FloorTracker, KeepsThePlaneUntilTheCameraMoves) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const FivePeople& d = five_people(path.string());
  FloorTracker tracker;
  const auto found = tracker.update(d.frame);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->origin, FloorOrigin::Estimated);
  const FloorPlane first = tracker.current()->plane;

  // The same view with fresh sensor noise: the plane holds and is kept as it was.
  const auto again = tracker.update(turned_five_people(d, 0, 0, kKinect, 21).frame);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->origin, FloorOrigin::Reused);
  EXPECT_EQ(again->plane.coeffs, first.coeffs);

  // The camera tilts by 3 deg: the old plane misses the floor, a new one is found.
  const FloorFrame moved = turned_five_people(d, 3, 0, kKinect, 22);
  const auto after = tracker.update(moved.frame);
  ASSERT_TRUE(after);
  EXPECT_EQ(after->origin, FloorOrigin::Estimated);
  const PlaneError err = plane_error(after->plane, moved.truth, moved.frame);
  EXPECT_LT(err.angle_deg, kPclDerived.deg);
  EXPECT_LT(err.height_m, kPclDerived.height_m);
  EXPECT_LT(err.gap_m, kPclDerived.gap_m);
  EXPECT_EQ(tracker.update(turned_five_people(d, 3, 0, kKinect, 23).frame)->origin, FloorOrigin::Reused);

  // A frame with no reading at all keeps the last plane instead of ending the stream.
  DepthFrame blank = moved.frame;
  std::fill(blank.depth_m.begin(), blank.depth_m.end(), 0.0f);
  const auto kept = tracker.update(blank);
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->origin, FloorOrigin::Kept);
  EXPECT_EQ(kept->plane.coeffs, after->plane.coeffs);
  tracker.reset();
  EXPECT_FALSE(tracker.update(blank)) << "nothing known after reset";
}

TEST(FloorTracker, ReestimatesWhenTheCameraRisesOrTilts) {
  test::Room room;
  room.camera_height = 1.5;
  room.tilt_deg = 20;
  FloorTracker tracker;
  ASSERT_TRUE(tracker.update(test::render_room(room, kKinect, "start").frame));
  room.noise_seed = 2;
  const auto same = tracker.update(test::render_room(room, kKinect, "same").frame);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->origin, FloorOrigin::Reused);
  room.camera_height = 1.6;  // 10 cm up
  const FloorFrame up = test::render_room(room, kKinect, "up");
  const auto risen = tracker.update(up.frame);
  ASSERT_TRUE(risen);
  EXPECT_EQ(risen->origin, FloorOrigin::Estimated);
  EXPECT_NEAR(tracker.current()->plane.camera_height(), 1.6, kRoom.height_m);
  room.tilt_deg = 22;
  const FloorFrame tilted = test::render_room(room, kKinect, "tilted");
  const auto turned = tracker.update(tilted.frame);
  ASSERT_TRUE(turned);
  EXPECT_EQ(turned->origin, FloorOrigin::Estimated);
  EXPECT_LT(plane_error(tracker.current()->plane, tilted.truth, tilted.frame).angle_deg, kRoom.deg);

  // Timing of the two paths on this frame (quoted in docs/methods/floor_plane.md).
  FloorTracker timed;
  timed.update(tilted.frame);
  const double keep_ms = median_ms([&] { timed.update(tilted.frame); });
  const double estimate_ms = median_ms([&] { estimate_floor_plane(tilted.frame); });
  std::printf("[ floor    ] tracker 640x480: check and keep %.2f ms, estimate %.2f ms\n", keep_ms, estimate_ms);
}

}  // namespace
}  // namespace vkp
