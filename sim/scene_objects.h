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

}  // namespace vkp::sim
