// What people do over time: each person follows a plan of walks, stops and seats, entering the
// scene at its start and leaving after its last action. A plan is drawn once per run; a frame's
// poses are a pure function of its time, so frames can be rendered in any order.
#pragma once
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "sim/body_model.h"

namespace vkp::sim {

struct Action {
  enum class Kind { kWalk, kStand, kSit };
  Kind kind = Kind::kWalk;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // walk: destination; sit: the hips' place
  double duration = 0;                               // stand, sit: seconds
  double heading = 0;                                // stand, sit: yaw faced
  Activity activity = Activity::kStand;              // stand: kStand or kArmsOut
};

struct PersonPlan {
  int id = 0;
  BodyShape body;
  double start_time = 0;  // seconds; absent before
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  double speed = 1.2;     // m/s
  bool carrying = false;
  bool bag = false;
  std::vector<Action> actions;  // absent after the last one (left the scene)
};

// Where the person is and how it is posed at time t; nullopt before it enters or after it left.
std::optional<BodyState> state_at(const PersonPlan& plan, double t);

// The place people move in: a walkable rectangle, the doors or edges they enter and leave by,
// and chairs they may sit on.
struct Seat {
  Eigen::Vector2d hips;
  double heading = 0;
};
struct Layout {
  Eigen::Vector2d walk_min, walk_max;
  std::vector<Eigen::Vector2d> entries;
  std::vector<Seat> seats;
  Eigen::Vector2d camera;  // where "front", "back" and "side" are measured from
  double camera_yaw = 0;   // the direction the camera looks, world yaw
  double half_fov = 0.5;   // half the camera's horizontal field of view (radians)
};

struct Habits {
  int waypoints_min = 2, waypoints_max = 4;
  double stop_probability = 0.5;     // at each waypoint
  double arms_out_probability = 0.1; // of a stop
  double phone_probability = 0.1;    // of a stop: a hand at the ear
  double wave_probability = 0.05;    // of a stop: an arm raised
  double carry_probability = 0.15;   // of a person
  double bag_probability = 0.15;     // of a person who carries no box
  double sit_probability = 0.0;      // of a person, when the layout has seats
};

// A person entering at `start` (a point of the layout) at time t0, wandering, leaving by an entry.
PersonPlan plan_wanderer(int id, const Layout& layout, const Habits& habits, const Eigen::Vector2d& start,
                         double t0, std::mt19937_64& g);

// A person crossing the view close to the camera, at `near`-`far` metres along its axis, from
// outside one side of the image to outside the other, sometimes stopping at the image's edge:
// partly outside the frame most of the time.
PersonPlan plan_pass_by(int id, const Layout& layout, double near, double far, double t0, std::mt19937_64& g);

// Two people who walk up to each other, talk face to face and leave.
std::vector<PersonPlan> plan_meeting(int first_id, const Layout& layout, double t0, std::mt19937_64& g);

// The pose word of the truth file: "walking", "sitting", "arms_out", "phone", "waving", "carrying",
// or for a person standing, "front", "back" or "side" by the angle between its facing and the camera.
std::string pose_name(const BodyState& s, const Eigen::Vector2d& camera);
// The angle along the floor between where the body faces and the way to the camera, 0..180 deg.
double facing_deg(const BodyState& s, const Eigen::Vector2d& camera);

}  // namespace vkp::sim
