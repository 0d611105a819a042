// One frame's world: the primitives, their materials and the people among them. The static part
// (room, furniture, distractors) is built once per run; each frame appends the people.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/materials.h"
#include "sim/primitives.h"

namespace vkp::sim {

struct PersonInstance {
  int id = 0;                 // stable across frames
  double height = 0;          // standing height, metres
  int first_prim = 0;         // the body's primitives are prims[first_prim, end_prim)
  int end_prim = 0;
  Aabb extent;                // world bounds of the body
  std::string pose;           // "front", "back", "side", "walking", "arms_out", "sitting", "carrying"
  double facing_deg = 0;      // 0..180: the angle between its heading and the way to the camera
};

struct Scene {
  std::vector<Material> materials;
  std::vector<Primitive> prims;
  std::vector<PersonInstance> people;
  int floor_prim = -1;
  double ambient_k = 294.0;  // air temperature: what surfaces reflect into the thermal camera
  Eigen::Vector3d light = {0, 0, 2.8};  // a ceiling light for shading colour and grey images
  Eigen::Vector2d room_min{0, 0}, room_max{0, 0};  // the floor area, world x-y
  double ceiling_m = 2.8;

  int add_material(const Material& m);
  int add(Primitive p, int material, int owner = -1);
};

}  // namespace vkp::sim
