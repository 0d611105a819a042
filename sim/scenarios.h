// The named scenarios of `vkpeople simulate`: a room with its furniture and distractors, a sensor
// head at its place, the sensors' parameters and the people's plans, all drawn from the seed.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vkpeople/geometry.hpp>
#include "sim/calibration_board.h"
#include "sim/kinect_model.h"
#include "sim/motion.h"
#include "sim/renderer.h"
#include "sim/robot_path.h"
#include "sim/scene.h"
#include "sim/shading.h"
#include "sim/stereo_model.h"
#include "sim/thermal_model.h"
#include "sim/tof_model.h"

namespace vkp::sim {

enum class DepthSensor { kKinect, kTof, kStereo };

struct Scenario {
  std::string name;
  uint64_t seed = 0;
  int frames = 0;
  double fps = 10;
  DepthSensor depth_sensor = DepthSensor::kKinect;
  bool has_thermal = false;
  // depth (or stereo left) intrinsics, stereo baseline, thermal pose, camera_to_world (for a
  // moving head: its pose at frame 0)
  CameraSetup setup;
  // A head that moves (office_moving): its pose at frame k is camera_pose(s, k).
  std::optional<RobotPath> path;
  // Multi-camera scenarios: cameras 1.. watching the same scene beside camera 0 (`setup`);
  // camera_scenario(s, k) is the scenario as camera k sees it.
  std::vector<CameraSetup> more_cameras;
  int camera = 0;   // which camera of its scenario this is: its noise draws are its own
  int cameras = 1;  // how many cameras the scenario has
  KinectParams kinect;
  TofParams tof;
  StereoParams stereo;
  ThermalParams thermal;
  ShadingParams shading;
  // A stereo–thermal calibration board (thermal-calibration): its markers' correspondences are
  // written as DIR/thermal_points.csv beside the frames.
  std::optional<CalibrationBoardParams> board;
  Scene scene;  // the static part: room, furniture, distractors
  std::vector<PersonPlan> people;
  Layout layout;
};

std::vector<std::string> scenario_names();
// One line per scenario: its name and what it shows.
std::vector<std::string> scenario_descriptions();

// Throws Error naming the scenario and listing the valid names when it is unknown.
Scenario make_scenario(const std::string& name, uint64_t seed, int frames);

// The time of frame k, seconds: the time the people's motion and the head's path are evaluated at.
double frame_time(const Scenario& s, int frame);

// How close people come to a moving head's axis, metres: they step round the robot.
inline constexpr double kRobotRoom = 0.7;

// Where a person is and how it is posed at time t (state_at), stepping round a moving head that
// it would otherwise walk into; nullopt before it enters or after it left.
std::optional<BodyState> person_at(const Scenario& s, const PersonPlan& plan, double t);

// Where the depth (or stereo left) camera is at frame k (p_world = R p_camera + t).
Pose camera_pose(const Scenario& s, int frame);

// The camera at its mount (setup.camera_to_world: frame 0's pose for a moving head), and at frame k.
View depth_view(const Scenario& s);
View depth_view(const Scenario& s, int frame);
View thermal_view(const Scenario& s);  // requires has_thermal
View thermal_view(const Scenario& s, int frame);

// The seed of the sensor noise draws: the scenario's seed for camera 0, another one per further
// camera, so that two cameras of one scene do not share their noise.
uint64_t sensor_seed(const Scenario& s);

// Camera k (0 <= k < s.cameras) of a multi-camera scenario as a scenario of its own: the same
// scene and people, its own setup, noise and registration borders; no more_cameras.
Scenario camera_scenario(const Scenario& s, int k);

// The camera pose of a sensor head at (x, y, height) looking along yaw, tilted down by tilt.
Pose head_pose(const Eigen::Vector3d& position, double yaw, double tilt);

}  // namespace vkp::sim
