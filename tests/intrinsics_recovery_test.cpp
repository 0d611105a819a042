// Recovering fx fy cx cy from an organized cloud: exact on synthetic projections, robust to
// holes and noise, refusing degenerate clouds, and right on the real five_people.pcd.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/geometry/intrinsics_recovery.h"
#include <vkpeople/io.hpp>
#include "tests/synthetic_cloud.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

void expect_recovery_error(const OrganizedCloud& c, const std::string& part) {
  try {
    recover_intrinsics(c);
    ADD_FAILURE() << "recovered intrinsics from a degenerate cloud";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(c.source), std::string::npos) << msg;
    EXPECT_NE(msg.find(part), std::string::npos) << "expected '" << part << "' in: " << msg;
  }
}

TEST(IntrinsicsRecovery, ExactOnSyntheticProjection) {
  const Intrinsics k{525, 520, 319.5, 239.5, 640, 480};
  const OrganizedCloud c = test::synthetic_cloud(k, false);
  const RecoveredIntrinsics r = recover_intrinsics(c);
  EXPECT_NEAR(r.camera.fx, 525, 1e-3);
  EXPECT_NEAR(r.camera.fy, 520, 1e-3);
  EXPECT_NEAR(r.camera.cx, 319.5, 1e-3);
  EXPECT_NEAR(r.camera.cy, 239.5, 1e-3);
  EXPECT_EQ(r.camera.width, 640);
  EXPECT_EQ(r.camera.height, 480);
  EXPECT_LT(r.rms_px, 1e-3);
  EXPECT_EQ(r.points, 640u * 480u - (640u * 480u + 3) / 7);  // every 7th point is a hole
}

TEST(IntrinsicsRecovery, ToleratesNoiseAndIgnoresInvalidPoints) {
  const Intrinsics k = test::small_camera();
  OrganizedCloud c = test::synthetic_cloud(k, false);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.0005f);
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    c.x[i] += noise(rng);
    c.y[i] += noise(rng);
  }
  // Points that must not enter the fit: behind the camera, at z = 0, infinite.
  c.z[0] = -1;
  c.z[1] = 0;
  c.x[2] = std::numeric_limits<float>::infinity();
  const RecoveredIntrinsics r = recover_intrinsics(c);
  EXPECT_NEAR(r.camera.fx, k.fx, 0.5);
  EXPECT_NEAR(r.camera.fy, k.fy, 0.5);
  EXPECT_NEAR(r.camera.cx, k.cx, 0.5);
  EXPECT_NEAR(r.camera.cy, k.cy, 0.5);
  EXPECT_GT(r.rms_px, 0.0);
  EXPECT_LT(r.rms_px, 0.2);
}

TEST(IntrinsicsRecovery, RefusesTooFewPoints) {
  OrganizedCloud c = test::synthetic_cloud(test::small_camera(), false);
  c.source = "few.pcd";
  for (std::size_t i = 2; i < c.z.size(); ++i) c.z[i] = std::numeric_limits<float>::quiet_NaN();
  expect_recovery_error(c, "2 valid points");
}

TEST(IntrinsicsRecovery, RefusesNoSpread) {
  OrganizedCloud c = test::synthetic_cloud(test::small_camera(), false);
  c.source = "flat.pcd";
  for (float& x : c.x) x = 0;  // every ray through one column
  expect_recovery_error(c, "x/z of the points has no spread");
  OrganizedCloud d = test::synthetic_cloud(test::small_camera(), false);
  d.source = "flat_y.pcd";
  for (std::size_t i = 0; i < d.z.size(); ++i) d.y[i] = 0.1f * d.z[i];  // every ray at one elevation
  expect_recovery_error(d, "y/z of the points has no spread");
}

TEST(IntrinsicsRecovery, RefusesMirroredCloud) {
  OrganizedCloud c = test::synthetic_cloud(test::small_camera(), false);
  c.source = "mirrored.pcd";
  for (float& x : c.x) x = -x;
  expect_recovery_error(c, "not a pinhole projection");
}

// Points scattered at random fit no camera: a large reprojection error, or a focal length of
// almost nothing, is refused rather than handed to the detector.
TEST(IntrinsicsRecovery, RefusesAGarbageCloud) {
  OrganizedCloud c = test::synthetic_cloud(test::small_camera(), false);
  c.source = "garbage.pcd";
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> any(-2.0f, 2.0f), depth(0.5f, 5.0f);
  for (std::size_t i = 0; i < c.z.size(); ++i) {
    c.x[i] = any(rng);
    c.y[i] = any(rng);
    c.z[i] = depth(rng);
  }
  expect_recovery_error(c, "cannot recover intrinsics");
  OrganizedCloud far = test::synthetic_cloud(test::small_camera(), false);
  far.source = "splayed.pcd";
  for (std::size_t i = 0; i < far.z.size(); ++i) {  // rays a hundred times as wide: fx of a pixel or less
    far.x[i] *= 100.0f;
    far.y[i] *= 100.0f;
  }
  expect_recovery_error(far, "not a focal length");
}

TEST(IntrinsicsRecovery, RefusesInconsistentCloud) {
  OrganizedCloud c = test::synthetic_cloud(test::small_camera(), false);
  c.source = "broken.pcd";
  c.y.pop_back();
  expect_recovery_error(c, "sizes");
}

TEST(IntrinsicsRecovery, RealFivePeopleIsKinectLike) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const RecoveredIntrinsics r = recover_intrinsics(read_pcd(path.string()));
  EXPECT_NEAR(r.camera.fx, 525, 0.5);
  EXPECT_NEAR(r.camera.fy, 525, 0.5);
  EXPECT_NEAR(r.camera.cx, 319.5, 0.5);
  EXPECT_NEAR(r.camera.cy, 239.5, 0.5);
  EXPECT_EQ(r.camera.width, 640);
  EXPECT_EQ(r.camera.height, 480);
  EXPECT_LT(r.rms_px, 0.5);
}

}  // namespace
}  // namespace vkp
