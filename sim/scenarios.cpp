#include "sim/scenarios.h"

#include <algorithm>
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
  std::mt19937_64 g = make_rng(sensor_seed(s), kWholeRun, Stream::kMargin);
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

// The office's Kinect on a robot at the room's short wall, looking along it.
void place_robot_head(Scenario& s, std::mt19937_64& rig) {
  place_head(s, {0.4, 3.0 + uniform(rig, -0.4, 0.4), uniform(rig, 0.8, 1.2)}, uniform(rig, -0.12, 0.12),
             uniform(rig, 0.0, 12.0) * kDeg);
}

// Two Kinects high in opposite corners of the office, each tilted down across the room towards
// the middle of the walk area: each sees most of the room, the other one the part below it.
void place_corner_cameras(Scenario& s, std::mt19937_64& rig) {
  const Vector2d corners[2] = {{0.15, 5.85}, {7.85, 0.15}};
  const Vector2d aim(4.5, 3.05);
  for (int k = 0; k < 2; ++k) {
    const double height = uniform(rig, 2.2, 2.6);
    const double tilt = uniform(rig, 18.0, 24.0) * kDeg;
    const Vector2d to = aim - corners[k];
    const double yaw = std::atan2(to.y(), to.x()) + uniform(rig, -0.08, 0.08);
    const Vector3d at(corners[k].x(), corners[k].y(), height);
    if (k == 0) {
      place_head(s, at, yaw, tilt);
    } else {
      CameraSetup other;
      other.depth = s.setup.depth;
      other.camera_to_world = head_pose(at, yaw, tilt);
      s.more_cameras.push_back(other);
    }
  }
  s.cameras = 1 + static_cast<int>(s.more_cameras.size());
}

// The spots of `spots` farther than `clear` metres from every camera of the scenario.
std::vector<Spot> away_from_cameras(const Scenario& s, std::vector<Spot> spots, double clear) {
  std::vector<Vector2d> cameras = {s.setup.camera_to_world->translation.head<2>()};
  for (const CameraSetup& c : s.more_cameras) cameras.push_back(c.camera_to_world->translation.head<2>());
  std::erase_if(spots, [&](const Spot& spot) {
    const Vector2d mid = (spot.lo + spot.hi) / 2;
    return std::any_of(cameras.begin(), cameras.end(), [&](const Vector2d& c) { return (mid - c).norm() < clear; });
  });
  return spots;
}

// How the office's variants differ: where the cameras are, whether a wall may stand close in
// front of camera 0 (a robot's view, not a corner's), and how far from the cameras the
// negatives must stand (0: anywhere; cameras high in a corner see over the walk area only
// when nothing tall stands just below them).
struct OfficeVariant {
  void (*place)(Scenario&, std::mt19937_64& rig) = place_robot_head;
  bool near_wall = true;
  double negatives_clear_of_cameras = 0;
};

void build_office_with(Scenario& s, const OfficeVariant& variant) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  std::mt19937_64 rig = make_rng(s.seed, kWholeRun, Stream::kRig);
  s.setup.depth = PinholeCamera(kinect_intrinsics());
  variant.place(s, rig);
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
  const std::vector<Spot> spots = {{{2.2, 1.3}, {2.9, 1.45}}, {{5.4, 1.25}, {6.9, 1.5}}, {{2.8, 4.65}, {4.6, 5.0}},
                                   {{7.2, 2.0}, {7.5, 2.5}},  {{1.0, 0.5}, {1.6, 1.2}},  {{1.0, 4.8}, {1.6, 5.5}}};
  scatter_negatives(s, away_from_cameras(s, spots, variant.negatives_clear_of_cameras), uniform_int(g, 2, 4));
  if (chance(g, 0.3) && variant.near_wall) add_near_wall(s, g);
  Habits h;
  h.sit_probability = 0.3;
  populate(s, 3, 4.0, 0.2, h, {0.15, 1.2, 2.4});
}

void build_office(Scenario& s) { build_office_with(s, OfficeVariant{}); }

// Ramanujan's approximation, within 0.01% for these shapes.
double ellipse_perimeter(double a, double b) { return M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b))); }

// By how much the robot's path keeps clear of everything but the people, metres: 0.45 m from the
// furniture's floor footprints and 0.65 m from the seats' hips (seated people cannot step aside;
// their backs lean 0.2 m behind the hips); negative where it comes nearer.
double path_margin(const RobotPath& p, const Scenario& s) {
  constexpr double kFurniture = 0.45, kSeat = 0.65;
  double margin = path_clearance(p, s.scene) - kFurniture;
  for (const Seat& seat : s.layout.seats) margin = std::min(margin, path_distance(p, seat.hips) - kSeat);
  return margin;
}

// The first (largest, most central) of a few ellipses through the walk area that keeps clear of
// the furniture, the pole and the seats; the one with the most margin when none does.
RobotPath clear_ellipse(const Scenario& s) {
  RobotPath best;
  double best_margin = -1e9;
  for (double radius_x : {2.4, 2.1, 1.8, 1.5, 1.2})
    for (double radius_y : {1.05, 0.85, 0.65})
      for (double centre_x : {4.5, 4.0, 5.0, 3.5})
        for (double centre_y : {3.0, 2.8, 3.2}) {
          if (radius_x > 2.5 * radius_y) continue;  // the turns at the ends keep a radius b²/a >= 0.26 m
          RobotPath p;
          p.centre = {centre_x, centre_y};
          p.radius_x = radius_x;
          p.radius_y = radius_y;
          const double margin = path_margin(p, s);
          if (margin >= 0) return p;
          if (margin > best_margin) best = p, best_margin = margin;
        }
  return best;
}

// The office's robot drives round the room at walking pace, at the height and tilt office drew,
// on an ellipse clear of the furniture and the seats; the people are office's, and step round it
// (person_at).
void drive_round_the_room(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kPath);
  const Pose& mount = *s.setup.camera_to_world;
  RobotPath p = clear_ellipse(s);
  p.height = mount.translation.z();
  p.tilt = std::asin(-mount.rotation(2, 2));  // the optical axis' z is -sin(tilt)
  p.phase = uniform(g, 0.0, 2 * M_PI);
  const double speed = uniform(g, 0.6, 0.9);  // mean over a lap, m/s
  const double direction = chance(g, 0.5) ? 1.0 : -1.0;
  p.rate = direction * 2 * M_PI * speed / ellipse_perimeter(p.radius_x, p.radius_y);
  s.path = p;
  s.setup.camera_to_world = camera_pose(s, 0);
  s.layout.camera = path_position(p, 0);
  s.layout.camera_yaw = path_heading(p, 0);
}

void build_office_moving(Scenario& s) {
  build_office(s);
  drive_round_the_room(s);
}

void build_office_two_cameras(Scenario& s) { build_office_with(s, {place_corner_cameras, false, 2.5}); }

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

// Seed 002's robot: stereo at 1.375 m, k1 = f·B = 31887 mm·px at 320 px, i.e. 63.77 at 640, the
// thermal camera beside it; its 9 x 7 m room with a door.
void add_robot_head_and_room(Scenario& s, std::mt19937_64& g, std::mt19937_64& rig) {
  add_stereo(s, 531.4, 0.12);
  add_thermal(s, rig);
  place_head(s, {0.5, 3.5 + uniform(rig, -0.3, 0.3), 1.375 + uniform(rig, -0.1, 0.1)}, uniform(rig, -0.1, 0.1),
             uniform(rig, 0.0, 8.0) * kDeg);
  add_room(s.scene, {0, 0}, {9, 7}, 2.8, g);
  add_door(s.scene, {9, 2.0}, {-1, 0}, g);
}

void build_robot_thermal(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  std::mt19937_64 rig = make_rng(s.seed, kWholeRun, Stream::kRig);
  add_robot_head_and_room(s, g, rig);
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

// The robot-thermal head in its room with a few people about, and a marker board shown to it in
// several poses. The markers are placed geometrically (sim/calibration_board.h), not rendered: the
// frames show the room and its people, thermal_points.csv the board.
void build_thermal_calibration(Scenario& s) {
  std::mt19937_64 g = make_rng(s.seed, kWholeRun, Stream::kScene);
  std::mt19937_64 rig = make_rng(s.seed, kWholeRun, Stream::kRig);
  add_robot_head_and_room(s, g, rig);
  s.layout.walk_min = {2.0, 2.4};
  s.layout.walk_max = {7.6, 4.0};
  s.layout.entries = {{8.8, 2.0}};
  populate(s, 3, 6.0, 0.0, Habits{});
  s.board = CalibrationBoardParams{};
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
      {"thermal-calibration",
       "the robot-thermal head shown a board of 4x5 warm markers in 12 poses at 1.5-4 m: DIR/thermal_points.csv "
       "for vkpeople calibrate stereo-thermal",
       build_thermal_calibration},
      {"crowd", "Kinect v1 2.2-3 m up over a hall with many overlapping people", build_crowd},
      {"office_moving",
       "office's Kinect on a robot driving round the room at 0.3-1.2 m/s: the camera pose changes every frame",
       build_office_moving},
      {"office_two_cameras",
       "two Kinects 2.2-2.6 m up in opposite corners of the office, overlapping views in one world frame "
       "(DIR/cam0, DIR/cam1, DIR/truth_world.json)",
       build_office_two_cameras},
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

double frame_time(const Scenario& s, int frame) { return frame / s.fps; }

std::optional<BodyState> person_at(const Scenario& s, const PersonPlan& plan, double t) {
  std::optional<BodyState> state = state_at(plan, t);
  if (state && s.path && state->activity != Activity::kSit)
    state->position = step_aside(state->position, path_position(*s.path, t), kRobotRoom);
  return state;
}

Pose camera_pose(const Scenario& s, int frame) {
  if (!s.path) return *s.setup.camera_to_world;
  const double t = frame_time(s, frame);
  const Eigen::Vector2d at = path_position(*s.path, t);
  return head_pose({at.x(), at.y(), s.path->height}, path_heading(*s.path, t), s.path->tilt);
}

View depth_view(const Scenario& s) { return {s.setup.depth.intrinsics(), *s.setup.camera_to_world}; }

View depth_view(const Scenario& s, int frame) { return {s.setup.depth.intrinsics(), camera_pose(s, frame)}; }

namespace {
View thermal_view_from(const Scenario& s, const Pose& camera_to_world) {
  require(s.setup.thermal.has_value(), "scenario " + s.name + " has no thermal camera");
  return {s.setup.thermal->camera.intrinsics(), s.setup.thermal->to_thermal.inverse().then(camera_to_world)};
}
}  // namespace

View thermal_view(const Scenario& s) { return thermal_view_from(s, *s.setup.camera_to_world); }

View thermal_view(const Scenario& s, int frame) { return thermal_view_from(s, camera_pose(s, frame)); }

uint64_t sensor_seed(const Scenario& s) {
  return s.camera == 0 ? s.seed : s.seed ^ (0x9e3779b97f4a7c15ull * static_cast<uint64_t>(s.camera));
}

Scenario camera_scenario(const Scenario& s, int k) {
  require(k >= 0 && k < s.cameras, "camera_scenario k: scenario " + s.name + " has " + std::to_string(s.cameras) +
                                       " cameras, asked for camera " + std::to_string(k));
  Scenario c = s;
  if (k > 0) c.setup = s.more_cameras.at(k - 1);
  c.more_cameras.clear();
  c.camera = k;
  const Pose& p = *c.setup.camera_to_world;
  c.layout.camera = p.translation.head<2>();
  c.layout.camera_yaw = std::atan2(p.rotation(1, 2), p.rotation(0, 2));
  if (c.depth_sensor == DepthSensor::kKinect && k > 0) add_registration_margin(c);
  return c;
}

}  // namespace vkp::sim
