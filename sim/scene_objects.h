// The things scenes are furnished with, each a handful of primitives standing on the floor
// (world frame, z up). Human-shaped distractors (box on box, coat stand, mannequin column) are at
// room temperature; warm distractors (radiator, monitor, lamp) are not human-shaped: together they
// are what seed 002's thermal fusion has to tell from people.
#pragma once
#include <random>

#include <Eigen/Core>

#include "sim/scene.h"

namespace vkp::sim {

// Floor, ceiling and four walls as inward-facing planes; sets scene.floor_prim and the room bounds.
void add_room(Scene& s, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double ceiling, std::mt19937_64& g);

// A door on the wall through `at` whose inward normal is `inward` (a unit axis vector).
void add_door(Scene& s, const Eigen::Vector2d& at, const Eigen::Vector2d& inward, std::mt19937_64& g);
// A radiator against that wall, warm (about 55 °C).
void add_radiator(Scene& s, const Eigen::Vector2d& at, const Eigen::Vector2d& inward, std::mt19937_64& g);

void add_table(Scene& s, const Eigen::Vector2d& c, double yaw, const Eigen::Vector2d& size, std::mt19937_64& g);
// A chair facing `yaw` (the direction a seated person looks); the seat is 0.44 m high.
void add_chair(Scene& s, const Eigen::Vector2d& c, double yaw, std::mt19937_64& g);
void add_box(Scene& s, const Eigen::Vector3d& base_centre, const Eigen::Vector3d& size, double yaw,
             std::mt19937_64& g);
void add_pole(Scene& s, const Eigen::Vector2d& c, double radius, double height, std::mt19937_64& g);
void add_plant(Scene& s, const Eigen::Vector2d& c, std::mt19937_64& g);

void add_box_on_box(Scene& s, const Eigen::Vector2d& c, double yaw, std::mt19937_64& g);
void add_coat_stand(Scene& s, const Eigen::Vector2d& c, std::mt19937_64& g);
void add_mannequin_column(Scene& s, const Eigen::Vector2d& c, std::mt19937_64& g);

// A monitor standing on a table top at height z (screen facing yaw), warm (about 36 °C).
void add_monitor(Scene& s, const Eigen::Vector3d& base, double yaw, std::mt19937_64& g);
// A floor lamp whose shade is warm (about 40 °C).
void add_lamp(Scene& s, const Eigen::Vector2d& c, std::mt19937_64& g);

// The negatives real rooms have, each about a person's height or width. `yaw` turns the object's
// face (a panel's or block's broad side, a screen, a robot's front) to world direction yaw.
// A free-standing partition screen: 0.8-1.6 m wide, 1.5-1.9 m high, a few centimetres thick.
void add_partition(Scene& s, const Eigen::Vector2d& c, double yaw, std::mt19937_64& g);
// A door in the wall through `at` standing open 40-100° into the room: a tall thin slab at an angle.
void add_door_ajar(Scene& s, const Eigen::Vector2d& at, const Eigen::Vector2d& inward, std::mt19937_64& g);
// A TV on a rolling stand, its screen at head height (1.15-1.45 m), dark and glossy.
void add_tv_stand(Scene& s, const Eigen::Vector2d& c, double yaw, std::mt19937_64& g);
// A human-sized service robot: base, cylindrical or boxy body, neck and head, 1.2-1.6 m in all.
void add_robot(Scene& s, const Eigen::Vector2d& c, double yaw, std::mt19937_64& g);
// A plain block of wall (a pillar, a wardrobe, a wall's return): flat faces that fill a window.
void add_wall_block(Scene& s, const Eigen::Vector2d& c, double yaw, double width, double depth, double height,
                    std::mt19937_64& g);
// A swivel chair: five-star base, column, seat and a high back, often dark fabric.
void add_office_chair(Scene& s, const Eigen::Vector2d& c, double yaw, std::mt19937_64& g);

}  // namespace vkp::sim
