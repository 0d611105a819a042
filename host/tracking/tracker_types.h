// What the trackers take and give at each time step: measured positions on the floor plane and
// the tracks they belong to. Positions are in the tracking frame (the world frame where the
// camera's pose is known, else the floor frame of engine/geometry/projection.h): x, y on the
// floor, metres.
#pragma once
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace vkp::tracking {

struct Measurement {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 0.01;  // m²: the sensor's and method's uncertainty
  double score = 0;                                                 // the detector's confidence
  int index = -1;                                                   // the caller's own index for it
  std::vector<float> hue;  // its hue histogram (hue_histogram.h) where the frame has colour; else empty
};

// A direction to a person without its range, as a thermal camera gives one: it keeps an
// existing track alive and pulls it sideways, and never starts one.
struct BearingMeasurement {
  Eigen::Vector2d sensor = Eigen::Vector2d::Zero();  // where the sensor is, tracking frame
  double bearing_rad = 0;                            // atan2(dy, dx) from the sensor, tracking frame
  double sigma_rad = 0.02;                           // its standard deviation
  int index = -1;                                    // the caller's own index for it
};

// Whether a person standing at this floor point is hidden from the sensors in the current time
// step (behind nearer readings, or outside every field of view).
using OcclusionTest = std::function<bool(const Eigen::Vector2d& floor_point)>;

struct TrackReport {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the filter's estimate after this step
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  int measurement = -1;  // Measurement::index of the detection it took this step; -1: predicted only
  bool occluded = false;
  int bearing = -1;  // BearingMeasurement::index of the bearing it took this step; -1: none
};

}  // namespace vkp::tracking
