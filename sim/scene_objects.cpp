#include "sim/scene_objects.h"

#include <cmath>

#include <Eigen/Geometry>

#include "sim/random.h"

namespace vkp::sim {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector3f;

// Room-temperature surfaces sit a little above or below the air, as real ones do.
float room_temperature(const Scene& s, std::mt19937_64& g) { return static_cast<float>(s.ambient_k + uniform(g, -0.8, 0.6)); }

Vector3f jitter(const Vector3f& c, std::mt19937_64& g, double amount = 0.06) {
  Vector3f out = c;
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(std::clamp(c[i] + uniform(g, -amount, amount), 0.02, 0.98));
  return out;
}

int material(Scene& s, std::mt19937_64& g, const char* name, const Vector3f& rgb, Texture tex, float scale,
             float contrast, float ir, float temperature) {
  Material m;
  m.name = name;
  m.albedo = jitter(rgb, g);
  m.albedo2 = m.albedo * 0.6f;
  m.texture = tex;
  m.scale_m = scale;
  m.contrast = contrast;
  m.ir_reflectivity = ir;
  m.temperature_k = temperature;
  m.texture_seed = static_cast<uint32_t>(g());
  return s.add_material(m);
}

Vector3d on_floor(const Vector2d& c, double z) { return {c.x(), c.y(), z}; }

double yaw_of(const Vector2d& dir) { return std::atan2(dir.y(), dir.x()); }

Vector3f pick_colour(std::mt19937_64& g, std::initializer_list<Vector3f> palette) {
  return *(palette.begin() + uniform_int(g, 0, static_cast<int>(palette.size()) - 1));
}

// A point on the wall through `at`, `out` metres into the room and `along` metres along the wall.
Vector2d wall_point(const Vector2d& at, const Vector2d& inward, double out, double along) {
  const Vector2d tangent(-inward.y(), inward.x());
  return at + inward * out + tangent * along;
}

}  // namespace

void add_room(Scene& s, const Vector2d& lo, const Vector2d& hi, double ceiling, std::mt19937_64& g) {
  s.room_min = lo;
  s.room_max = hi;
  s.ceiling_m = ceiling;
  s.light = {(lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, ceiling - 0.05};
  const float t = room_temperature(s, g);
  const int floor = material(s, g, "floor", {0.55f, 0.5f, 0.45f}, Texture::kTiles, 0.06f, 0.3f, 0.5f, t - 1.0f);
  const int wall = material(s, g, "wall", {0.8f, 0.78f, 0.72f}, Texture::kNoise, 0.04f, 0.2f, 0.75f, t);
  const int ceil = material(s, g, "ceiling", {0.9f, 0.9f, 0.88f}, Texture::kNoise, 0.05f, 0.15f, 0.8f, t + 0.8f);
  s.floor_prim = s.add(make_plane({0, 0, 1}, 0), floor);
  s.add(make_plane({0, 0, -1}, ceiling), ceil);
  s.add(make_plane({1, 0, 0}, -lo.x()), wall);
  s.add(make_plane({-1, 0, 0}, hi.x()), wall);
  s.add(make_plane({0, 1, 0}, -lo.y()), wall);
  s.add(make_plane({0, -1, 0}, hi.y()), wall);
}

void add_door(Scene& s, const Vector2d& at, const Vector2d& inward, std::mt19937_64& g) {
  const int wood = material(s, g, "door", {0.5f, 0.33f, 0.2f}, Texture::kGrain, 0.03f, 0.3f, 0.55f,
                            room_temperature(s, g));
  const int frame = material(s, g, "door_frame", {0.85f, 0.85f, 0.85f}, Texture::kNoise, 0.03f, 0.1f, 0.7f,
                             room_temperature(s, g));
  const double yaw = yaw_of(inward) + M_PI / 2;  // the door's local x runs along the wall
  s.add(make_box(on_floor(wall_point(at, inward, 0.03, 0), 1.05), {0.5, 0.03, 1.05}, yaw), frame);
  s.add(make_box(on_floor(wall_point(at, inward, 0.045, 0), 1.01), {0.45, 0.02, 1.0}, yaw), wood);
}

void add_radiator(Scene& s, const Vector2d& at, const Vector2d& inward, std::mt19937_64& g) {
  const int hot = material(s, g, "radiator", {0.92f, 0.92f, 0.9f}, Texture::kStripes, 0.012f, 0.2f, 0.75f,
                           static_cast<float>(uniform(g, 321.0, 333.0)));
  s.materials[hot].albedo2 = s.materials[hot].albedo * 0.8f;
  const double yaw = yaw_of(inward) + M_PI / 2;
  s.add(make_box(on_floor(wall_point(at, inward, 0.07, 0), 0.45), {0.55, 0.05, 0.3}, yaw), hot);
}

void add_table(Scene& s, const Vector2d& c, double yaw, const Vector2d& size, std::mt19937_64& g) {
  const int top = material(s, g, "table", {0.7f, 0.55f, 0.38f}, Texture::kGrain, 0.04f, 0.3f, 0.6f,
                           room_temperature(s, g));
  const int leg = material(s, g, "table_leg", {0.25f, 0.25f, 0.27f}, Texture::kNoise, 0.02f, 0.1f, 0.3f,
                           room_temperature(s, g));
  s.add(make_box(on_floor(c, 0.735), {size.x() / 2, size.y() / 2, 0.015}, yaw), top);
  const Vector2d ax(std::cos(yaw), std::sin(yaw)), ay(-std::sin(yaw), std::cos(yaw));
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const Vector2d p = c + ax * (sx * (size.x() / 2 - 0.05)) + ay * (sy * (size.y() / 2 - 0.05));
      s.add(make_box(on_floor(p, 0.36), {0.022, 0.022, 0.36}, yaw), leg);
    }
}

void add_chair(Scene& s, const Vector2d& c, double yaw, std::mt19937_64& g) {
  const int seat = material(s, g, "chair", {0.2f, 0.28f, 0.45f}, Texture::kNoise, 0.01f, 0.25f, 0.45f,
                            room_temperature(s, g));
  const int leg = material(s, g, "chair_leg", {0.3f, 0.3f, 0.3f}, Texture::kNoise, 0.02f, 0.1f, 0.35f,
                           room_temperature(s, g));
  const Vector2d fwd(std::cos(yaw), std::sin(yaw)), side(-std::sin(yaw), std::cos(yaw));
  s.add(make_box(on_floor(c, 0.42), {0.22, 0.22, 0.025}, yaw), seat);
  s.add(make_box(on_floor(c - fwd * 0.21, 0.7), {0.02, 0.21, 0.22}, yaw), seat);
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      s.add(make_cylinder(on_floor(c + fwd * (0.18 * sx) + side * (0.18 * sy), 0),
                          on_floor(c + fwd * (0.18 * sx) + side * (0.18 * sy), 0.4), 0.015),
            leg);
}

void add_box(Scene& s, const Vector3d& base, const Vector3d& size, double yaw, std::mt19937_64& g) {
  const int card = material(s, g, "box", {0.62f, 0.48f, 0.3f}, Texture::kNoise, 0.02f, 0.3f, 0.6f,
                            room_temperature(s, g));
  s.add(make_box(base + Vector3d(0, 0, size.z() / 2), size / 2, yaw), card);
}

void add_pole(Scene& s, const Vector2d& c, double radius, double height, std::mt19937_64& g) {
  const int m = material(s, g, "pole", {0.6f, 0.6f, 0.62f}, Texture::kNoise, 0.02f, 0.2f, 0.5f,
                         room_temperature(s, g));
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, height), radius), m);
}

void add_plant(Scene& s, const Vector2d& c, std::mt19937_64& g) {
  const int pot = material(s, g, "pot", {0.55f, 0.3f, 0.2f}, Texture::kNoise, 0.02f, 0.15f, 0.5f,
                           room_temperature(s, g));
  // Leaves evaporate water: a little cooler than the room.
  const int leaves = material(s, g, "leaves", {0.2f, 0.45f, 0.18f}, Texture::kNoise, 0.015f, 0.6f, 0.7f,
                              room_temperature(s, g) - 1.0f);
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, 0.35), 0.17), pot);
  const int n = uniform_int(g, 3, 5);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n + uniform(g, -0.3, 0.3);
    const Vector3d centre(c.x() + 0.12 * std::cos(a), c.y() + 0.12 * std::sin(a), uniform(g, 0.6, 1.05));
    s.add(make_ellipsoid(centre, {uniform(g, 0.12, 0.2), uniform(g, 0.12, 0.2), uniform(g, 0.15, 0.3)}), leaves);
  }
}

void add_box_on_box(Scene& s, const Vector2d& c, double yaw, std::mt19937_64& g) {
  // Seed 002's human-shaped distractor: body-sized box with a head-sized box on top.
  const double h = uniform(g, 1.0, 1.25);
  add_box(s, on_floor(c, 0), {0.5, 0.38, h}, yaw, g);
  add_box(s, on_floor(c, h), {0.26, 0.24, 0.28}, yaw, g);
}

void add_coat_stand(Scene& s, const Vector2d& c, std::mt19937_64& g) {
  const int metal = material(s, g, "coat_stand", {0.3f, 0.25f, 0.2f}, Texture::kGrain, 0.02f, 0.2f, 0.4f,
                             room_temperature(s, g));
  const int coat = material(s, g, "coat", {0.3f, 0.3f, 0.35f}, Texture::kNoise, 0.01f, 0.4f, 0.5f,
                            room_temperature(s, g));
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, 0.03), 0.25), metal);
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, 1.8), 0.02), metal);
  s.add(make_ellipsoid(on_floor(c, 1.25), {0.22, 0.14, 0.42}), coat);
  s.add(make_ellipsoid(on_floor(c, 1.78), {0.13, 0.13, 0.07}), coat);  // a hat
}

void add_mannequin_column(Scene& s, const Vector2d& c, std::mt19937_64& g) {
  const int m = material(s, g, "column", {0.85f, 0.82f, 0.78f}, Texture::kNoise, 0.03f, 0.2f, 0.7f,
                         room_temperature(s, g));
  const double h = uniform(g, 1.4, 1.55);
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, h), 0.16), m);
  s.add(make_capsule(on_floor(c + Vector2d(-0.14, 0), h - 0.05), on_floor(c + Vector2d(0.14, 0), h - 0.05), 0.07), m);
  s.add(make_ellipsoid(on_floor(c, h + 0.17), {0.09, 0.1, 0.12}), m);
}

void add_monitor(Scene& s, const Vector3d& base, double yaw, std::mt19937_64& g) {
  // A glossy black screen sends the IR pattern away specularly: little diffuse return.
  const int screen = material(s, g, "monitor", {0.08f, 0.08f, 0.1f}, Texture::kNoise, 0.01f, 0.2f, 0.06f,
                              static_cast<float>(uniform(g, 307.0, 312.0)));
  const int stand = material(s, g, "monitor_stand", {0.15f, 0.15f, 0.15f}, Texture::kNoise, 0.02f, 0.1f, 0.2f,
                             room_temperature(s, g) + 2.0f);
  s.add(make_box(base + Vector3d(0, 0, 0.1), {0.06, 0.06, 0.1}, yaw), stand);
  s.add(make_box(base + Vector3d(0, 0, 0.38), {0.04, 0.28, 0.18}, yaw), screen);
}

void add_lamp(Scene& s, const Vector2d& c, std::mt19937_64& g) {
  const int metal = material(s, g, "lamp", {0.2f, 0.2f, 0.2f}, Texture::kNoise, 0.02f, 0.1f, 0.3f,
                             room_temperature(s, g) + 1.0f);
  const int shade = material(s, g, "lamp_shade", {0.95f, 0.9f, 0.75f}, Texture::kNoise, 0.02f, 0.1f, 0.8f,
                             static_cast<float>(uniform(g, 310.0, 318.0)));
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, 0.03), 0.15), metal);
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, 1.45), 0.012), metal);
  s.add(make_cylinder(on_floor(c, 1.4), on_floor(c, 1.65), 0.19), shade);
}

void add_partition(Scene& s, const Vector2d& c, double yaw, std::mt19937_64& g) {
  // Free-standing office screens: a fabric panel 0.8-1.6 m wide and 1.5-1.9 m high, 4-6 cm thick,
  // on two flat feet that leave a gap of a few centimetres under it.
  const int fabric = material(s, g, "partition", pick_colour(g, {{0.45f, 0.5f, 0.55f}, {0.6f, 0.55f, 0.45f},
                                                                {0.3f, 0.35f, 0.45f}, {0.7f, 0.7f, 0.68f}}),
                              Texture::kNoise, 0.01f, 0.3f, static_cast<float>(uniform(g, 0.35, 0.7)),
                              room_temperature(s, g));
  const int foot = material(s, g, "partition_foot", {0.25f, 0.25f, 0.27f}, Texture::kNoise, 0.02f, 0.1f, 0.3f,
                            room_temperature(s, g));
  const double w = uniform(g, 0.8, 1.6), h = uniform(g, 1.5, 1.9), t = uniform(g, 0.02, 0.03), gap = uniform(g, 0.03, 0.12);
  s.add(make_box(on_floor(c, gap + (h - gap) / 2), {w / 2, t, (h - gap) / 2}, yaw), fabric);
  const Vector2d along(std::cos(yaw), std::sin(yaw));
  for (int side : {-1, 1})
    s.add(make_box(on_floor(c + along * (side * (w / 2 - 0.1)), gap / 2 + 0.01), {0.03, 0.2, gap / 2 + 0.01}, yaw), foot);
}

void add_door_ajar(Scene& s, const Vector2d& at, const Vector2d& inward, std::mt19937_64& g) {
  const int wood = material(s, g, "door", {0.5f, 0.33f, 0.2f}, Texture::kGrain, 0.03f, 0.3f, 0.55f,
                            room_temperature(s, g));
  const int frame = material(s, g, "door_frame", {0.85f, 0.85f, 0.85f}, Texture::kNoise, 0.03f, 0.1f, 0.7f,
                             room_temperature(s, g));
  const double wall_yaw = yaw_of(inward) + M_PI / 2;  // along the wall
  s.add(make_box(on_floor(wall_point(at, inward, 0.01, 0), 1.05), {0.5, 0.01, 1.05}, wall_yaw), frame);
  // The leaf turns about its hinge at one side of the frame, 40-100° into the room.
  const double side = chance(g, 0.5) ? 1 : -1, open = uniform(g, 40.0, 100.0) * M_PI / 180;
  const Vector2d hinge = wall_point(at, inward, 0.02, side * 0.45);
  const Vector2d tangent(-inward.y(), inward.x());
  const Vector2d leaf_dir = -side * std::cos(open) * tangent + std::sin(open) * inward;
  s.add(make_box(on_floor(hinge + leaf_dir * 0.45, 1.0), {0.45, 0.02, 1.0}, yaw_of(leaf_dir)), wood);
}

void add_tv_stand(Scene& s, const Vector2d& c, double yaw, std::mt19937_64& g) {
  // A screen on a rolling stand, its top at head height: 1.0-1.4 m wide, 16:9.
  const int screen = material(s, g, "tv", {0.05f, 0.05f, 0.06f}, Texture::kNoise, 0.01f, 0.1f, 0.08f,
                              static_cast<float>(uniform(g, 303.0, 308.0)));
  const int metal = material(s, g, "tv_stand", {0.2f, 0.2f, 0.22f}, Texture::kNoise, 0.02f, 0.1f, 0.35f,
                             room_temperature(s, g));
  const double w = uniform(g, 1.0, 1.4), h = w * 9 / 16, centre = uniform(g, 1.15, 1.45);
  const Vector2d facing(std::cos(yaw), std::sin(yaw));
  s.add(make_box(on_floor(c, 0.03), {0.35, 0.3, 0.03}, yaw), metal);
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, centre), 0.04), metal);
  s.add(make_box(on_floor(c + 0.06 * facing, centre), {0.04, w / 2, h / 2}, yaw), screen);
}

void add_robot(Scene& s, const Vector2d& c, double yaw, std::mt19937_64& g) {
  // Service robots of human size (Maggie, PR2-like, Pepper-like): a wide base, a body 1.2-1.6 m
  // tall in all, a head on a short neck, sometimes arms.
  const int shell = material(s, g, "robot", pick_colour(g, {{0.9f, 0.9f, 0.88f}, {0.2f, 0.2f, 0.22f},
                                                           {0.75f, 0.75f, 0.78f}}),
                             Texture::kNoise, 0.03f, 0.1f, static_cast<float>(uniform(g, 0.3, 0.8)),
                             room_temperature(s, g) + 1.5f);
  const int dark = material(s, g, "robot_trim", {0.1f, 0.1f, 0.12f}, Texture::kNoise, 0.02f, 0.1f, 0.2f,
                            room_temperature(s, g) + 2.0f);
  const double total = uniform(g, 1.2, 1.6), head_r = uniform(g, 0.11, 0.16), neck = uniform(g, 0.04, 0.1);
  const double base_r = uniform(g, 0.25, 0.35), base_h = uniform(g, 0.15, 0.35);
  const double top = total - 2 * head_r - neck;
  s.add(make_cylinder(on_floor(c, 0), on_floor(c, base_h), base_r), dark);
  const bool boxy = chance(g, 0.4);
  const double body_r = uniform(g, 0.16, 0.24);
  if (boxy) {
    s.add(make_box(on_floor(c, (base_h + top) / 2), {body_r, body_r * 0.8, (top - base_h) / 2}, yaw), shell);
  } else {
    s.add(make_cylinder(on_floor(c, base_h), on_floor(c, top - body_r * 0.5), body_r * uniform(g, 1.0, 1.3)), shell);
    s.add(make_ellipsoid(on_floor(c, top - body_r * 0.5), {body_r, body_r, body_r * 0.5}), shell);
  }
  s.add(make_cylinder(on_floor(c, top - 0.02), on_floor(c, top + neck + 0.02), 0.05), dark);
  s.add(make_ellipsoid(on_floor(c, top + neck + head_r), {head_r * uniform(g, 0.9, 1.15), head_r, head_r}), shell);
  if (chance(g, 0.5)) {
    const Vector2d side(-std::sin(yaw), std::cos(yaw));
    for (int k : {-1, 1}) {
      const Vector2d at = c + side * (k * (body_r + 0.05));
      s.add(make_capsule(on_floor(at, top - 0.08), on_floor(at, top - uniform(g, 0.35, 0.55)), 0.04), shell);
    }
  }
}

void add_wall_block(Scene& s, const Vector2d& c, double yaw, double width, double depth, double height,
                    std::mt19937_64& g) {
  const int m = material(s, g, "wall_block", pick_colour(g, {{0.8f, 0.78f, 0.72f}, {0.7f, 0.72f, 0.75f},
                                                           {0.55f, 0.45f, 0.35f}}),
                         Texture::kNoise, 0.04f, 0.2f, static_cast<float>(uniform(g, 0.5, 0.8)), room_temperature(s, g));
  s.add(make_box(on_floor(c, height / 2), {width / 2, depth / 2, height / 2}, yaw), m);
}

void add_office_chair(Scene& s, const Vector2d& c, double yaw, std::mt19937_64& g) {
  const int seat = material(s, g, "office_chair", pick_colour(g, {{0.08f, 0.08f, 0.1f}, {0.2f, 0.25f, 0.4f},
                                                                 {0.4f, 0.1f, 0.1f}, {0.35f, 0.35f, 0.35f}}),
                            Texture::kNoise, 0.008f, 0.3f, static_cast<float>(uniform(g, 0.1, 0.45)),
                            room_temperature(s, g));
  const int metal = material(s, g, "office_chair_base", {0.2f, 0.2f, 0.2f}, Texture::kNoise, 0.02f, 0.1f, 0.3f,
                             room_temperature(s, g));
  const Vector2d fwd(std::cos(yaw), std::sin(yaw));
  for (int k = 0; k < 5; ++k) {  // five-star base on castors
    const double a = yaw + 2 * M_PI * k / 5;
    const Vector2d arm(std::cos(a), std::sin(a));
    s.add(make_capsule(on_floor(c, 0.08), on_floor(c + 0.3 * arm, 0.06), 0.02), metal);
    s.add(make_ellipsoid(on_floor(c + 0.3 * arm, 0.03), {0.03, 0.03, 0.03}), metal);
  }
  const double seat_h = uniform(g, 0.42, 0.52), back_top = seat_h + uniform(g, 0.45, 0.75);
  s.add(make_cylinder(on_floor(c, 0.08), on_floor(c, seat_h - 0.04), 0.025), metal);
  s.add(make_box(on_floor(c, seat_h), {0.25, 0.25, 0.05}, yaw), seat);
  const double back_mid = (seat_h + 0.1 + back_top) / 2;
  s.add(make_ellipsoid(on_floor(c - 0.24 * fwd, back_mid), {0.05, 0.23, (back_top - seat_h - 0.1) / 2 + 0.04},
                       Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix()),
        seat);
  s.add(make_box(on_floor(c - 0.24 * fwd, seat_h + 0.06), {0.02, 0.04, 0.08}, yaw), metal);
}

}  // namespace vkp::sim
