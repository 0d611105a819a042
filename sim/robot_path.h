// A sensor head on a robot that drives round an ellipse on the floor, facing the way it drives,
// at a fixed height and tilt. Its place is a pure function of time, like the people's
// (motion.h), so frames stay independent. The ellipse angle advances at a constant rate, so the
// robot drives fastest along the long sides and slows down in the turns at the ends.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "sim/scene.h"

namespace vkp::sim {

struct RobotPath {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world x-y
  double radius_x = 1, radius_y = 1;                 // semi-axes along world x and y, metres
  double phase = 0;                                  // the ellipse angle at t = 0, radians
  double rate = 0.3;                                 // radians per second; negative: clockwise
  double height = 1;                                 // the camera above the floor, metres
  double tilt = 0;                                   // the camera's pitch down, radians
};

Eigen::Vector2d path_position(const RobotPath& p, double t);
Eigen::Vector2d path_velocity(const RobotPath& p, double t);  // m/s, world x-y
double path_heading(const RobotPath& p, double t);            // world yaw the robot faces

// The fewest metres between the path and the floor footprint (world bounding box) of any of the
// scene's furniture and objects that reach above 0.1 m (the room's planes left out).
double path_clearance(const RobotPath& p, const Scene& scene);

// The fewest metres between the path and a point of the floor.
double path_distance(const RobotPath& p, const Eigen::Vector2d& point);

// Where a person who would stand at `position` stands while the robot is at `robot`: pushed out
// to `radius` metres from it, so that people step round the robot rather than through it.
Eigen::Vector2d step_aside(const Eigen::Vector2d& position, const Eigen::Vector2d& robot, double radius);

}  // namespace vkp::sim
