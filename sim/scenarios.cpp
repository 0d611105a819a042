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
  s.layout.camera_yaw = yaw;
  const Intrinsics& k = s.setup.depth.intrinsics();
  s.layout.half_fov = std::atan((k.width / 2.0) / k.fx);
}

// OpenNI's depth registered to the colour camera leaves borders without a reading; measured on
// the real Kinect frames of ../shared/data/real_depth_dev: left 19-20, right 27-47, top 20-35 and
// bottom 2-13 columns/rows.
void add_registration_margin(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kMargin);
  s.kinect.margin = {uniform_int(g, 16, 22), uniform_int(g, 18, 36), uniform_int(g, 25, 48), uniform_int(g, 2, 14)};
}

// A free stretch of floor outside the walk area, where an object may stand.
struct Spot {
  Vector2d lo, hi;
};

enum class Negative { kPartition, kTv, kRobot, kWallBlock, kOfficeChair, kCoatStand, kPlant, kCount };

// `count` objects of random kinds, each in its own spot, facing the camera within ±35° (or, along
// walls, panels and blocks with their broad side to the wall, so they do not close a corridor):
// the things the detector must learn are not people.
enum class Facing { kCamera, kAlongWalls };
void scatter_negatives(Scenario& s, std::vector<Spot> spots, int count, Facing how = Facing::kCamera) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kObjects);
  for (int n = 0; n < count && !spots.empty(); ++n) {
    const int k = uniform_int(g, 0, static_cast<int>(spots.size()) - 1);
    const Spot spot = spots[k];
    spots.erase(spots.begin() + k);
    const Vector2d c(uniform(g, spot.lo.x(), spot.hi.x()), uniform(g, spot.lo.y(), spot.hi.y()));
    const Vector2d to_camera = s.layout.camera - c;
    const double facing = std::atan2(to_camera.y(), to_camera.x()) + uniform(g, -0.6, 0.6);
    const double broadside = how == Facing::kCamera ? facing + M_PI / 2 : uniform(g, -0.15, 0.15);
    switch (static_cast<Negative>(uniform_int(g, 0, static_cast<int>(Negative::kCount) - 1))) {
      case Negative::kPartition: add_partition(s.scene, c, broadside, g); break;
      case Negative::kTv: add_tv_stand(s.scene, c, facing, g); break;
      case Negative::kRobot: add_robot(s.scene, c, facing, g); break;
      case Negative::kWallBlock:
        add_wall_block(s.scene, c, broadside, uniform(g, 0.8, 2.0), uniform(g, 0.3, 0.6), uniform(g, 1.9, 2.5), g);
        break;
      case Negative::kOfficeChair: add_office_chair(s.scene, c, uniform(g, 0, 2 * M_PI), g); break;
      case Negative::kCoatStand: add_coat_stand(s.scene, c, g); break;
      case Negative::kPlant: add_plant(s.scene, c, g); break;
      case Negative::kCount: break;
    }
  }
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

// A plain wall (a pillar, a cabinet's side) 0.5-0.9 m in front of the camera, covering one side of
// the image from 20-80% of the way out to its edge: flat depth that fills a detection window.
void add_near_wall(Scenario& s, std::mt19937_64& g) {
  const Vector2d forward(std::cos(s.layout.camera_yaw), std::sin(s.layout.camera_yaw)), left(-forward.y(), forward.x());
  const double along = uniform(g, 0.5, 0.9), width = uniform(g, 0.6, 1.4), side = chance(g, 0.5) ? 1 : -1;
  const double inner = along * std::tan(s.layout.half_fov) * uniform(g, 0.2, 0.8);
  const Vector2d c = s.layout.camera + (along + 0.15) * forward + side * (inner + width / 2) * left;
  add_wall_block(s.scene, c, s.layout.camera_yaw + M_PI / 2, width, 0.3, uniform(g, 2.0, 2.7), g);
}

// Arrivals that cross the view close to the camera (plan_pass_by), and how close.
struct PassBy {
  double probability = 0;
  double near = 1, far = 2;
};

// Initial people somewhere in the walk area already under way, then arrivals through the
// entries at random (exponential) gaps until the run ends, some of them in pairs that meet, some
// passing by close to the camera.
void populate(Scenario& s, int initial, double mean_gap_s, double meet_probability, const Habits& habits,
              const PassBy& pass = {}) {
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
    } else if (pass.probability > 0 && chance(g, pass.probability)) {
      s.people.push_back(plan_pass_by(id++, l, pass.near, pass.far, t, g));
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
  if (chance(g, 0.5)) {
    add_door_ajar(s.scene, {2.2, 6}, {0, -1}, g);
  } else {
    add_door(s.scene, {2.2, 6}, {0, -1}, g);
  }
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
  // Beside the walk area, clear of the desks, boxes, plant and coat stand.
  scatter_negatives(s, {{{2.2, 1.3}, {2.9, 1.45}}, {{5.4, 1.25}, {6.9, 1.5}}, {{2.8, 4.65}, {4.6, 5.0}},
                        {{7.2, 2.0}, {7.5, 2.5}}, {{1.0, 0.5}, {1.6, 1.2}}, {{1.0, 4.8}, {1.6, 5.5}}},
                    uniform_int(g, 2, 4));
  if (chance(g, 0.3)) add_near_wall(s, g);
  Habits h;
  h.sit_probability = 0.3;
  populate(s, 3, 4.0, 0.2, h, {0.15, 1.2, 2.4});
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
  // Half the corridors end (or turn) within 7-11 m: an end wall facing the camera, in range when
  // nearer than 7.5 m.
  const double length = chance(g, 0.5) ? uniform(g, 7.0, 11.0) : 20.0;
  add_room(s.scene, {0, 0}, {length, 2.4}, 2.7, g);
  const bool ajar = chance(g, 0.5);
  (ajar ? add_door_ajar : add_door)(s.scene, {3.5, 0}, {0, 1}, g);
  add_door(s.scene, {6.5, 2.4}, {0, -1}, g);
  add_radiator(s.scene, {5.0, 0}, {0, 1}, g);
  if (length > 9.0) add_plant(s.scene, {8.5, 2.1}, g);
  if (length > 10.5) add_box(s.scene, {9.5, 0.35, 0}, {0.6, 0.45, 0.5}, 0, g);
  s.layout.walk_min = {1.0, 0.5};
  s.layout.walk_max = {std::min(8.0, length - 0.8), 1.9};
  s.layout.entries = {{0.4, 1.2}, {std::min(12.0, length - 0.3), 1.2}, {3.5, 0.2}, {6.5, 2.2}};
  // Along the walls, where the walkers pass close by.
  const double beyond = std::min(7.2, length - 0.9);  // past the doors, before the end
  scatter_negatives(s, {{{2.0, 0.3}, {2.8, 0.4}}, {{4.5, 2.0}, {5.6, 2.1}}, {{beyond, 0.3}, {length - 0.6, 0.4}},
                        {{beyond, 2.0}, {length - 0.6, 2.1}}},
                    uniform_int(g, 1, 3), Facing::kAlongWalls);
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
  scatter_negatives(s, {{{5.0, 1.3}, {8.0, 2.2}}, {{5.0, 9.8}, {8.0, 10.7}}, {{9.2, 3.5}, {10.5, 5.0}},
                        {{9.2, 7.0}, {10.5, 8.5}}, {{3.0, 1.3}, {4.5, 2.2}}, {{3.0, 9.8}, {4.5, 10.7}}},
                    uniform_int(g, 2, 4));
  Habits h;
  h.waypoints_min = 1, h.waypoints_max = 3;
  h.stop_probability = 0.4;
  populate(s, 14, 0.8, 0.3, h, {0.1, 1.8, 3.2});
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
