// Time and camera poses in simulated datasets: every frame's time is the time the people move
// at, a camera that drives round the room writes its pose per frame, and two cameras of one room
// agree about where everyone is.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include <vkpeople/io.hpp>
#include "sim/body_model.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "sim/simulator.h"
#include "test_support.h"

namespace vkp::sim {
namespace {

namespace fs = std::filesystem;

fs::path write(const Scenario& s, const std::string& name) {
  const fs::path dir = test::temp_dir("sim-" + name) / "data";
  write_dataset(s, dir.string(), WriteOptions{});
  return dir;
}

// Where the simulator puts person `id`'s body centre (its extent's middle) at time t, world frame:
// the plan evaluated afresh, independent of the frame that was rendered.
Eigen::Vector3d body_centre(const Scenario& s, int id, double t) {
  for (const PersonPlan& plan : s.people) {
    if (plan.id != id) continue;
    const auto state = person_at(s, plan, t);
    if (!state) break;
    Scene scratch;
    const Aabb e = add_body(scratch, plan.body, *state, 0).extent;
    return (e.lo + e.hi) / 2;
  }
  ADD_FAILURE() << "no person " << id << " at t = " << t;
  return Eigen::Vector3d::Constant(1e9);
}

double rotation_gap(const Pose& a, const Pose& b) { return (a.rotation - b.rotation).cwiseAbs().maxCoeff(); }

TEST(SimTime, TruthTimeIsTheMotionTimeAndFramesCarryIt) {
  const Scenario s = make_scenario("office", 3, 3);
  const fs::path dir = write(s, "time");
  const SimDataset d = open_dataset(dir.string());
  const Pose& mount = *d.camera.camera_to_world;
  const FrameSource source(dir.string(), std::nullopt);
  ASSERT_EQ(source.size(), 3u);
  int people = 0;
  for (int k = 0; k < 3; ++k) {
    const FrameDetections& f = d.truth.frames.at(k);
    ASSERT_TRUE(f.time_s.has_value()) << "frame " << k;
    EXPECT_DOUBLE_EQ(*f.time_s, k / s.fps);
    EXPECT_DOUBLE_EQ(*f.time_s, frame_time(s, k));
    EXPECT_FALSE(f.camera_to_world.has_value()) << "a fixed camera's pose is in camera.yml only";
    for (const Detection& p : f.detections) {
      EXPECT_LT((mount.apply(p.center) - body_centre(s, *p.id, *f.time_s)).norm(), 1e-6) << "id " << *p.id;
      ++people;
    }
    ASSERT_EQ(source.time_s(k), f.time_s);
    EXPECT_EQ(source.load_frame(k).timestamp_s, *f.time_s);
    EXPECT_FALSE(source.camera_to_world(k).has_value());
  }
  EXPECT_GT(people, 0);

  // A plain depth PNG says no time: timestamp 0, and time_s says it is absent.
  const FrameSource png((dir / "000001_depth.png").string(), (dir / "camera.yml").string());
  EXPECT_FALSE(png.time_s(0).has_value());
  EXPECT_EQ(png.load_frame(0).timestamp_s, 0.0);
}

TEST(SimTime, AFrameListMayGiveEachFrameItsTime) {
  const fs::path dir = write(make_scenario("corridor", 3, 2), "time-list");
  const fs::path list = dir.parent_path() / "list.json";
  const std::string frames = R"({"frames": [{"depth": "data/000000_depth.png", "camera": "data/camera.yml", "time_s": 12.5},
                                            {"depth": "data/000001_depth.png", "camera": "data/camera.yml"}]})";
  write_file_bytes(list, frames);
  const FrameSource source(list.string(), std::nullopt);
  EXPECT_EQ(source.time_s(0), 12.5);
  EXPECT_EQ(source.load_frame(0).timestamp_s, 12.5);
  EXPECT_FALSE(source.time_s(1).has_value());

  write_file_bytes(list, R"({"frames": [{"depth": "data/000000_depth.png", "camera": "data/camera.yml", "time_s": "noon"}]})");
  test::expect_file_error([&] { FrameSource bad(list.string(), std::nullopt); }, list, "time_s");
}

// The robot's head: at walking pace, turning, at one height and tilt, clear of the furniture,
// and the people step round it.
TEST(SimEgoMotion, TheHeadDrivesAtWalkingPaceAndTurns) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    const Scenario s = make_scenario("office_moving", seed, 40);
    ASSERT_TRUE(s.path.has_value());
    EXPECT_LT(rotation_gap(camera_pose(s, 0), *s.setup.camera_to_world), 1e-12);
    EXPECT_GE(path_clearance(*s.path, s.scene), 0.3) << "seed " << seed;
    double turned = 0;
    for (int k = 1; k < 40; ++k) {
      const Pose a = camera_pose(s, k - 1), b = camera_pose(s, k);
      const double speed = (b.translation - a.translation).norm() / (frame_time(s, k) - frame_time(s, k - 1));
      EXPECT_GT(speed, 0.3) << "seed " << seed << " frame " << k;
      EXPECT_LT(speed, 1.25) << "seed " << seed << " frame " << k;
      EXPECT_NEAR(b.translation.z(), a.translation.z(), 1e-12);
      EXPECT_NEAR(b.rotation(2, 2), a.rotation(2, 2), 1e-12) << "the tilt stays";
      turned += std::acos(std::clamp(a.rotation.col(2).head<2>().normalized().dot(b.rotation.col(2).head<2>().normalized()), -1.0, 1.0));
      for (const PersonPlan& plan : s.people) {
        if (const auto p = person_at(s, plan, frame_time(s, k))) {
          EXPECT_GT((p->position - b.translation.head<2>()).norm(), 0.6) << "person " << plan.id << " at the robot";
        }
      }
    }
    EXPECT_GT(turned, 0.2) << "seed " << seed << ": the robot should turn within 4 s";
  }
}

TEST(SimEgoMotion, PosePerFrameAndTruthCentresLandOnTheWorldPositions) {
  const Scenario s = make_scenario("office_moving", 3, 3);  // someone in view from frame 0
  const fs::path dir = write(s, "moving");
  const SimDataset d = open_dataset(dir.string());
  const FrameSource source(dir.string(), std::nullopt);
  int people = 0;
  for (int k = 0; k < 3; ++k) {
    const FrameDetections& f = d.truth.frames.at(k);
    ASSERT_TRUE(f.camera_to_world.has_value() && f.time_s.has_value()) << "frame " << k;
    const Pose& pose = *f.camera_to_world;
    EXPECT_LT((pose.translation - camera_pose(s, k).translation).norm(), 1e-9);
    if (k == 0) {
      EXPECT_LT((pose.translation - d.camera.camera_to_world->translation).norm(), 1e-9) << "camera.yml: frame 0";
      EXPECT_LT(rotation_gap(pose, *d.camera.camera_to_world), 1e-9);
    } else {
      const Pose& before = *d.truth.frames[k - 1].camera_to_world;
      EXPECT_GT((pose.translation - before.translation).norm(), 0.02) << "frame " << k;
      EXPECT_GT(rotation_gap(pose, before), 1e-4) << "frame " << k;
    }
    // The floor in the camera frame stays the truth's ground plane, so one plane serves every frame.
    const Eigen::Vector3d up = pose.rotation.transpose() * Eigen::Vector3d::UnitZ();
    EXPECT_LT((up - d.truth.ground_plane->normal()).norm(), 1e-9);
    EXPECT_NEAR(pose.translation.z(), d.truth.ground_plane->camera_height(), 1e-9);
    for (const Detection& p : f.detections) {
      EXPECT_LT((pose.apply(p.center) - body_centre(s, *p.id, *f.time_s)).norm(), 1e-6) << "id " << *p.id;
      ++people;
    }
    const SensorFrame frame = source.load_frame(k);
    ASSERT_TRUE(frame.camera.camera_to_world.has_value());
    EXPECT_LT((frame.camera.camera_to_world->translation - pose.translation).norm(), 1e-12);
    EXPECT_LT(rotation_gap(*frame.camera.camera_to_world, pose), 1e-12);
    EXPECT_EQ(frame.timestamp_s, *f.time_s);
  }
  EXPECT_GT(people, 0);
}

// `vkpeople detect` passes the input's time and moving pose on to its detections file.
TEST(SimEgoMotion, DetectCopiesTimeAndPoseIntoItsFrames) {
  const fs::path dir = write(make_scenario("office_moving", 2, 2), "moving-detect");
  const fs::path out = dir.parent_path() / "pred.json";
  const test::CliRun r =
      test::run_vkpeople("detect --input " + dir.string() + " --backend cpu --out " + out.string(), "2>&1");
  ASSERT_EQ(r.status, 0) << r.out;
  const DetectionsFile truth = open_dataset(dir.string()).truth;
  const DetectionsFile pred = read_detections(out.string());
  ASSERT_EQ(pred.frames.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(pred.frames[k].time_s, truth.frames[k].time_s);
    ASSERT_TRUE(pred.frames[k].camera_to_world.has_value());
    EXPECT_LT((pred.frames[k].camera_to_world->translation - truth.frames[k].camera_to_world->translation).norm(), 1e-12);
  }
}

TEST(SimTwoCameras, BothCamerasAndTheWorldTruthPutEachPersonInOnePlace) {
  const Scenario s = make_scenario("office_two_cameras", 4, 3);
  ASSERT_EQ(s.cameras, 2);
  const fs::path dir = write(s, "two-cameras");
  const SimDataset cam[2] = {open_dataset((dir / "cam0").string()), open_dataset((dir / "cam1").string())};
  const DetectionsFile world = read_detections((dir / "truth_world.json").string());
  EXPECT_FALSE(world.camera.has_value());
  ASSERT_TRUE(world.ground_plane.has_value());
  EXPECT_EQ(world.ground_plane->coeffs, Eigen::Vector4d(0, 0, 1, 0));
  ASSERT_EQ(world.frames.size(), 3u);
  int both = 0;
  for (int k = 0; k < 3; ++k) {
    const FrameDetections& w = world.frames[k];
    ASSERT_TRUE(w.time_s.has_value());
    EXPECT_DOUBLE_EQ(*w.time_s, frame_time(s, k));
    std::map<int, std::pair<Eigen::Vector3d, double>> seen;  // id -> world centre, largest visible
    for (const SimDataset& c : cam) {
      const FrameDetections& f = c.truth.frames.at(k);
      EXPECT_EQ(f.time_s, w.time_s) << "frame " << k;
      const Pose& pose = *c.camera.camera_to_world;
      for (const Detection& p : f.detections) {
        const Eigen::Vector3d at = pose.apply(p.center);
        EXPECT_LT((at - body_centre(s, *p.id, *w.time_s)).norm(), 1e-6);
        const auto other = seen.find(*p.id);
        if (other == seen.end()) {
          seen[*p.id] = {at, *p.visible};
          continue;
        }
        EXPECT_LT((at - other->second.first).norm(), 1e-3) << "id " << *p.id << " frame " << k;
        if (*p.visible > 0 && other->second.second > 0) ++both;
        other->second.second = std::max(other->second.second, *p.visible);
      }
    }
    ASSERT_EQ(w.detections.size(), seen.size()) << "frame " << k;
    for (const Detection& p : w.detections) {
      ASSERT_TRUE(seen.count(*p.id)) << "id " << *p.id;
      EXPECT_LT((p.center - seen[*p.id].first).norm(), 1e-3);
      EXPECT_DOUBLE_EQ(*p.visible, seen[*p.id].second);
      EXPECT_FALSE(p.pose.empty());
    }
  }
  EXPECT_GT(both, 0) << "the views overlap: someone is seen by both cameras";
  for (const SimDataset& c : cam) {
    const Pose& pose = *c.camera.camera_to_world;
    EXPECT_GT(pose.translation.z(), 2.0);
    EXPECT_NEAR(c.truth.ground_plane->camera_height(), pose.translation.z(), 1e-9);
  }
  EXPECT_GT((cam[0].camera.camera_to_world->translation - cam[1].camera.camera_to_world->translation).norm(), 5.0);
  test::expect_file_error([&] { open_dataset(dir.string()); }, dir, "cam0");
}

}  // namespace
}  // namespace vkp::sim
