// Camera geometry: pinhole projection with and without distortion, poses, the stereo relation,
// the floor frame, and the image boxes of 3D boxes and of windows standing on the floor.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <vkpeople/geometry.hpp>
#include "engine/geometry/projection.h"

namespace vkp {
namespace {

using Vec3 = Eigen::Vector3d;

const Intrinsics kKinect{525, 525, 319.5, 239.5, 640, 480};
// A plausible depth-camera calibration: barrel distortion with small tangential terms.
const Distortion kLens{-0.22, 0.08, 0.0012, -0.0007, -0.01};

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Pose p;
  p.rotation = Eigen::AngleAxisd(3.0 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
  p.translation = Vec3(u(rng), u(rng), u(rng)) * 2.0;
  return p;
}

// The plane of a camera `height` above the floor, looking down by tilt and rolled by roll (deg).
FloorPlane camera_over_floor(double height, double tilt_deg, double roll_deg) {
  // Up in the camera frame: level is -y; looking down by t tips it towards -z: (0, -cos t, -sin t).
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(roll_deg * M_PI / 180, Vec3::UnitZ()) *
                             Eigen::AngleAxisd(tilt_deg * M_PI / 180, Vec3::UnitX())).toRotationMatrix();
  FloorPlane g;
  g.coeffs << r * Vec3(0, -1, 0), height;
  return g;
}

TEST(Geometry, ProjectBackProjectRoundTripWithoutDistortion) {
  const PinholeCamera cam(kKinect);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 640), v(0, 480), z(0.3, 9);
  for (int i = 0; i < 1000; ++i) {
    const double pu = u(rng), pv = v(rng), pz = z(rng);
    const Vec3 p = cam.back_project(pu, pv, pz);
    EXPECT_DOUBLE_EQ(p.z(), pz);
    const auto px = cam.project(p);
    ASSERT_TRUE(px);
    EXPECT_NEAR(px->x(), pu, 1e-9);
    EXPECT_NEAR(px->y(), pv, 1e-9);
  }
  EXPECT_NEAR(cam.back_project(319.5 + 525, 239.5, 2).x(), 2.0, 1e-12);  // one focal length right at z = 2
}

TEST(Geometry, ProjectBackProjectRoundTripWithDistortion) {
  const PinholeCamera cam(kKinect, kLens);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 640), v(0, 480), z(0.3, 9);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const double pu = u(rng), pv = v(rng), pz = z(rng);
    const auto px = cam.project(cam.back_project(pu, pv, pz));
    ASSERT_TRUE(px);
    worst = std::max({worst, std::abs(px->x() - pu), std::abs(px->y() - pv)});
  }
  EXPECT_LT(worst, 1e-4) << "pixels";
  // The corners move most; the distortion really acts there (otherwise the test proves nothing).
  const Vec3 corner = cam.back_project(0, 0, 1);
  EXPECT_GT((corner - PinholeCamera(kKinect).back_project(0, 0, 1)).norm(), 0.02);
  const auto back = cam.project(corner);
  EXPECT_NEAR(back->x(), 0, 1e-4);
  EXPECT_NEAR(back->y(), 0, 1e-4);
}

TEST(Geometry, NothingBehindTheCameraProjects) {
  const PinholeCamera cam(kKinect, kLens);
  EXPECT_FALSE(cam.project(Vec3(0.1, 0.2, -1)));
  EXPECT_FALSE(cam.project(Vec3(0.1, 0.2, 0)));
}

TEST(Geometry, PoseInverseAndCompose) {
  std::mt19937 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const Vec3 p = Vec3::Random();
    EXPECT_LT((a.inverse().apply(a.apply(p)) - p).norm(), 1e-12);
    EXPECT_LT((a.then(b).apply(p) - b.apply(a.apply(p))).norm(), 1e-12);
    const Pose id = a.then(a.inverse());
    EXPECT_LT((id.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT(id.translation.norm(), 1e-12);
    EXPECT_LT((a.then(b).inverse().apply(p) - a.inverse().apply(b.inverse().apply(p))).norm(), 1e-12);
  }
}

TEST(Geometry, StereoDisparityDepthRoundTrip) {
  const StereoRig rig{PinholeCamera(kKinect), 0.12};
  EXPECT_DOUBLE_EQ(rig.depth_from_disparity(12.6), 525 * 0.12 / 12.6);  // z = fx * B / d
  for (double d = 0.25; d < 128; d *= 1.7) EXPECT_NEAR(rig.disparity_from_depth(rig.depth_from_disparity(d)), d, 1e-9);
  for (double z = 0.4; z < 20; z *= 1.5) EXPECT_NEAR(rig.depth_from_disparity(rig.disparity_from_depth(z)), z, 1e-9);
  EXPECT_EQ(rig.depth_from_disparity(0), 0);  // no match = no depth
  EXPECT_EQ(rig.disparity_from_depth(-1), 0);
}

TEST(Geometry, FloorFrameIsRightHandedWithHeightAsZ) {
  for (const FloorPlane& g : {camera_over_floor(1.27, 0, 0), camera_over_floor(2.5, 30, 4),
                               camera_over_floor(0.8, -10, -5), camera_over_floor(3, 90, 0)}) {
    const Pose f = floor_to_camera(g);
    EXPECT_LT((f.rotation.transpose() * f.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(f.rotation.determinant(), 1, 1e-12);
    EXPECT_LT((f.inverse().apply(Vec3::Zero()) - Vec3(0, 0, g.camera_height())).norm(), 1e-12);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int i = 0; i < 20; ++i) {
      const Vec3 q(u(rng), u(rng), u(rng));
      EXPECT_NEAR(g.height_of(f.apply(q)), q.z(), 1e-12);
    }
    // Forward along the floor is where the camera looks (or image up when it looks straight down).
    const Vec3 forward = f.rotation.col(1);
    EXPECT_GT(forward.z() + (std::abs(g.normal().z()) > 0.999 ? -forward.y() : 0.0), 0);
  }
}

TEST(Geometry, LevelWindowHasTheExpectedPixelSize) {
  // Level camera 1.27 m up; a 0.6 x 1.8 m window 3 m straight ahead: v = cy + f*y/z.
  const PinholeCamera cam(kKinect);
  const FloorPlane g = camera_over_floor(1.27, 0, 0);
  const auto box = project_window(cam, g, Vec3(0, 1.27, 3), 0.6, 1.8);
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->u, 319.5 - 525 * 0.3 / 3, 1e-9);
  EXPECT_NEAR(box->w, 525 * 0.6 / 3, 1e-9);
  EXPECT_NEAR(box->v, 239.5 + 525 * (1.27 - 1.8) / 3, 1e-9);
  EXPECT_NEAR(box->h, 525 * 1.8 / 3, 1e-9);
}

TEST(Geometry, WindowStandsUprightFacingTheCamera) {
  const FloorPlane g = camera_over_floor(2.5, 25, 3);
  const Pose f = floor_to_camera(g);
  for (const Vec3& q : {Vec3(0, 3, 0), Vec3(-1.5, 4, 0), Vec3(2, 2.5, 0.3)}) {
    const auto c = window_corners(g, f.apply(q), 0.6, 1.8);  // q.z = 0.3 is put on the floor
    EXPECT_NEAR(g.height_of(c[0]), 0, 1e-12);
    EXPECT_NEAR(g.height_of(c[1]), 0, 1e-12);
    EXPECT_NEAR(g.height_of(c[2]), 1.8, 1e-12);
    EXPECT_NEAR(g.height_of(c[3]), 1.8, 1e-12);
    EXPECT_NEAR((c[1] - c[0]).norm(), 0.6, 1e-12);
    // Its face normal is horizontal and points at the camera's foot.
    const Vec3 face = (c[1] - c[0]).cross(c[3] - c[0]).normalized();
    const Vec3 to_camera = (g.project(Vec3::Zero()) - g.project(f.apply(q))).normalized();
    EXPECT_NEAR(face.dot(g.normal()), 0, 1e-12);
    EXPECT_NEAR(face.dot(to_camera), 1, 1e-12);
  }
}

TEST(Geometry, FartherWindowIsSmallerAndStandsOnItsFloorPoint) {
  for (const auto& lens : {std::optional<Distortion>{}, std::optional<Distortion>{kLens}}) {
    const PinholeCamera cam(kKinect, lens);
    const FloorPlane g = camera_over_floor(1.8, 15, -4);
    const Pose f = floor_to_camera(g);
    std::optional<ImageBox> previous;
    for (double ahead = 2.5; ahead < 8; ahead += 0.5) {
      SCOPED_TRACE("ahead " + std::to_string(ahead) + (lens ? " distorted" : ""));
      const Vec3 p = f.apply(Vec3(0.4, ahead, 0));
      const auto box = project_window(cam, g, p, 0.6, 1.8);
      ASSERT_TRUE(box);
      if (previous) {
        EXPECT_LT(box->h, previous->h);
        EXPECT_LT(box->w, previous->w);
      }
      previous = box;
      // The floor point images on the window's bottom edge, between its two bottom corners, and
      // that edge is the box's bottom. A distorted lens bows the edge, so there the box's bottom
      // is the lowest point of the densely sampled edge image (the foot, its midpoint, on it).
      const auto c = window_corners(g, p, 0.6, 1.8);
      const Eigen::Vector2d foot = *cam.project(p), l = *cam.project(c[0]), r = *cam.project(c[1]);
      const Eigen::Vector2d along = (r - l).normalized();
      EXPECT_GT((foot - l).dot(along), 0);
      EXPECT_LT((foot - l).dot(along), (r - l).norm());
      EXPECT_GE(foot.y(), box->v);
      EXPECT_LE(foot.y(), box->v + box->h + 1e-9);
      if (!lens) {
        EXPECT_LT(std::abs(along.x() * (foot - l).y() - along.y() * (foot - l).x()), 1e-9);
        EXPECT_NEAR(std::max(l.y(), r.y()), box->v + box->h, 1e-9);
        continue;
      }
      double lowest = 0;
      for (int i = 0; i <= 1000; ++i) lowest = std::max(lowest, cam.project(c[0] + (c[1] - c[0]) * (i / 1000.0))->y());
      EXPECT_NEAR(lowest, box->v + box->h, 0.02);
      // Near the picture's bottom the bow is real (0.3 px), so sampling the edge matters there.
      if (ahead == 2.5) {
        EXPECT_GT(lowest, std::max(l.y(), r.y()) + 0.1);
      }
    }
  }
}

TEST(Geometry, WindowStraightAheadIsAThinFloorBox) {
  const PinholeCamera cam(kKinect, kLens);
  const FloorPlane g = camera_over_floor(2.2, 20, 0);
  const Pose f = floor_to_camera(g);
  const auto window = project_window(cam, g, f.apply(Vec3(0, 4, 0)), 0.6, 1.8);
  const auto box = project_box(cam, f, FloorBox{Vec3(-0.3, 4, 0), Vec3(0.3, 4, 1.8)});
  ASSERT_TRUE(window && box);
  EXPECT_NEAR(window->u, box->u, 1e-9);
  EXPECT_NEAR(window->v, box->v, 1e-9);
  EXPECT_NEAR(window->w, box->w, 1e-9);
  EXPECT_NEAR(window->h, box->h, 1e-9);
}

// The bounding box of densely sampled surface points in front of the near plane: what
// project_box must equal (up to clipping and sampling).
std::optional<ImageBox> brute_force_box(const PinholeCamera& cam, const Pose& f, const FloorBox& b) {
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  const int n = 60;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        if (i % n && j % n && k % n) continue;  // surface only
        const Vec3 q = b.min + (b.max - b.min).cwiseProduct(Vec3(i, j, k) / n);
        const Vec3 p = f.apply(q);
        if (p.z() < 0.011) continue;
        const auto px = cam.project(p);
        u0 = std::min(u0, px->x()), v0 = std::min(v0, px->y()), u1 = std::max(u1, px->x()), v1 = std::max(v1, px->y());
      }
  u0 = std::max(u0, 0.0), v0 = std::max(v0, 0.0), u1 = std::min(u1, 640.0), v1 = std::min(v1, 480.0);
  if (!(u1 > u0 && v1 > v0)) return std::nullopt;
  return ImageBox{u0, v0, u1 - u0, v1 - v0};
}

TEST(Geometry, BoxImageMatchesDenseSampling) {
  const FloorPlane g = camera_over_floor(1.5, 12, 3);
  const Pose f = floor_to_camera(g);
  const FloorBox boxes[] = {
      {Vec3(-0.5, 3, 0), Vec3(0.3, 3.6, 1.2)},     // in view
      {Vec3(1.0, 2.5, 0), Vec3(2.5, 3.0, 2.0)},    // cut by the right image edge
      {Vec3(-0.4, 2.0, 0.2), Vec3(0.4, 2.4, 0.75)}, // low, near
  };
  for (const auto& lens : {std::optional<Distortion>{}, std::optional<Distortion>{kLens}}) {
    const PinholeCamera cam(kKinect, lens);
    for (const FloorBox& b : boxes) {
      const auto ours = project_box(cam, f, b), dense = brute_force_box(cam, f, b);
      ASSERT_TRUE(ours && dense);
      const double tol = lens ? 0.5 : 1e-6;  // the dense grid itself samples edges at 1/60
      EXPECT_NEAR(ours->u, dense->u, tol);
      EXPECT_NEAR(ours->v, dense->v, tol);
      EXPECT_NEAR(ours->w, dense->w, tol);
      EXPECT_NEAR(ours->h, dense->h, tol);
    }
  }
}

TEST(Geometry, BoxBehindOrOutsideHasNoImage) {
  const PinholeCamera cam(kKinect);
  const FloorPlane g = camera_over_floor(1.5, 0, 0);
  const Pose f = floor_to_camera(g);
  EXPECT_FALSE(project_box(cam, f, FloorBox{Vec3(-0.5, -3, 0), Vec3(0.5, -2, 1.8)}));  // behind
  EXPECT_FALSE(project_box(cam, f, FloorBox{Vec3(-9, 2, 0), Vec3(-8, 3, 1.8)}));       // far left
  EXPECT_FALSE(project_box(cam, f, FloorBox{Vec3(-0.5, 2, 3), Vec3(0.5, 3, 4)}));      // above the view
  EXPECT_FALSE(project_window(cam, g, Vec3(0, 1.5, -2), 0.6, 1.8));
}

TEST(Geometry, BoxAroundTheCameraFillsTheImage) {
  // Straddles the camera: cut at the near plane, its image covers the whole picture.
  const PinholeCamera cam(kKinect, kLens);
  const Pose f = floor_to_camera(camera_over_floor(1.5, 0, 0));
  const auto b = project_box(cam, f, FloorBox{Vec3(-1, -1, 0), Vec3(1, 3, 2.5)});
  ASSERT_TRUE(b);
  EXPECT_EQ(b->u, 0);
  EXPECT_EQ(b->v, 0);
  EXPECT_EQ(b->w, 640);
  EXPECT_EQ(b->h, 480);
  // Half of it (x >= 0.2): only the right part of the image.
  const auto right = project_box(cam, f, FloorBox{Vec3(0.2, -1, 0), Vec3(1, 3, 2.5)});
  ASSERT_TRUE(right);
  EXPECT_GT(right->u, 319.5);
  EXPECT_EQ(right->u + right->w, 640);
}

}  // namespace
}  // namespace vkp
