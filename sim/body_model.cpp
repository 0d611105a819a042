#include "sim/body_model.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/random.h"

namespace vkp::sim {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

// Joint angles (radians) of one pose; positive pitch swings a limb forward.
struct Joints {
  std::array<double, 2> hip_pitch{0, 0}, knee{0.03, 0.03};             // left, right
  std::array<double, 2> shoulder_pitch{0.05, 0.05}, abduction{0.08, 0.08}, elbow{0.1, 0.1};
};

Joints joints_for(const BodyState& s) {
  Joints j;
  switch (s.activity) {
    case Activity::kStand: break;
    case Activity::kWalk: {
      const double sw = std::sin(s.phase), cw = std::cos(s.phase);
      j.hip_pitch = {0.45 * sw, -0.45 * sw};
      // The knee bends while its leg swings forward.
      j.knee = {0.08 + 0.6 * std::max(0.0, cw), 0.08 + 0.6 * std::max(0.0, -cw)};
      j.shoulder_pitch = {-0.35 * sw, 0.35 * sw};
      j.elbow = {0.25, 0.25};
      break;
    }
    case Activity::kArmsOut:
      j.shoulder_pitch = {0, 0};
      j.abduction = {1.4, 1.4};
      j.elbow = {0, 0};
      break;
    case Activity::kSit:
      j.hip_pitch = {M_PI / 2, M_PI / 2};
      j.knee = {M_PI / 2, M_PI / 2};
      j.shoulder_pitch = {0.35, 0.35};
      j.elbow = {0.9, 0.9};
      break;
    case Activity::kPhone:  // right hand at the ear
      j.shoulder_pitch[1] = 0.5, j.abduction[1] = 0.05, j.elbow[1] = 2.4;
      break;
    case Activity::kWave:  // right arm raised above the shoulder
      j.shoulder_pitch[1] = 0.1, j.abduction[1] = 2.5, j.elbow[1] = 0.4;
      break;
  }
  if (s.carrying) {
    j.shoulder_pitch = {0.45, 0.45};
    j.abduction = {0.15, 0.15};
    j.elbow = {1.0, 1.0};
  }
  return j;
}

// Direction of a limb hanging down, abducted by b (outward, side sign) and then pitched by p.
Vector3d limb_dir(double pitch, double abduction, double side) {
  return {side * std::sin(abduction), std::cos(abduction) * std::sin(pitch), -std::cos(abduction) * std::cos(pitch)};
}

Vector3f pick(std::mt19937_64& g, std::initializer_list<Vector3f> palette) {
  const int i = uniform_int(g, 0, static_cast<int>(palette.size()) - 1);
  return *(palette.begin() + i);
}

Material body_material(const char* name, const Vector3f& rgb, float temperature, uint32_t seed, float ir) {
  Material m;
  m.name = name;
  m.albedo = rgb;
  m.albedo2 = rgb * 0.55f;
  m.texture = Texture::kNoise;
  m.scale_m = 0.012f;
  m.contrast = 0.35f;
  m.ir_reflectivity = ir;
  m.temperature_k = temperature;
  m.emissivity = 0.97f;
  m.texture_seed = seed;
  return m;
}

// Hair beyond the short cap: long hair falls behind the head and down the back to the shoulders
// or below; a bun sits at the back of the head. s scales heights, w (head width) the radii.
template <typename Add>
void add_hair(const BodyShape& b, double s, double w, Add add) {
  switch (b.hair_style) {
    case HairStyle::kShort: break;
    case HairStyle::kLong: {
      const double top = 1.66 * s, bottom = 1.5 * s - b.hair_length * s;
      add({0, -0.05 * s * w, (top + bottom) / 2}, Eigen::Vector3d(0.085 * s * w, 0.06 * s * w, (top - bottom) / 2));
      break;
    }
    case HairStyle::kBun: add({0, -0.1 * s * w, 1.68 * s}, Eigen::Vector3d(0.045, 0.045, 0.045) * s * w); break;
  }
}

}  // namespace

BodyShape random_body(std::mt19937_64& g) {
  BodyShape b;
  b.height = std::clamp(1.70 + 0.1 * gaussian(g), 1.45, 1.95);
  b.build = uniform(g, 0.85, 1.25);
  b.skin = pick(g, {{0.92f, 0.76f, 0.65f}, {0.8f, 0.6f, 0.48f}, {0.6f, 0.42f, 0.3f}, {0.38f, 0.25f, 0.18f}});
  b.hair = pick(g, {{0.1f, 0.08f, 0.06f}, {0.35f, 0.22f, 0.12f}, {0.75f, 0.6f, 0.35f}, {0.6f, 0.6f, 0.6f}});
  b.shirt = pick(g, {{0.8f, 0.1f, 0.1f}, {0.1f, 0.3f, 0.75f}, {0.15f, 0.55f, 0.2f}, {0.9f, 0.9f, 0.9f},
                     {0.1f, 0.1f, 0.12f}, {0.9f, 0.75f, 0.1f}, {0.5f, 0.2f, 0.55f}, {0.95f, 0.5f, 0.1f}});
  b.shirt2 = pick(g, {{0.95f, 0.95f, 0.95f}, {0.1f, 0.1f, 0.3f}, {0.2f, 0.2f, 0.2f}});
  b.trousers = pick(g, {{0.12f, 0.15f, 0.35f}, {0.15f, 0.15f, 0.15f}, {0.5f, 0.42f, 0.3f}, {0.35f, 0.35f, 0.38f}});
  b.shoes = pick(g, {{0.05f, 0.05f, 0.05f}, {0.35f, 0.2f, 0.1f}, {0.85f, 0.85f, 0.85f}});
  b.striped_shirt = chance(g, 0.3);
  b.short_sleeves = chance(g, 0.3);
  b.skin_k = static_cast<float>(uniform(g, 306.0, 308.2));
  b.hair_k = static_cast<float>(uniform(g, 301.5, 304.5));
  b.shirt_k = static_cast<float>(uniform(g, 299.5, 304.0));
  b.trousers_k = static_cast<float>(uniform(g, 299.0, 302.5));
  b.shoes_k = static_cast<float>(uniform(g, 296.0, 298.5));
  b.texture_seed = static_cast<uint32_t>(g());
  // What the body wears comes from a stream of its own, so that it takes no draws from g: the
  // people's sizes, plans and places stay what they were without it.
  std::mt19937_64 wear = make_rng(b.texture_seed, kWholeRun, Stream::kPeople);
  b.coat = pick(wear, {{0.12f, 0.12f, 0.14f}, {0.35f, 0.27f, 0.2f}, {0.2f, 0.25f, 0.35f}, {0.55f, 0.5f, 0.4f}});
  // Near-IR reflectance rises with the hair's lightness: black hair about 0.1, blond about 0.45.
  b.hair_ir = 0.08f + 0.5f * b.hair.mean();
  const double style = uniform01(wear);
  b.hair_style = style < 0.3 ? HairStyle::kLong : style < 0.4 ? HairStyle::kBun : HairStyle::kShort;
  b.hair_length = uniform(wear, 0.05, 0.3);
  b.coat_on = chance(wear, 0.2);
  b.backpack = chance(wear, 0.15);
  return b;
}

BodyPrims add_body(Scene& scene, const BodyShape& b, const BodyState& st, int owner) {
  const double s = b.height / 1.75, w = b.build, hw = 1.0 + 0.3 * (b.build - 1.0);
  const uint32_t seed = b.texture_seed;
  const int skin = scene.add_material(body_material("skin", b.skin, b.skin_k, seed, 0.55f));
  const int hair = scene.add_material(body_material("hair", b.hair, b.hair_k, seed + 1, b.hair_ir));
  Material shirt_m = body_material("shirt", b.shirt, b.shirt_k, seed + 2, 0.6f);
  if (b.striped_shirt) shirt_m.texture = Texture::kStripes, shirt_m.albedo2 = b.shirt2, shirt_m.scale_m = 0.01f;
  const int shirt = scene.add_material(shirt_m);
  const int trousers = scene.add_material(body_material("trousers", b.trousers, b.trousers_k, seed + 3, 0.5f));
  const int shoes = scene.add_material(body_material("shoes", b.shoes, b.shoes_k, seed + 4, 0.3f));

  const Joints j = joints_for(st);
  const double hip_z = 0.92 * s, thigh = 0.42 * s, shin = 0.42 * s, ankle_h = 0.08 * s;
  std::array<Vector3d, 2> hip, knee, ankle;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1 : 1;  // left leg at -x (the body's right is +x)
    hip[i] = {side * 0.09 * s * w, 0, hip_z};
    knee[i] = hip[i] + thigh * limb_dir(j.hip_pitch[i], 0, side);
    ankle[i] = knee[i] + shin * limb_dir(j.hip_pitch[i] - j.knee[i], 0, side);
  }
  // Lowest foot on the floor: gives the walking bob and the seated height for free.
  const double dz = ankle_h - std::min(ankle[0].z(), ankle[1].z());
  const Vector3d lift(0, 0, dz);

  const double c = std::cos(st.heading), sn = std::sin(st.heading);
  Eigen::Matrix3d R;
  R.col(0) = Vector3d(sn, -c, 0);  // body right
  R.col(1) = Vector3d(c, sn, 0);   // body forward
  R.col(2) = Vector3d(0, 0, 1);
  const Vector3d origin(st.position.x(), st.position.y(), 0);
  auto world = [&](const Vector3d& local) { return Vector3d(origin + R * (local + lift)); };

  const int first = static_cast<int>(scene.prims.size());
  auto ellipsoid = [&](const Vector3d& centre, const Vector3d& radii, int m) {
    scene.add(make_ellipsoid(world(centre), radii, R), m, owner);
  };
  auto capsule = [&](const Vector3d& p, const Vector3d& q, double r, int m) {
    scene.add(make_capsule(world(p), world(q), r), m, owner);
  };

  ellipsoid({0, 0, 1.635 * s}, Vector3d(0.075, 0.095, 0.115) * s * hw, skin);
  ellipsoid({0, -0.015 * s, 1.66 * s}, Vector3d(0.082, 0.1, 0.09) * s * hw, hair);
  add_hair(b, s, hw, [&](const Vector3d& c, const Vector3d& r) { ellipsoid(c, r, hair); });
  capsule({0, 0, 1.46 * s}, {0, 0, 1.54 * s}, 0.05 * s * hw, skin);
  const int coat = b.coat_on ? scene.add_material(body_material("coat_worn", b.coat, b.shirt_k - 1.5f, seed + 6, 0.45f)) : shirt;
  const double cw = b.coat_on ? w * 1.08 : w;  // a coat adds a layer over the shirt
  ellipsoid({0, 0, 1.3 * s}, Vector3d(0.175 * cw, 0.11 * cw, 0.18) * s, coat);
  ellipsoid({0, 0, 1.1 * s}, Vector3d(0.15 * cw, 0.1 * cw, 0.14) * s, coat);
  ellipsoid({0, 0, 0.95 * s}, Vector3d(0.165 * w, 0.11 * w, 0.11) * s, trousers);
  if (b.coat_on && st.activity != Activity::kSit) {  // the coat's skirt hangs from the waist to the knees, over the thighs
    const double knee_z = std::min(knee[0].z(), knee[1].z());
    const double top = 1.0 * s, bottom = std::max(knee_z + 0.05 * s, 0.5 * s);
    ellipsoid({0, 0.02 * s * (j.hip_pitch[0] + j.hip_pitch[1]), (top + bottom) / 2},
              Vector3d(0.2 * w * s, 0.14 * w * s, (top - bottom) / 2 + 0.03 * s), coat);
  }
  if (b.backpack) {
    const int pack = scene.add_material(body_material("backpack", b.coat * 0.7f, b.shirt_k - 3.0f, seed + 7, 0.4f));
    scene.add(make_box(world({0, -(0.11 * w + 0.08) * s, 1.22 * s}), Vector3d(0.15 * w, 0.08, 0.21) * s,
                       st.heading - M_PI / 2),
              pack, owner);
  }
  std::array<Vector3d, 2> hand;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1 : 1;
    const Vector3d shoulder(side * 0.19 * s * w, 0, 1.42 * s);
    const Vector3d elbow = shoulder + 0.29 * s * limb_dir(j.shoulder_pitch[i], j.abduction[i], side);
    const Vector3d fore = limb_dir(j.shoulder_pitch[i] + j.elbow[i], j.abduction[i], side);
    const Vector3d wrist = elbow + 0.26 * s * fore;
    hand[i] = wrist + 0.08 * s * fore;
    capsule(shoulder, elbow, 0.045 * s * cw, coat);
    capsule(elbow, wrist, 0.037 * s * cw, b.coat_on ? coat : b.short_sleeves ? skin : shirt);
    capsule(wrist, wrist + 0.14 * s * fore, 0.034 * s, skin);
    capsule(hip[i], knee[i], 0.075 * s * w, trousers);
    capsule(knee[i], ankle[i], 0.055 * s * w, trousers);
    ellipsoid(ankle[i] + Vector3d(0, 0.05 * s, -0.035 * s), Vector3d(0.045 * w, 0.125, 0.045) * s, shoes);
  }
  if (st.bag && !st.carrying) {  // a bag hangs from the right hand, beside the thigh: part of the silhouette
    const int leather = scene.add_material(body_material("bag", b.coat * 0.8f, static_cast<float>(scene.ambient_k), seed + 8, 0.35f));
    scene.add(make_box(world(hand[1] + Vector3d(0.03, 0, -0.14 * s)), Vector3d(0.06, 0.17, 0.13) * s, st.heading - M_PI / 2),
              leather, owner);
  }
  BodyPrims out{first, static_cast<int>(scene.prims.size()), bounds(scene.prims[first])};
  for (int i = first; i < out.end; ++i) out.extent = merge(out.extent, bounds(scene.prims[i]));

  if (st.carrying) {
    Material card = body_material("carried_box", {0.62f, 0.48f, 0.3f}, static_cast<float>(scene.ambient_k), seed + 5, 0.6f);
    const int m = scene.add_material(card);
    const Vector3d centre = (hand[0] + hand[1]) / 2 + Vector3d(0, 0.1 * s, 0.06 * s);
    scene.add(make_box(world(centre), {0.17 * s * w, 0.13 * s, 0.12 * s}, st.heading - M_PI / 2), m);
  }
  return out;
}

}  // namespace vkp::sim
