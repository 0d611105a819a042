// The named scenarios of `vkpeople simulate`: a room with its furniture and distractors, a sensor
// head at its place, the sensors' parameters and the people's plans, all drawn from the seed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <vkpeople/geometry.hpp>
#include "sim/kinect_model.h"
#include "sim/motion.h"
#include "sim/renderer.h"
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
  // depth (or stereo left) intrinsics, stereo baseline, thermal pose, camera_to_world
  CameraSetup setup;
  KinectParams kinect;
  TofParams tof;
  StereoParams stereo;
  ThermalParams thermal;
  ShadingParams shading;
  Scene scene;  // the static part: room, furniture, distractors
  std::vector<PersonPlan> people;
  Layout layout;
};

std::vector<std::string> scenario_names();
// One line per scenario: its name and what it shows.
std::vector<std::string> scenario_descriptions();

// Throws Error naming the scenario and listing the valid names when it is unknown.
Scenario make_scenario(const std::string& name, uint64_t seed, int frames);

View depth_view(const Scenario& s);
View thermal_view(const Scenario& s);  // requires has_thermal

// The camera pose of a sensor head at (x, y, height) looking along yaw, tilted down by tilt.
Pose head_pose(const Eigen::Vector3d& position, double yaw, double tilt);

}  // namespace vkp::sim
