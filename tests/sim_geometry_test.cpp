// The simulator's geometry: ray-primitive intersections, body proportions, visibility and truth
// boxes on hand-made scenes whose answers are known.
#include <cmath>

#include <gtest/gtest.h>

#include "sim/body_model.h"
#include "sim/primitives.h"
#include "sim/random.h"
#include "sim/renderer.h"
#include "sim/scenarios.h"
#include "sim/tof_model.h"
#include "sim/truth.h"

namespace vkp::sim {
namespace {

using Eigen::Vector3d;

const Ray kAlongX{{0, 0, 0}, {1, 0, 0}};

TEST(SimGeometry, RayHitsEachShapeAtItsNearSurface) {
  EXPECT_NEAR(intersect(make_plane({-1, 0, 0}, 5), kAlongX), 5.0, 1e-9);
  EXPECT_EQ(intersect(make_plane({1, 0, 0}, -5), kAlongX), kNoHit);  // seen from behind
  EXPECT_NEAR(intersect(make_box({3, 0, 0}, {0.5, 1, 1}, 0), kAlongX), 2.5, 1e-9);
  EXPECT_NEAR(intersect(make_box({3, 0, 0}, {0.5, 0.5, 1}, M_PI / 4), kAlongX), 3 - std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(intersect(make_ellipsoid({4, 0, 0}, {0.5, 2, 2}), kAlongX), 3.5, 1e-9);
  EXPECT_NEAR(intersect(make_capsule({2, 0, -1}, {2, 0, 1}, 0.25), kAlongX), 1.75, 1e-9);
  EXPECT_NEAR(intersect(make_capsule({2, 0, 0}, {3, 0, 0}, 0.25), kAlongX), 1.75, 1e-9);  // end cap
  EXPECT_NEAR(intersect(make_cylinder({2, 0, -1}, {2, 0, 1}, 0.25), kAlongX), 1.75, 1e-9);
  EXPECT_NEAR(intersect(make_cylinder({2, 0, 0}, {3, 0, 0}, 0.25), kAlongX), 2.0, 1e-9);  // flat cap
  EXPECT_EQ(intersect(make_cylinder({2, 0, 0.3}, {2, 0, 1}, 0.25), kAlongX), kNoHit);
  EXPECT_EQ(intersect(make_box({-3, 0, 0}, {0.5, 1, 1}, 0), kAlongX), kNoHit);  // behind
}

TEST(SimGeometry, NormalsPointOutwards) {
  const Primitive e = make_ellipsoid({4, 0, 0}, {0.5, 2, 2});
  EXPECT_TRUE(normal_at(e, {3.5, 0, 0}).isApprox(Vector3d(-1, 0, 0), 1e-9));
  const Primitive c = make_cylinder({2, 0, 0}, {3, 0, 0}, 0.25);
  EXPECT_TRUE(normal_at(c, {2, 0.1, 0}).isApprox(Vector3d(-1, 0, 0), 1e-9));
  EXPECT_TRUE(normal_at(c, {2.5, 0, 0.25}).isApprox(Vector3d(0, 0, 1), 1e-9));
  const Primitive b = make_box({3, 0, 0}, {0.5, 1, 1}, 0);
  EXPECT_TRUE(normal_at(b, {2.5, 0.2, 0.3}).isApprox(Vector3d(-1, 0, 0), 1e-9));
}

TEST(SimGeometry, StandingBodySpansItsHeightFromTheFloor) {
  std::mt19937_64 g = make_rng(7, 0, Stream::kPeople);
  for (int i = 0; i < 20; ++i) {
    const BodyShape shape = random_body(g);
    ASSERT_GE(shape.height, 1.45);
    ASSERT_LE(shape.height, 1.95);
    Scene scene;
    const BodyPrims b = add_body(scene, shape, BodyState{}, 0);
    EXPECT_NEAR(b.extent.hi.z(), shape.height, 0.01);
    EXPECT_NEAR(b.extent.lo.z(), 0.0, 0.01);
    // Heading 0 faces +x, so the body's width runs along world y.
    EXPECT_LT(b.extent.hi.y() - b.extent.lo.y(), 0.75);  // arms down: shoulder width and a bit
  }
}

TEST(SimGeometry, ArmsOutWidenAndSittingLowersTheBody) {
  std::mt19937_64 g = make_rng(3, 0, Stream::kPeople);
  const BodyShape shape = random_body(g);
  Scene scene;
  BodyState arms;
  arms.activity = Activity::kArmsOut;
  const BodyPrims a = add_body(scene, shape, arms, 0);
  EXPECT_GT(a.extent.hi.y() - a.extent.lo.y(), 0.8 * shape.height);  // arm span is about the height
  BodyState sit;
  sit.activity = Activity::kSit;
  const BodyPrims s = add_body(scene, shape, sit, 0);
  EXPECT_NEAR(s.extent.lo.z(), 0.0, 0.01);  // feet still on the floor
  EXPECT_LT(s.extent.hi.z(), shape.height - 0.3);
}

// What people wear changes the silhouette: long hair hangs behind the neck, a backpack sticks
// out at the back, a coat closes the gap between the thighs; waving lifts a hand above the head.
TEST(SimGeometry, HairClothesAndPosesChangeTheSilhouette) {
  std::mt19937_64 g = make_rng(4, 0, Stream::kPeople);
  BodyShape plain = random_body(g);
  plain.hair_style = HairStyle::kShort, plain.coat_on = false, plain.backpack = false;
  const double s = plain.height / 1.75;
  BodyState st;  // at the origin facing +x: the body's back is -x
  auto first_material = [&](const BodyShape& b, const BodyState& state, const Ray& ray) {
    Scene scene;
    add_body(scene, b, state, 0);
    double best = kNoHit;
    std::string name;
    for (const auto& p : scene.prims)
      if (const double t = intersect(p, ray); t < best) best = t, name = scene.materials[p.material].name;
    return name;
  };
  const Ray behind_neck{{-1, 0, 1.5 * s}, {1, 0, 0}};
  EXPECT_EQ(first_material(plain, st, behind_neck), "skin");
  BodyShape hair = plain;
  hair.hair_style = HairStyle::kLong;
  hair.hair_length = 0.2;
  EXPECT_EQ(first_material(hair, st, behind_neck), "hair");

  const Ray between_thighs{{1, 0, 0.7 * s}, {-1, 0, 0}};
  EXPECT_EQ(first_material(plain, st, between_thighs), "");
  BodyShape coat = plain;
  coat.coat_on = true;
  EXPECT_EQ(first_material(coat, st, between_thighs), "coat_worn");

  Scene scene;
  BodyShape pack = plain;
  pack.backpack = true;
  const double back_plain = add_body(scene, plain, st, 0).extent.lo.x();
  EXPECT_LT(add_body(scene, pack, st, 0).extent.lo.x(), back_plain - 0.1);

  BodyState wave = st;
  wave.activity = Activity::kWave;
  EXPECT_GT(add_body(scene, plain, wave, 0).extent.hi.z(), plain.height + 0.1);
  BodyState phone = st;
  phone.activity = Activity::kPhone;
  const BodyPrims p = add_body(scene, plain, phone, 0);
  double hand_top = 0;  // the hands are the capsules of radius 0.034·s
  for (int i = p.first; i < p.end; ++i)
    if (scene.prims[i].shape == Shape::kCapsule && std::abs(scene.prims[i].radius - 0.034 * s) < 1e-9)
      hand_top = std::max({hand_top, scene.prims[i].a.z(), scene.prims[i].b.z()});
  EXPECT_GT(hand_top, 1.4 * s);  // at the head (1.52-1.75 s); hanging, a hand ends near 0.75 s
}

// A level camera 1 m up at the origin looking along +x, and a person 4 m ahead.
struct Stage {
  View view{{525, 525, 319.5, 239.5, 640, 480}, head_pose({0, 0, 1.0}, 0, 0)};
  Scene scene;
  BodyShape shape;

  explicit Stage(double person_x, double person_y) {
    std::mt19937_64 g = make_rng(11, 0, Stream::kPeople);
    shape = random_body(g);
    scene.add(make_plane({-1, 0, 0}, 10), scene.add_material({}));
    BodyState st;
    st.position = {person_x, person_y};
    st.heading = M_PI;  // facing the camera
    scene.people.push_back({});
    const BodyPrims b = add_body(scene, shape, st, 0);
    scene.people[0] = {5, shape.height, b.first, b.end, b.extent, "front"};
  }
};

TEST(SimGeometry, TruthOfAnUnoccludedPersonIsFullyVisibleWithItsCentre) {
  Stage st(4.0, 0.0);
  const GBuffer g = render(st.scene, st.view);
  const FrameDetections t = frame_truth(st.scene, g, g.depth, st.view, 0, "x");
  ASSERT_EQ(t.detections.size(), 1u);
  const Detection& d = t.detections[0];
  EXPECT_EQ(*d.id, 5);
  EXPECT_NEAR(*d.visible, 1.0, 1e-12);
  EXPECT_NEAR(d.center.z(), 4.0, 0.1);                   // camera z is world x
  EXPECT_NEAR(d.center.y(), 1.0 - st.shape.height / 2, 0.05);  // camera y is down
  EXPECT_NEAR(d.box.h, 525 * st.shape.height / 4.0, 525 * 0.3 / 4.0);
}

TEST(SimGeometry, HiddenPersonInViewIsKeptWithVisibleZeroAndOneOutsideIsDropped) {
  Stage hidden(4.0, 0.0);
  hidden.scene.add(make_box({2, 0, 1.2}, {0.05, 1.5, 1.2}, 0), hidden.scene.add_material({}));
  const GBuffer g = render(hidden.scene, hidden.view);
  const FrameDetections t = frame_truth(hidden.scene, g, g.depth, hidden.view, 0, "x");
  ASSERT_EQ(t.detections.size(), 1u);
  EXPECT_EQ(*t.detections[0].visible, 0.0);
  EXPECT_GT(t.detections[0].box.w, 0);

  Stage outside(4.0, 6.0);  // 56° off the axis of a 62° field of view
  const GBuffer g2 = render(outside.scene, outside.view);
  EXPECT_TRUE(frame_truth(outside.scene, g2, g2.depth, outside.view, 0, "x").detections.empty());
}

// Visible counts the pixels the sensor reads: a person beyond the ToF camera's 7.5 m range is in
// view but read nowhere, so visible 0 (don't care in evaluation) instead of a miss.
TEST(SimGeometry, PersonBeyondTheSensorsRangeIsKeptWithVisibleZero) {
  for (const double x : {4.0, 9.0}) {
    Stage st(x, 0.0);
    const GBuffer g = render(st.scene, st.view);
    std::mt19937_64 rng = make_rng(12, 0, Stream::kDepthNoise);
    const TofFrame tof = tof_measure(st.scene, g, st.view, TofParams{}, rng);
    const FrameDetections t = frame_truth(st.scene, g, tof.depth_m, st.view, 0, "x");
    ASSERT_EQ(t.detections.size(), 1u);
    EXPECT_NEAR(*frame_truth(st.scene, g, g.depth, st.view, 0, "x").detections[0].visible, 1.0, 1e-12);
    if (x > TofParams{}.max_range_m) {
      EXPECT_EQ(*t.detections[0].visible, 0.0) << "x = " << x;
    } else {
      EXPECT_GT(*t.detections[0].visible, 0.8) << "x = " << x;  // all but the flying pixels' edges
    }
  }
}

TEST(SimGeometry, HalfHiddenPersonIsAboutHalfVisible) {
  Stage st(4.0, 0.0);
  // A wall up to the camera's left half, 1 m ahead: hides the person's left (image) half.
  st.scene.add(make_box({1, 1.5, 1.5}, {0.05, 1.5, 1.5}, 0), st.scene.add_material({}));
  const GBuffer g = render(st.scene, st.view);
  const FrameDetections t = frame_truth(st.scene, g, g.depth, st.view, 0, "x");
  ASSERT_EQ(t.detections.size(), 1u);
  EXPECT_GT(*t.detections[0].visible, 0.3);
  EXPECT_LT(*t.detections[0].visible, 0.7);
}

}  // namespace
}  // namespace vkp::sim
