// Each sensor model measured against its documented specification (docs/simulator.md).
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "sim/kinect_model.h"
#include "sim/random.h"
#include "sim/renderer.h"
#include "sim/scenarios.h"
#include "sim/simulator.h"
#include "sim/stereo_model.h"
#include "sim/thermal_model.h"
#include "sim/tof_model.h"

namespace vkp::sim {
namespace {

// A level camera at the origin (1 m up) facing a flat wall at distance z.
struct Wall {
  Scene scene;
  View view;
  Wall(double z, const Intrinsics& k, float ir_reflectivity = 0.8f) : view{k, head_pose({0, 0, 1}, 0, 0)} {
    Material m;
    m.ir_reflectivity = ir_reflectivity;
    scene.add(make_plane({-1, 0, 0}, z), scene.add_material(m));
  }
};

const Intrinsics kKinect{525, 525, 319.5, 239.5, 640, 480};
const Intrinsics kTof{200, 200, 87.5, 71.5, 176, 144};  // SR-3100: 47.5° x 39.6°

struct Stats {
  double std = 0;
  int readings = 0, pixels = 0;
};

// Spread of (reading - truth) over the central square of half-size r.
Stats error_stats(const std::vector<float>& reading, const GBuffer& g, int r) {
  std::vector<double> e;
  Stats s;
  for (int v = g.height / 2 - r; v < g.height / 2 + r; ++v)
    for (int u = g.width / 2 - r; u < g.width / 2 + r; ++u) {
      ++s.pixels;
      const size_t i = g.index(u, v);
      if (reading[i] > 0) e.push_back(reading[i] - g.depth[i]);
    }
  s.readings = static_cast<int>(e.size());
  double mean = 0, sq = 0;
  for (double x : e) mean += x;
  mean /= e.size();
  for (double x : e) sq += (x - mean) * (x - mean);
  s.std = std::sqrt(sq / e.size());
  return s;
}

TEST(SimKinect, DepthNoiseOnAFlatWallGrowsWithZSquared) {
  const KinectParams p;
  std::vector<double> measured;
  for (double z : {2.0, 4.0}) {
    Wall w(z, kKinect);
    const GBuffer g = render(w.scene, w.view);
    std::mt19937_64 rng = make_rng(1, static_cast<uint64_t>(z), Stream::kDepthNoise);
    const Stats s = error_stats(kinect_depth(w.scene, g, kKinect.fx, p, rng), g, 100);
    EXPECT_EQ(s.readings, s.pixels) << "a frontal wall in range reads everywhere";
    EXPECT_NEAR(s.std, kinect_depth_sigma(z, kKinect.fx, p), 0.3 * kinect_depth_sigma(z, kKinect.fx, p)) << "z = " << z;
    measured.push_back(s.std);
  }
  EXPECT_NEAR(measured[1] / measured[0], 4.0, 4.0 * 0.3);  // (4/2)^2
}

TEST(SimKinect, DepthComesInDisparitySteps) {
  const KinectParams p;
  Wall w(3.0, kKinect);
  const GBuffer g = render(w.scene, w.view);
  std::mt19937_64 rng = make_rng(2, 0, Stream::kDepthNoise);
  const auto z = kinect_depth(w.scene, g, kKinect.fx, p, rng);
  const double fb = kKinect.fx * p.baseline_m;
  for (size_t i = 0; i < z.size(); i += 997) {
    const double d = fb / z[i] / p.disparity_step_px;
    EXPECT_NEAR(d, std::round(d), 1e-3);
  }
}

TEST(SimKinect, ProjectorShadowLeavesAHoleLeftOfAForegroundBox) {
  Wall w(3.0, kKinect);
  w.scene.add(make_box({1.5, 0, 1}, {0.05, 0.2, 0.2}, 0), w.scene.add_material({}));
  const GBuffer g = render(w.scene, w.view);
  KinectParams p;
  p.edge_dropout = 0;
  std::mt19937_64 rng = make_rng(3, 0, Stream::kDepthNoise);
  const auto z = kinect_depth(w.scene, g, kKinect.fx, p, rng);
  // The box spans columns 320 -/+ 70 at 1.5 m; the shadow on the wall is f·b·(1/1.5 - 1/3) = 13 px wide.
  const int v = 240, left_edge = 320 - 70;
  int holes_left = 0, holes_right = 0;
  for (int u = left_edge - 20; u < left_edge - 2; ++u) holes_left += z[g.index(u, v)] == 0;
  for (int u = 320 + 72; u < 320 + 90; ++u) holes_right += z[g.index(u, v)] == 0;
  EXPECT_GE(holes_left, 10);
  EXPECT_LE(holes_left, 16);
  EXPECT_EQ(holes_right, 0);
}

// The 1/8-pixel disparity steps in depth: z²·q/(f·b), 7 mm at 1.5 m and 8 cm at 5 m.
TEST(SimKinect, DepthStepsGrowWithZSquared) {
  const KinectParams p;
  for (double z : {1.5, 5.0}) {
    Wall w(z, kKinect);
    const GBuffer g = render(w.scene, w.view);
    std::mt19937_64 rng = make_rng(6, static_cast<uint64_t>(z * 10), Stream::kDepthNoise);
    std::vector<float> d = kinect_depth(w.scene, g, kKinect.fx, p, rng);
    std::vector<float> centre;
    for (int v = 200; v < 280; ++v)
      for (int u = 280; u < 360; ++u) centre.push_back(d[g.index(u, v)]);
    std::sort(centre.begin(), centre.end());
    centre.erase(std::unique(centre.begin(), centre.end()), centre.end());
    ASSERT_GE(centre.size(), 3u);
    const double step = centre[centre.size() / 2 + 1] - centre[centre.size() / 2];
    const double expected = z * z * p.disparity_step_px / (kKinect.fx * p.baseline_m);
    EXPECT_NEAR(step, expected, 0.1 * expected) << "z = " << z;
  }
}

// Too little of the pattern comes back from dark or far surfaces: a black wall reads nothing, a
// light one everywhere, one near the threshold in blotches (holes next to holes).
TEST(SimKinect, DarkSurfacesReadNothingInBlotches) {
  const KinectParams p;
  auto read = [&](double z, float rho) {
    Wall w(z, kKinect, rho);
    const GBuffer g = render(w.scene, w.view);
    std::mt19937_64 rng = make_rng(7, 0, Stream::kDepthNoise);
    return std::pair{kinect_depth(w.scene, g, kKinect.fx, p, rng), g};
  };
  auto fraction = [](const std::vector<float>& d) {
    return std::count_if(d.begin(), d.end(), [](float x) { return x > 0; }) / static_cast<double>(d.size());
  };
  EXPECT_EQ(fraction(read(3.0, 0.02f).first), 0.0);
  EXPECT_EQ(fraction(read(3.0, 0.8f).first), 1.0);
  const auto [d, g] = read(3.0, static_cast<float>(p.return_min * 9.0));  // at the threshold's median
  const double f = fraction(d);
  EXPECT_GT(f, 0.2);
  EXPECT_LT(f, 0.8);
  int holes = 0, hole_beside_hole = 0;
  for (int v = 0; v < g.height; ++v)
    for (int u = 0; u + 1 < g.width; ++u)
      if (d[g.index(u, v)] == 0) ++holes, hole_beside_hole += d[g.index(u + 1, v)] == 0;
  EXPECT_GT(hole_beside_hole, 0.85 * holes);  // independent holes would give about 1 - f
}

TEST(SimKinect, RegistrationMarginReadsNothing) {
  KinectParams p;
  p.margin = {19, 30, 40, 8};
  Wall w(2.0, kKinect);
  const GBuffer g = render(w.scene, w.view);
  std::mt19937_64 rng = make_rng(8, 0, Stream::kDepthNoise);
  const auto d = kinect_depth(w.scene, g, kKinect.fx, p, rng);
  for (int v = 0; v < g.height; ++v)
    for (int u = 0; u < g.width; ++u) {
      const bool inside = u >= 19 && v >= 30 && u < g.width - 40 && v < g.height - 8;
      ASSERT_EQ(d[g.index(u, v)] > 0, inside) << u << "," << v;
    }
}

TEST(SimKinect, OfficeAndCrowdHaveRegistrationBordersThatVaryWithTheSeed) {
  for (const char* name : {"office", "crowd"}) {
    const KinectParams a = make_scenario(name, 1, 1).kinect, b = make_scenario(name, 2, 1).kinect;
    EXPECT_GE(a.margin.left, 16);
    EXPECT_GE(a.margin.right, 25);
    EXPECT_GE(a.margin.top, 18);
    EXPECT_TRUE(a.margin.left != b.margin.left || a.margin.top != b.margin.top || a.margin.right != b.margin.right)
        << name;
  }
}

TEST(SimTof, RangeNoiseFollowsTheReturnedAmplitude) {
  const TofParams p;
  for (double z : {1.5, 3.0}) {
    Wall w(z, kTof, 0.8f);
    const GBuffer g = render(w.scene, w.view);
    std::mt19937_64 rng = make_rng(4, static_cast<uint64_t>(z * 10), Stream::kDepthNoise);
    const TofFrame t = tof_measure(w.scene, g, w.view, p, rng);
    const Stats s = error_stats(t.depth_m, g, 10);  // near the axis: r ≈ z, cos θ ≈ 1
    const double expected = tof_range_sigma(0.8 / (z * z), p);
    EXPECT_EQ(s.readings, s.pixels);
    EXPECT_NEAR(s.std, expected, 0.3 * expected) << "z = " << z;
  }
}

TEST(SimTof, NoReadingAtLowReturnOrBeyondTheAmbiguityRange) {
  const TofParams p;
  for (auto [z, rho] : {std::pair{4.5, 0.03f}, std::pair{8.0, 0.9f}}) {
    Wall w(z, kTof, rho);
    const GBuffer g = render(w.scene, w.view);
    std::mt19937_64 rng = make_rng(5, 0, Stream::kDepthNoise);
    const TofFrame t = tof_measure(w.scene, g, w.view, p, rng);
    EXPECT_EQ(std::count_if(t.depth_m.begin(), t.depth_m.end(), [](float d) { return d > 0; }), 0) << "z = " << z;
  }
}

// Seed 001's SR-3100 2.2-2.8 m up reads the corridor floor out to its 7.5 m range, and nothing
// beyond it.
TEST(SimTof, CorridorFloorReadsBeyondFiveMetresAndNothingBeyondTheRange) {
  for (uint64_t seed : {1, 2, 3}) {
    const Scenario s = make_scenario("corridor", seed, 1);
    const RenderedFrame f = render_frame(s, 0);
    const Eigen::Vector3d origin = s.setup.camera_to_world->translation;
    int floor_beyond_5 = 0, floor_pixels = 0;
    for (int v = 0; v < f.depth.height; ++v)
      for (int u = 0; u < f.depth.width; ++u) {
        const size_t i = f.view.index(u, v);
        const double z = f.depth.at(u, v);
        if (!(z > 0)) continue;
        const double range = z * (f.view.point[i].cast<double>() - origin).norm() / f.view.depth[i];
        ASSERT_LE(range, s.tof.max_range_m + 1e-6) << "seed " << seed << " pixel " << u << "," << v;
        if (f.view.prim[i] != f.scene.floor_prim) continue;
        ++floor_pixels;
        floor_beyond_5 += range > 5.0;
      }
    EXPECT_GT(floor_pixels, 1500) << "seed " << seed;
    EXPECT_GT(floor_beyond_5, 500) << "seed " << seed;
  }
}

// Multipath: a floor facing a wall receives the wall's light over a longer path and reads long,
// in proportion to the light of the second bounce (the wall's reflectivity); a plane alone gets
// none.
TEST(SimTof, MultipathReadsLongInProportionToTheSecondBounce) {
  const View view{kTof, head_pose({0, 0, 1.5}, 0, 20 * M_PI / 180)};
  TofParams p;
  p.sigma_ref_m = 1e-7;
  p.mixed_pixel_probability = 0;
  // Mean (reading - truth) on the floor, with a wall of reflectivity rho at x = 4 (none: rho < 0).
  auto floor_bias = [&](float rho) {
    Scene scene;
    Material floor_m, wall_m;
    floor_m.ir_reflectivity = 0.6f;
    wall_m.ir_reflectivity = std::max(rho, 0.0f);
    scene.floor_prim = scene.add(make_plane({0, 0, 1}, 0), scene.add_material(floor_m));
    if (rho >= 0) scene.add(make_plane({-1, 0, 0}, 4.0), scene.add_material(wall_m));
    const GBuffer g = render(scene, view);
    std::mt19937_64 rng = make_rng(7, 0, Stream::kDepthNoise);
    const TofFrame t = tof_measure(scene, g, view, p, rng);
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < g.depth.size(); ++i)
      if (t.depth_m[i] > 0 && g.prim[i] == scene.floor_prim) sum += t.depth_m[i] - g.depth[i], ++n;
    EXPECT_GT(n, 1000);
    return sum / n;
  };
  EXPECT_NEAR(floor_bias(-1), 0.0, 1e-5);
  const double bright = floor_bias(0.8), dark = floor_bias(0.08);
  EXPECT_GT(bright, 0.01);  // centimetres
  EXPECT_GT(dark, 0.0);
  EXPECT_NEAR(dark / bright, 0.1, 0.03);  // small bias: about linear in the bounced light
}

TEST(SimStereo, TrueDisparityAgreesWithDepth) {
  const Scenario s = make_scenario("robot-thermal", 3, 4);
  const RenderedFrame f = render_frame(s, 2);
  const double fb = s.setup.depth.intrinsics().fx * s.stereo.baseline_m;
  int checked = 0;
  for (int v = 0; v < f.disparity.rows; ++v)
    for (int u = 0; u < f.disparity.cols; ++u) {
      const double z = f.depth.at(u, v), d = f.disparity.at<uint16_t>(v, u) / 16.0;
      ASSERT_EQ(z > 0, d > 0);
      if (z <= 0) continue;
      // Both images round: 1/32 px for the disparity, 0.5 mm for the depth.
      EXPECT_NEAR(d, fb / z, 1.0 / 32 + fb * 0.0005 / (z * z) + 1e-6);
      ++checked;
    }
  EXPECT_EQ(checked, f.disparity.rows * f.disparity.cols);  // a closed room: every pixel sees a surface
}

// Textured surfaces: a 9x9 window of the left image matches the right one best at the true
// disparity, as a block matcher needs.
TEST(SimStereo, RightImageMatchesLeftAtTheTrueDisparity) {
  const Scenario s = make_scenario("overhead", 4, 2);
  const RenderedFrame f = render_frame(s, 1);
  std::mt19937_64 g(9);
  int tried = 0, best_at_truth = 0;
  while (tried < 300) {
    const int u = 80 + static_cast<int>(g() % 480), v = 10 + static_cast<int>(g() % 460);
    const int d = static_cast<int>(std::lround(f.disparity.at<uint16_t>(v, u) / 16.0));
    if (d <= 0 || u - d - 10 < 4) continue;
    ++tried;
    auto sad = [&](int dd) {
      int sum = 0;
      for (int y = -4; y <= 4; ++y)
        for (int x = -4; x <= 4; ++x)
          sum += std::abs(f.left.at<uint8_t>(v + y, u + x) - f.right.at<uint8_t>(v + y, u + x - dd));
      return sum;
    };
    const int truth = std::min({sad(d - 1), sad(d), sad(d + 1)});
    int wrong = 1 << 30;
    for (int dd = d - 8; dd <= d + 8; ++dd)
      if (std::abs(dd - d) >= 3 && u - dd - 4 >= 0 && dd >= 0) wrong = std::min(wrong, sad(dd));
    best_at_truth += truth < wrong;
  }
  EXPECT_GT(best_at_truth, 0.85 * tried);
}

TEST(SimThermal, PeopleAreWarmerThanTheRoomAndWarmDistractorsAreWarm) {
  const Scenario s = make_scenario("robot-thermal", 5, 6);
  const Scene scene = scene_at(s, 3);
  ASSERT_FALSE(scene.people.empty());
  const GBuffer g = render(scene, thermal_view(s));
  std::mt19937_64 pattern = make_rng(s.seed, kWholeRun, Stream::kThermalPattern);
  std::mt19937_64 noise = make_rng(s.seed, 3, Stream::kThermalNoise);
  const cv::Mat t = thermal_image(scene, g, s.thermal, pattern, noise);
  std::map<std::string, std::pair<double, int>> by_name;  // material name -> (sum K, pixels)
  double person_sum = 0;
  int person_pixels = 0;
  for (int v = 1; v < g.height - 1; ++v)
    for (int u = 1; u < g.width - 1; ++u) {
      const int p = g.prim[g.index(u, v)];
      const double kelvin = t.at<uint16_t>(v, u) / 100.0;
      if (scene.prims[p].owner >= 0) person_sum += kelvin, ++person_pixels;
      auto& e = by_name[scene.materials[scene.prims[p].material].name];
      e.first += kelvin, ++e.second;
    }
  auto mean = [&](const std::string& n) { return by_name.at(n).first / by_name.at(n).second; };
  ASSERT_GT(person_pixels, 100);
  for (const char* n : {"wall", "floor", "radiator", "lamp_shade", "monitor"}) ASSERT_TRUE(by_name.count(n)) << n << " not in the thermal view";
  const double air = s.scene.ambient_k;
  EXPECT_GT(person_sum / person_pixels, air + 4.0);
  EXPECT_NEAR(mean("wall"), air, 1.0);
  EXPECT_NEAR(mean("floor"), air, 2.0);
  EXPECT_GT(mean("radiator"), air + 20.0);
  EXPECT_GT(mean("lamp_shade"), air + 10.0);
  EXPECT_GT(mean("monitor"), air + 8.0);
  // The human-shaped distractors are at room temperature: only heat tells them from people.
  for (const char* n : {"box", "coat", "column"})
    if (by_name.count(n)) {
      EXPECT_NEAR(mean(n), air, 1.5) << n;
    }
}

TEST(SimThermal, NoiseIsTheNetdAndTheImageIsKelvinTimes100) {
  Wall w(3.0, {340, 340, 159.5, 119.5, 320, 240});
  w.scene.ambient_k = 295;
  w.scene.materials[0].temperature_k = 300;
  w.scene.materials[0].emissivity = 1.0f;
  const GBuffer g = render(w.scene, w.view);
  ThermalParams p;
  p.column_sigma_k = 0;
  std::mt19937_64 a(1), b(2);
  const cv::Mat t = thermal_image(w.scene, g, p, a, b);
  double sum = 0, sq = 0;
  const int n = t.rows * t.cols;
  for (int i = 0; i < n; ++i) sum += t.at<uint16_t>(i) / 100.0;
  const double mean = sum / n;
  for (int i = 0; i < n; ++i) sq += std::pow(t.at<uint16_t>(i) / 100.0 - mean, 2);
  EXPECT_NEAR(mean, 300.0, 0.2);  // frontal view: the surface's own temperature
  EXPECT_NEAR(std::sqrt(sq / n), p.netd_k, 0.3 * p.netd_k);
}

}  // namespace
}  // namespace vkp::sim
