// The truth a scenario writes agrees with its images: labels inside boxes, depths at the
// person's position, the floor on the written ground plane.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "engine/floor/floor_plane_estimator.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "sim/simulator.h"

namespace vkp::sim {
namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1))];
}

class SimTruth : public ::testing::TestWithParam<std::string> {};

TEST_P(SimTruth, VisiblePixelsLieInTheBoxAtTheBodysPosition) {
  // office_moving's robot of seed 21 looks away from everyone in these frames.
  const Scenario s = make_scenario(GetParam(), GetParam() == "office_moving" ? 22 : 21, 30);
  const FloorPlane floor = ground_plane_of(s);
  const PinholeCamera& cam = s.setup.depth;
  int people_checked = 0;
  for (int frame : {0, 17, 29}) {
    const RenderedFrame f = render_frame(s, frame);
    std::map<int, const Detection*> by_label;
    for (const auto& d : f.truth.detections) by_label[*d.id + 1] = &d;
    std::map<int, std::vector<Eigen::Vector3d>> points;
    std::map<int, int> label_pixels;
    for (int v = 0; v < f.labels.rows; ++v)
      for (int u = 0; u < f.labels.cols; ++u) {
        const int label = f.labels.at<uint16_t>(v, u);
        if (label == 0) continue;
        ASSERT_TRUE(by_label.count(label)) << "a labelled pixel of a person missing from the truth";
        const Detection& d = *by_label[label];
        ASSERT_GE(u, d.box.u);
        ASSERT_LT(u, d.box.u + d.box.w);
        ASSERT_GE(v, d.box.v);
        ASSERT_LT(v, d.box.v + d.box.h);
        if (f.depth.at(u, v) > 0) {
          ++label_pixels[label];  // visible counts only the pixels the sensor reads
          points[label].push_back(cam.back_project(u, v, f.depth.at(u, v)));
        }
      }
    for (const auto& [label, d] : by_label) {
      ASSERT_GE(*d->visible, 0.0);
      ASSERT_LE(*d->visible, 1.0);
      EXPECT_EQ(*d->visible > 0, label_pixels[label] > 0);
      if (points[label].size() < 30) continue;
      std::vector<double> dz, radial;
      for (const auto& p : points[label]) {
        dz.push_back(std::abs(p.z() - d->center.z()));
        Eigen::Vector3d off = p - d->center;
        off -= off.dot(floor.normal()) * floor.normal();  // distance from the body's vertical axis
        radial.push_back(off.norm());
      }
      EXPECT_LT(median(dz), 0.4) << "id " << *d->id << " frame " << frame;
      EXPECT_LT(median(radial), 0.35) << "id " << *d->id << " frame " << frame;
      // A mostly hidden person shows a thin strip, much of it edge pixels that read the occluder's
      // depth (Kinect) or a mix (ToF flying pixels): the spread only for those at least half in view.
      if (*d->visible >= 0.5) {
        EXPECT_LT(quantile(radial, 0.9), 0.5 * d->height + 0.15) << "id " << *d->id << " frame " << frame;
      }
      // The centre is the middle of the body: about half the height above the floor unless seated.
      if (d->pose != "sitting") {
        EXPECT_NEAR(floor.height_of(d->center), d->height / 2, 0.12);
      }
      ++people_checked;
    }
  }
  EXPECT_GT(people_checked, 2);
}

TEST_P(SimTruth, FloorPixelsLieOnTheWrittenGroundPlane) {
  const Scenario s = make_scenario(GetParam(), 22, 5);
  const FloorPlane floor = ground_plane_of(s);
  EXPECT_NEAR(floor.camera_height(), s.setup.camera_to_world->translation.z(), 1e-12);
  const RenderedFrame f = render_frame(s, 4);
  std::vector<double> h;
  for (int v = 0; v < f.depth.height; ++v)
    for (int u = 0; u < f.depth.width; ++u) {
      const double z = f.depth.at(u, v);
      if (f.view.prim[f.view.index(u, v)] != f.scene.floor_prim || !(z > 0)) continue;
      // Away from edges, whose flying (ToF) and bled (Kinect) pixels read the other surface.
      bool inner = true;
      for (int dv = -2; dv <= 2 && inner; ++dv)
        for (int du = -2; du <= 2 && inner; ++du) {
          const int x = std::clamp(u + du, 0, f.depth.width - 1), y = std::clamp(v + dv, 0, f.depth.height - 1);
          inner = f.view.prim[f.view.index(x, y)] == f.scene.floor_prim;
        }
      if (!inner) continue;
      // Beyond: noise of decimetres. The ToF camera looks down a corridor at 12-22° and sees the
      // floor only from ~3.5 m on, so its limit is further out.
      if (s.depth_sensor != DepthSensor::kStereo && z > (s.depth_sensor == DepthSensor::kTof ? 6.0 : 4.0)) continue;
      h.push_back(floor.height_of(s.setup.depth.back_project(u, v, z)));
    }
  ASSERT_GT(h.size(), 200u);
  if (s.depth_sensor == DepthSensor::kStereo) {
    // True depth, rounded to millimetres only.
    EXPECT_LT(std::max(std::abs(quantile(h, 0.0)), std::abs(quantile(h, 1.0))), 0.002);
  } else if (s.depth_sensor == DepthSensor::kTof) {
    // Multipath: the corridor's walls light the floor over longer paths, so it reads long (low).
    EXPECT_LT(median(h), 0.0);
    EXPECT_GT(median(h), -0.1);
    EXPECT_LT(quantile(h, 0.95) - quantile(h, 0.05), 0.25);  // noise within z < 6 m
  } else {
    EXPECT_LT(std::abs(median(h)), 0.02);
    EXPECT_LT(quantile(h, 0.95) - quantile(h, 0.05), 0.15);  // noise within z < 4 m
  }
}

// The ToF corridor's floor reads far enough for the automatic floor finder (`detect --ground
// auto`) to find it: multipath off the walls makes it read a few centimetres low.
TEST(SimTruthTof, CorridorFloorIsFoundAutomatically) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    const Scenario s = make_scenario("corridor", seed, 1);
    const RenderedFrame f = render_frame(s, 0);
    const auto found = estimate_floor_plane(f.depth, FloorPlaneOptions{});
    ASSERT_TRUE(found.has_value()) << "seed " << seed;
    const FloorPlane truth = ground_plane_of(s);
    EXPECT_NEAR(found->plane.camera_height(), truth.camera_height(), 0.12) << "seed " << seed;
    EXPECT_GT(found->plane.normal().dot(truth.normal()), std::cos(2.0 * M_PI / 180)) << "seed " << seed;
  }
}

// The negatives real rooms have stand in the office, corridor and crowd scenes, read by the
// sensor and unlabelled: counted over a few seeds, by material.
TEST(SimTruthNegatives, RobotsPartitionsAndScreensAppearInTheLabelFreeDepth) {
  std::map<std::string, int> pixels;  // material name -> pixels read, label 0
  for (const char* name : {"office", "corridor", "crowd"})
    for (uint64_t seed = 1; seed <= 8; ++seed) {
      const Scenario s = make_scenario(name, seed, 1);
      const RenderedFrame f = render_frame(s, 0);
      for (int v = 0; v < f.labels.rows; ++v)
        for (int u = 0; u < f.labels.cols; ++u) {
          const int p = f.view.prim[f.view.index(u, v)];
          if (p < 0 || f.labels.at<uint16_t>(v, u) != 0 || !(f.depth.at(u, v) > 0)) continue;
          ++pixels[f.scene.materials[f.scene.prims[p].material].name];
        }
    }
  // The TV's glossy black screen often reads nothing on a Kinect; its stand does.
  for (const char* m : {"robot", "partition", "tv_stand", "wall_block", "office_chair"})
    EXPECT_GT(pixels[m], 500) << m;
}

INSTANTIATE_TEST_SUITE_P(Sim, SimTruth, ::testing::ValuesIn(scenario_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace vkp::sim
