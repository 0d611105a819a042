// Seed 002's claim for the filtered Y-D plane: one mound per person (its Fig. 3). On simulated
// robot-thermal frames (two seeds, four frames each) with the true disparity, every sufficiently
// visible person gives a mound at its place, and the mounds left over that are stronger than
// the weakest person's are scene structure.
//
// Visible enough: truth `visible` >= 0.6 and the whole-body box inside the image columns (a body
// cut by the image edge loses its mound's shape). At its place: the mound's point (its column at
// the depth k1 / d of its disparity) within 0.3 m of the person's centre (the projected centre's
// column at depth f B / z of the centre) across the floor, DESIGN.md's match distance for checks;
// the camera sees the front of the body, about 0.1 m nearer than the centre.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>

#include <opencv2/imgcodecs.hpp>

#include "engine/stereo/block_matcher.h"
#include "engine/kernels/block_matching.h"
#include "engine/stereo/stereo_image.h"
#include "engine/stereo/yd_mounds.h"
#include "engine/stereo/yd_plane.h"
#include "test_support.h"
#include "yd_test_inputs.h"

namespace vkp {
namespace {

struct Person {
  double column, disparity;
  int id;
};

std::vector<Person> visible_people(const FrameDetections& truth, const StereoRig& rig) {
  const Intrinsics& k = rig.left.intrinsics();
  std::vector<Person> out;
  for (const Detection& p : truth.detections) {
    if (p.visible.value_or(0) < 0.6 || p.box.u < 0.5 || p.box.u + p.box.w > k.width - 0.5) continue;
    const Eigen::Vector3d& c = p.center;
    out.push_back({k.fx * c.x() / c.z() + k.cx, rig.disparity_from_depth(c.z()), p.id.value_or(-1)});
  }
  return out;
}

// The mound's point (its column at its depth) within kMatchM of the centre across the floor
// (camera x and z; the rigs are pitched by 8 degrees at most).
constexpr double kMatchM = 0.3;  // DESIGN.md: checks match people within 0.3 m
bool matches(const YdMound& m, const Person& p, const YdParams& params, const Intrinsics& k) {
  const double zm = params.depth_m(m.disparity), zp = params.depth_m(p.disparity);
  const double dx = (m.column - k.cx) * zm / k.fx - (p.column - k.cx) * zp / k.fx;
  return std::hypot(dx, zm - zp) <= kMatchM;
}

// For docs/images: Psi-hat of bins [first_bin, last_bin) as an image, column across, disparity
// down (near at the bottom), each bin `scale` rows tall; grey on a square-root scale, mounds as
// red crosses, true people as green rings.
void write_picture(const std::string& path, const YdPlane& plane, const std::vector<YdMound>& mounds,
                   const std::vector<Person>& people, int first_bin, int last_bin, int scale) {
  const YdPlaneShape& s = plane.shape;
  float top = 0;
  for (int b = first_bin; b < last_bin; ++b)
    for (int y = 0; y < s.columns; ++y) top = std::max(top, plane.at(b, y));
  cv::Mat img((last_bin - first_bin) * scale, s.columns, CV_8UC3);
  for (int r = 0; r < img.rows; ++r)
    for (int y = 0; y < s.columns; ++y) {
      const auto g = static_cast<uint8_t>(255 * std::sqrt(plane.at(first_bin + r / scale, y) / top));
      img.at<cv::Vec3b>(r, y) = {g, g, g};
    }
  auto put = [&](double bin, double y, cv::Vec3b c) {
    const int r = static_cast<int>(std::lround((bin - first_bin + 0.5) * scale)), x = static_cast<int>(std::lround(y));
    if (r >= 0 && r < img.rows && x >= 0 && x < s.columns) img.at<cv::Vec3b>(r, x) = c;
  };
  for (const Person& p : people)
    for (int a = 0; a < 64; ++a)
      put(p.disparity * s.bins_per_pixel + 7.0 / scale * std::sin(a * M_PI / 32), p.column + 7 * std::cos(a * M_PI / 32),
          {0, 220, 0});
  for (const YdMound& m : mounds)
    for (int k = -5; k <= 5; ++k) {
      put(m.bin + static_cast<double>(k) / scale, m.column, {0, 0, 255});
      put(m.bin, m.column + k, {0, 0, 255});
    }
  cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9});
}

// Whether a mound is at the same place (2 columns, 1 bin) in every frame: scene structure.
bool in_every_frame(const YdMound& m, const std::vector<std::vector<YdMound>>& frames) {
  for (const auto& mounds : frames) {
    bool seen = false;
    for (const YdMound& o : mounds) seen = seen || (std::abs(o.column - m.column) <= 2 && std::abs(o.bin - m.bin) <= 1);
    if (!seen) return false;
  }
  return true;
}

// Whether a mound lies behind a person (farther, and within a body width w_b of its image box):
// a wall or object that the person cuts in two, each piece ending in a valley at the person's
// silhouette, which moves with the person.
bool behind_a_person(const YdMound& m, const FrameDetections& truth, const StereoRig& rig, const YdParams& params) {
  const double margin = params.body_width_px(m.disparity);
  for (const Detection& p : truth.detections)
    if (p.visible.value_or(0) > 0 && m.disparity < rig.disparity_from_depth(p.center.z()) &&
        m.column >= p.box.u - margin && m.column <= p.box.u + p.box.w + margin)
      return true;
  return false;
}

struct Counts {
  int people = 0, found = 0, extra = 0, stronger = 0, unexplained = 0;
};

// A frame's disparity map: the simulator's truth, or a matcher's from the two views.
using DisparitySource = std::function<std::vector<uint16_t>(const SimFrameFiles&)>;

std::vector<uint16_t> true_disparity(const SimFrameFiles& frame) {
  ImageShape shape;
  return test::read_disparity_png(frame.path("disparity"), shape);
}

// Matches each visible person to its strongest mound; counts what is left over.
void count_dataset(const SimDataset& ds, Counts& c, const DisparitySource& disparity = true_disparity) {
  const StereoRig& rig = *ds.camera.stereo;
  const YdParams params = yd_params_from_rig(rig, ds.truth.ground_plane);
  const ImageShape image{rig.left.width(), rig.left.height()};
  const YdPlaneShape plane = yd_plane_shape(image.width, 96, 4);
  YdPlaneBuilder builder(test::cpu_backend(), image, params, plane);
  std::vector<std::vector<YdMound>> frames;
  for (size_t f = 0; f < ds.frames.size(); ++f) {
    const YdPlane psi_hat = builder.build(disparity(ds.frames[f]));
    frames.push_back(find_yd_mounds(psi_hat, params));
    if (const char* picture = std::getenv("VKP_YD_PICTURE"); picture != nullptr && f == 0 && ds.seed == 7)
      write_picture(picture, psi_hat, frames.back(), visible_people(ds.truth.frames[f], rig), 24, 80, 4);
  }
  for (size_t f = 0; f < ds.frames.size(); ++f) {
    const auto& mounds = frames[f];
    std::vector<bool> used(mounds.size(), false);
    double weakest = 1e30;
    for (const Person& p : visible_people(ds.truth.frames[f], rig)) {
      ++c.people;
      int best = -1;
      for (size_t i = 0; i < mounds.size(); ++i)
        if (!used[i] && matches(mounds[i], p, params, rig.left.intrinsics()) &&
            (best < 0 || mounds[i].strength > mounds[best].strength))
          best = static_cast<int>(i);
      std::printf("seed %llu frame %zu person %d at column %.1f disparity %.2f: ", ds.seed, f, p.id, p.column,
                  p.disparity);
      if (best < 0) {
        std::printf("no mound\n");
        continue;
      }
      used[best] = true;
      ++c.found;
      weakest = std::min(weakest, mounds[best].strength);
      std::printf("mound at %d, %.2f, strength %.2f\n", mounds[best].column, mounds[best].disparity,
                  mounds[best].strength);
    }
    for (size_t i = 0; i < mounds.size(); ++i) {
      if (used[i]) continue;
      ++c.extra;
      if (mounds[i].strength <= weakest) continue;
      ++c.stronger;
      const bool fixed = in_every_frame(mounds[i], frames);
      const bool behind = !fixed && behind_a_person(mounds[i], ds.truth.frames[f], rig, params);
      if (!fixed && !behind) ++c.unexplained;
      std::printf("seed %llu frame %zu extra mound at %d, %.2f, strength %.2f: %s\n", ds.seed, f, mounds[i].column,
                  mounds[i].disparity, mounds[i].strength,
                  fixed ? "in every frame" : behind ? "behind a person" : "UNEXPLAINED");
    }
  }
}

// The extra mounds stronger than a person are counted and printed; the test requires that each
// of them is scene structure (walls, furniture, the scenario's human-shaped distractors): at the
// same place in every frame while the people move, or behind a person who cuts it. A person
// split into two mounds, or a mound between two people, would be neither and fail.
TEST(YdMounds, OneMoundPerVisiblePersonOnSimulatedFrames) {
  Counts c;
  for (uint64_t seed : {7, 21}) count_dataset(test::robot_thermal_dataset(seed), c);
  std::printf("people %d, found %d; extra mounds %d, stronger than the frame's weakest person %d, unexplained %d\n",
              c.people, c.found, c.extra, c.stronger, c.unexplained);
  EXPECT_GE(c.people, 8);
  EXPECT_EQ(c.found, c.people);
  EXPECT_EQ(c.unexplained, 0);
}

// The same frames through the project's block matcher (defaults, left-right check, 64 px) on the
// CPU backend instead of the true disparity: what the plane gives with a real matcher's holes and
// errors. Measured: 15 of 15 found (2026-12-12); the test allows two misses so that a change of
// the matcher's defaults that costs a little does not read as a Y-D plane fault. Extra mounds are
// printed, not held to the rule above: the matcher's noise moves the wall's pieces between frames.
TEST(YdMounds, MostVisiblePeopleWithBlockMatchingDisparity) {
  Counts c;
  for (uint64_t seed : {7, 21}) {
    const SimDataset& ds = test::robot_thermal_dataset(seed);
    const ImageShape shape{ds.camera.stereo->left.width(), ds.camera.stereo->left.height()};
    BlockMatcher matcher(test::cpu_backend(), default_block_match_params(shape, 64), true);
    count_dataset(ds, c, [&](const SimFrameFiles& frame) {
      return matcher.compute(read_gray_image(frame.path("left")), read_gray_image(frame.path("right"))).values;
    });
  }
  std::printf("block matching: people %d, found %d; extra mounds %d, stronger than the weakest person %d, "
              "unexplained %d\n", c.people, c.found, c.extra, c.stronger, c.unexplained);
  EXPECT_GE(c.people, 15);
  EXPECT_GE(c.found, c.people - 2);
}

}  // namespace
}  // namespace vkp
