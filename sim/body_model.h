// An articulated person: head, hair, neck, chest, abdomen, pelvis, upper arms, forearms, hands,
// thighs, shins and feet as ellipsoids and capsules, posed by a few joint angles (hip and
// shoulder pitch, shoulder abduction, knee and elbow flexion). Proportions are those of an adult
// 1.75 m tall, scaled by height; widths and limb radii scale with build. What people wear changes
// the depth silhouette: long hair down the back, a bun, a coat that hides the legs to the knees, a
// backpack, a bag in the hand; these are part of the body. A box carried in both hands is not.
#pragma once
#include <random>
#include <string>

#include <Eigen/Core>

#include "sim/scene.h"

namespace vkp::sim {

enum class HairStyle { kShort, kLong, kBun };

struct BodyShape {
  double height = 1.75;  // standing height, top of the head above the floor
  double build = 1.0;    // width factor, 0.85 (slim) .. 1.25 (broad)
  Eigen::Vector3f skin, hair, shirt, shirt2, trousers, shoes, coat;  // RGB 0..1
  float hair_ir = 0.3f;  // near-IR reflectivity: dark hair returns little of the Kinect's pattern
  HairStyle hair_style = HairStyle::kShort;
  double hair_length = 0;  // long hair: how far below the chin it falls (m, at 1.75 m)
  bool striped_shirt = false;
  bool short_sleeves = false;
  bool coat_on = false;    // a coat to the knees over the shirt
  bool backpack = false;
  // Surface temperatures (K): skin 33-35 °C, clothing 26-31 °C over a 37 °C body.
  float skin_k = 307.0f, hair_k = 303.0f, shirt_k = 302.0f, trousers_k = 301.0f, shoes_k = 297.0f;
  uint32_t texture_seed = 0;
};

enum class Activity { kStand, kWalk, kArmsOut, kSit, kPhone, kWave };

struct BodyState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // on the floor, world x-y (for kSit: the hips)
  double heading = 0;                                  // radians, world yaw the body faces
  Activity activity = Activity::kStand;
  double phase = 0;        // walking cycle, radians
  bool carrying = false;   // holds a box in front with both hands
  bool bag = false;        // a bag hanging from the right hand (not with a box, a phone or a wave)
};

BodyShape random_body(std::mt19937_64& g);

// Appends the body (owner = index of the PersonInstance it belongs to) and, when carrying, the
// box it holds (part of the scene, not of the body). Returns the body's primitives and extent.
struct BodyPrims {
  int first = 0, end = 0;
  Aabb extent;
};
BodyPrims add_body(Scene& scene, const BodyShape& shape, const BodyState& state, int owner);

}  // namespace vkp::sim
