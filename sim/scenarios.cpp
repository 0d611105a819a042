#include "sim/scenarios.h"

#include <cmath>
#include <functional>

#include "engine/core/error.h"
#include "sim/random.h"
#include "sim/scene_objects.h"

namespace vkp::sim {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;

Intrinsics intrinsics(double f, int width, int height) {
  return {f, f, (width - 1) / 2.0, (height - 1) / 2.0, width, height};
}

// Kinect v1 depth camera as OpenNI reports it.
Intrinsics kinect_intrinsics() { return intrinsics(525.0, 640, 480); }
// SwissRanger SR-3100 (seed 001): 47.5° x 39.6° field of view over 176 x 144 pixels (f = 200 px).
Intrinsics tof_intrinsics() { return intrinsics(88.0 / std::tan(23.75 * kDeg), 176, 144); }
// A 320x240 thermal core with a 50° horizontal field of view.
Intrinsics thermal_intrinsics() { return intrinsics(160.0 / std::tan(25.0 * kDeg), 320, 240); }

void place_head(Scenario& s, const Vector3d& position, double yaw, double tilt) {
  s.setup.camera_to_world = head_pose(position, yaw, tilt);
  s.layout.camera = position.head<2>();
}

// OpenNI's depth registered to the colour camera leaves borders without a reading; measured on
// the real Kinect frames of ../shared/data/real_depth_dev: left 19-20, right 27-47, top 20-35 and
// bottom 2-13 columns/rows.
void add_registration_margin(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kMargin);
  s.kinect.margin = {uniform_int(g, 16, 22), uniform_int(g, 18, 36), uniform_int(g, 25, 48), uniform_int(g, 2, 14)};
}

// The thermal core sits just above the left camera, its axis a little off the stereo axis: a
// registration the camera file records and fusion must use.
void add_thermal(Scenario& s, std::mt19937_64& g) {
  s.has_thermal = true;
  Pose to_thermal;
  to_thermal.rotation = (Eigen::AngleAxisd(uniform(g, -1.5, 1.5) * kDeg, Vector3d::UnitY()) *
                         Eigen::AngleAxisd(uniform(g, -1.5, 1.5) * kDeg, Vector3d::UnitX()))
                            .toRotationMatrix();
  to_thermal.translation = {-0.06, 0.07, 0.0};  // p_thermal = R p_left + t: thermal 7 cm above, 6 cm right
  s.setup.thermal = ThermalCamera{PinholeCamera(thermal_intrinsics()), to_thermal};
}

void add_stereo(Scenario& s, double f, double baseline) {
  s.depth_sensor = DepthSensor::kStereo;
  s.stereo.baseline_m = baseline;
  s.setup.depth = PinholeCamera(intrinsics(f, 640, 480));
  s.setup.stereo = StereoRig{s.setup.depth, baseline};
}

// Initial people somewhere in the walk area already under way, then arrivals through the
// entries at random (exponential) gaps until the run ends, some of them in pairs that meet.
void populate(Scenario& s, int initial, double mean_gap_s, double meet_probability, const Habits& habits) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kPeople);
  const Layout& l = s.layout;
  int id = 0;
  for (int i = 0; i < initial; ++i) {
    const Vector2d at(uniform(g, l.walk_min.x(), l.walk_max.x()), uniform(g, l.walk_min.y(), l.walk_max.y()));
    s.people.push_back(plan_wanderer(id++, l, habits, at, -uniform(g, 0.0, 2.0), g));
  }
  const double end = s.frames / s.fps;
  for (double t = -std::log(1.0 - uniform01(g)) * mean_gap_s; t < end; t += -std::log(1.0 - uniform01(g)) * mean_gap_s) {
    if (chance(g, meet_probability)) {
      for (auto& p : plan_meeting(id, l, t, g)) s.people.push_back(p);
      id += 2;
    } else {
      const Vector2d from = l.entries[uniform_int(g, 0, static_cast<int>(l.entries.size()) - 1)];
      s.people.push_back(plan_wanderer(id++, l, habits, from, t, g));
    }
  }
}

void add_seat(Scenario& s, const Vector2d& chair, double yaw, std::mt19937_64& g) {
  add_chair(s.scene, chair, yaw, g);
  s.layout.seats.push_back({chair - 0.1 * Vector2d(std::cos(yaw), std::sin(yaw)), yaw});
}

void build_office(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  std::mt19937_64 rig = make_rng(s.seed, kWholeRun, Stream::kRig);
  s.setup.depth = PinholeCamera(kinect_intrinsics());
  place_head(s, {0.4, 3.0 + uniform(rig, -0.4, 0.4), uniform(rig, 0.8, 1.2)}, uniform(rig, -0.12, 0.12),
             uniform(rig, 0.0, 12.0) * kDeg);
  add_registration_margin(s);
  add_room(s.scene, {0, 0}, {8, 6}, 2.7, g);
  add_door(s.scene, {8, 3.2}, {-1, 0}, g);
  add_door(s.scene, {2.2, 6}, {0, -1}, g);
  const double x1 = uniform(g, 3.6, 4.6), x2 = uniform(g, 5.6, 6.6);
  add_table(s.scene, {x1, 0.5}, 0, {1.4, 0.7}, g);
  add_monitor(s.scene, {x1, 0.4, 0.75}, M_PI / 2, g);
  add_seat(s, {x1, 1.1}, -M_PI / 2, g);
  add_table(s.scene, {x2, 5.5}, 0, {1.4, 0.7}, g);
  add_seat(s, {x2, 4.9}, M_PI / 2, g);
  add_box(s.scene, {7.5, 1.2, 0}, {0.5, 0.4, 0.45}, uniform(g, -0.3, 0.3), g);
  add_box(s.scene, {7.5, 1.2, 0.45}, {0.4, 0.35, 0.35}, uniform(g, -0.3, 0.3), g);
  add_plant(s.scene, {7.55, 5.5}, g);
  add_coat_stand(s.scene, {7.55, 4.3}, g);
  add_pole(s.scene, {uniform(g, 5.0, 6.0), uniform(g, 2.6, 3.4)}, 0.12, 2.7, g);
  s.layout.walk_min = {1.8, 1.7};
  s.layout.walk_max = {7.2, 4.4};
  s.layout.entries = {{7.8, 3.2}, {2.2, 5.8}};
  Habits h;
  h.sit_probability = 0.3;
  populate(s, 3, 4.0, 0.2, h);
}

void build_corridor(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  std::mt19937_64 rig = make_rng(s.seed, kWholeRun, Stream::kRig);
  s.depth_sensor = DepthSensor::kTof;
  s.setup.depth = PinholeCamera(tof_intrinsics());
  // Seed 001's ToF camera hangs about 2.5 m up, looking down the corridor. Tilted 12-22°, so the
  // top of its 39.6° vertical field of view still passes above a standing head at the far end
  // (7.5 m, the sensor's range; up to a 25° tilt), and the floor fills the image's lower part
  // from 3.5-4.7 m out to the range.
  place_head(s, {0.3, 1.2, uniform(rig, 2.2, 2.8)}, uniform(rig, -0.05, 0.05), uniform(rig, 12.0, 22.0) * kDeg);
  add_room(s.scene, {0, 0}, {20, 2.4}, 2.7, g);
  add_door(s.scene, {3.5, 0}, {0, 1}, g);
  add_door(s.scene, {6.5, 2.4}, {0, -1}, g);
  add_radiator(s.scene, {5.0, 0}, {0, 1}, g);
  add_plant(s.scene, {8.5, 2.1}, g);
  add_box(s.scene, {9.5, 0.35, 0}, {0.6, 0.45, 0.5}, 0, g);
  s.layout.walk_min = {1.0, 0.5};
  s.layout.walk_max = {8.0, 1.9};
  s.layout.entries = {{0.4, 1.2}, {12.0, 1.2}, {3.5, 0.2}, {6.5, 2.2}};
  Habits h;
  h.waypoints_min = 1, h.waypoints_max = 2;
  h.stop_probability = 0.35;
  populate(s, 3, 3.0, 0.25, h);
}

void build_overhead(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  // Seed 000: a Bumblebee2 5.5 m up, tilted 45°; 66° horizontal field of view at 640 px.
  add_stereo(s, 320.0 / std::tan(33.0 * kDeg), 0.12);
  place_head(s, {0.3, 7.0, 5.5}, 0.0, 45.0 * kDeg);
  add_room(s.scene, {0, 0}, {18, 14}, 6.5, g);
  add_pole(s.scene, {uniform(g, 6, 8), uniform(g, 3.5, 5)}, 0.25, 6.5, g);
  add_pole(s.scene, {uniform(g, 10, 12), uniform(g, 9, 10.5)}, 0.25, 6.5, g);
  add_plant(s.scene, {uniform(g, 4, 6), 10.5}, g);
  add_plant(s.scene, {uniform(g, 9, 11), 3.2}, g);
  add_table(s.scene, {uniform(g, 12, 14), uniform(g, 5, 8)}, uniform(g, 0, M_PI), {1.6, 0.8}, g);
  add_box(s.scene, {uniform(g, 3.5, 5), uniform(g, 3, 4), 0}, {0.6, 0.6, 0.6}, uniform(g, 0, 1), g);
  s.layout.walk_min = {2.5, 3.0};
  s.layout.walk_max = {13.0, 11.0};
  s.layout.entries = {{2.0, 1.0}, {2.0, 13.0}, {15.5, 1.0}, {15.5, 13.0}, {16.5, 7.0}};
  Habits h;
  h.stop_probability = 0.3;
  populate(s, 6, 2.5, 0.2, h);
}

void build_robot_thermal(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  std::mt19937_64 rig = make_rng(s.seed, kWholeRun, Stream::kRig);
  // Seed 002: stereo at 1.375 m on a robot, k1 = f·B = 31887 mm·px at 320 px, i.e. 63.77 at 640.
  add_stereo(s, 531.4, 0.12);
  add_thermal(s, rig);
  place_head(s, {0.5, 3.5 + uniform(rig, -0.3, 0.3), 1.375 + uniform(rig, -0.1, 0.1)}, uniform(rig, -0.1, 0.1),
             uniform(rig, 0.0, 8.0) * kDeg);
  add_room(s.scene, {0, 0}, {9, 7}, 2.8, g);
  add_door(s.scene, {9, 2.0}, {-1, 0}, g);
  add_door(s.scene, {5.0, 7}, {0, -1}, g);
  // Distractors within the thermal camera's ±25° so that fusion has to reject them.
  add_radiator(s.scene, {uniform(g, 5.5, 7.5), 0}, {0, 1}, g);
  add_radiator(s.scene, {9, uniform(g, 4.6, 5.6)}, {-1, 0}, g);
  const double table_y = uniform(g, 2.9, 3.5);
  add_table(s.scene, {8.4, table_y}, M_PI / 2, {1.2, 0.7}, g);
  add_monitor(s.scene, {8.55, table_y, 0.75}, M_PI, g);
  add_box_on_box(s.scene, {uniform(g, 4.5, 5.5), uniform(g, 1.6, 2.2)}, uniform(g, -0.5, 0.5), g);
  add_coat_stand(s.scene, {uniform(g, 7.2, 7.9), uniform(g, 4.8, 5.4)}, g);
  add_mannequin_column(s.scene, {uniform(g, 7.0, 8.0), uniform(g, 1.2, 1.8)}, g);
  add_lamp(s.scene, {uniform(g, 6.0, 7.0), uniform(g, 4.3, 4.8)}, g);
  add_plant(s.scene, {8.5, 6.5}, g);
  s.layout.walk_min = {2.0, 2.4};
  s.layout.walk_max = {7.6, 4.0};
  s.layout.entries = {{8.8, 2.0}, {5.0, 6.8}};
  Habits h;
  h.arms_out_probability = 0.2;
  populate(s, 3, 4.0, 0.2, h);
}

void build_crowd(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  std::mt19937_64 rig = make_rng(s.seed, kWholeRun, Stream::kRig);
  s.setup.depth = PinholeCamera(kinect_intrinsics());
  place_head(s, {0.3, 6.0, uniform(rig, 2.2, 3.0)}, uniform(rig, -0.1, 0.1), uniform(rig, 18.0, 32.0) * kDeg);
  add_registration_margin(s);
  add_room(s.scene, {0, 0}, {14, 12}, 3.5, g);
  add_pole(s.scene, {uniform(g, 5, 7), uniform(g, 3, 4)}, 0.2, 3.5, g);
  add_plant(s.scene, {9.5, 10.5}, g);
  s.layout.walk_min = {1.5, 2.5};
  s.layout.walk_max = {8.5, 9.5};
  s.layout.entries = {{1.5, 1.0}, {1.5, 11.0}, {9.0, 1.0}, {9.0, 11.0}, {12.0, 6.0}};
  Habits h;
  h.waypoints_min = 1, h.waypoints_max = 3;
  h.stop_probability = 0.4;
  populate(s, 14, 0.8, 0.3, h);
}

struct Entry {
  const char* name;
  const char* description;
  std::function<void(Scenario&)> build;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> r = {
      {"office", "Kinect v1 (depth + registered colour) at robot height in an office with desks and chairs", build_office},
      {"corridor", "ToF camera (176x144) 2.2-2.8 m up looking down a corridor", build_corridor},
      {"overhead", "stereo pair 5.5 m up, tilted 45 degrees, over a hall (like seed 000)", build_overhead},
      {"robot-thermal", "stereo + thermal on a robot among human-shaped and warm distractors (like seed 002)",
       build_robot_thermal},
      {"crowd", "Kinect v1 2.2-3 m up over a hall with many overlapping people", build_crowd},
  };
  return r;
}

}  // namespace

Pose head_pose(const Vector3d& position, double yaw, double tilt) {
  const Vector3d forward(std::cos(yaw) * std::cos(tilt), std::sin(yaw) * std::cos(tilt), -std::sin(tilt));
  const Vector3d right(std::sin(yaw), -std::cos(yaw), 0);
  Pose p;
  p.rotation.col(0) = right;
  p.rotation.col(1) = forward.cross(right);  // camera y: down
  p.rotation.col(2) = forward;
  p.translation = position;
  return p;
}

std::vector<std::string> scenario_names() {
  std::vector<std::string> out;
  for (const auto& e : registry()) out.push_back(e.name);
  return out;
}

std::vector<std::string> scenario_descriptions() {
  std::vector<std::string> out;
  for (const auto& e : registry()) out.push_back(std::string(e.name) + ": " + e.description);
  return out;
}

Scenario make_scenario(const std::string& name, uint64_t seed, int frames) {
  for (const auto& e : registry()) {
    if (name != e.name) continue;
    Scenario s;
    s.name = name;
    s.seed = seed;
    s.frames = frames;
    std::mt19937_64 air = make_rng(seed, kWholeRun, Stream::kAir);
    s.scene.ambient_k = uniform(air, 292.0, 297.0);  // 19-24 °C
    e.build(s);
    return s;
  }
  std::string names;
  for (const auto& n : scenario_names()) names += (names.empty() ? "" : ", ") + n;
  throw Error("make_scenario name: unknown scenario '" + name + "' (valid: " + names + ")");
}

View depth_view(const Scenario& s) { return {s.setup.depth.intrinsics(), *s.setup.camera_to_world}; }

View thermal_view(const Scenario& s) {
  require(s.setup.thermal.has_value(), "scenario " + s.name + " has no thermal camera");
  return {s.setup.thermal->camera.intrinsics(), s.setup.thermal->to_thermal.inverse().then(*s.setup.camera_to_world)};
}

}  // namespace vkp::sim
