// Seed 000's detector parts: the person window worked by hand for a level camera, the foreground
// windows of a disparity block, the cascade's decisions, the mean-shift of two groups of
// windows, the model file and its bad fields, the codebook choice; and a model trained on a few
// simulated overhead frames telling people from the scene's boxes, poles and plants on held-out
// frames, and finding the people there.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include <vkpeople/io.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/template_asc/adaptive_windows.h"
#include "engine/template_asc/template_detector.h"
#include "engine/template_asc/template_model.h"
#include "engine/template_asc/window_clusters.h"
#include "eval/frame_matching.h"
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/edge_gradients.h"
#include "kernels_cpu/integral_image.h"
#include "kernels_cpu/template_scores.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"
#include "train/template_asc/template_trainer.h"

namespace vkp {
namespace {

using tmpl::Classifier;

// f throws an Error whose message holds every part.
template <class F>
void expect_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

PinholeCamera camera_640() { return PinholeCamera(Intrinsics{500, 500, 319.5, 239.5, 640, 480}); }

TEST(PersonWindow, ALevelCameraSeesThePersonAsTheFocalLengthSays) {
  // Camera 1.5 m above the floor, level: up is -y. A person 5 m ahead on the floor: feet at
  // v = 239.5 + 500 * 1.5 / 5 = 389.5, head at 239.5 - 500 * 0.2 / 5 = 219.5, width 500 * 0.7 / 5.
  const FloorPlane floor{{0, -1, 0, 1.5}};
  const std::optional<TemplateWindow> w = tmpl::person_window({0, 1.5, 5}, camera_640(), floor, {});
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(w->y, 219.5, 1);
  EXPECT_NEAR(w->h, 170, 1);
  EXPECT_NEAR(w->w, 70, 1);
  EXPECT_NEAR(w->x + w->w / 2.0, 319.5, 1);
  // Behind the camera: none.
  EXPECT_FALSE(tmpl::person_window({0, 1.5, -5}, camera_640(), floor, {}).has_value());
}

TEST(FloorPointAt, TheRayMeetsTheFloor) {
  const FloorPlane floor{{0, -1, 0, 1.5}};
  const std::optional<Eigen::Vector3d> p = tmpl::floor_point_at(319.5, 389.5, camera_640(), floor);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->z(), 5.0, 1e-9);
  EXPECT_NEAR(floor.height_of(*p), 0.0, 1e-9);
  EXPECT_FALSE(tmpl::floor_point_at(319.5, 100, camera_640(), floor).has_value());  // above the horizon
}

TEST(ForegroundWindows, ABlockAtOneDisparityGivesWindowsStandingWhereItIs) {
  // A 20 x 40 block at disparity 10 px (z = 500 * 0.1 / 10 = 5 m), level camera 1.5 m up.
  const StereoRig rig{camera_640(), 0.1};
  const FloorPlane floor{{0, -1, 0, 1.5}};
  DisparityMap d{{640, 480}, std::vector<uint16_t>(640 * 480, 0)};
  GrayImage fg{{640, 480}, std::vector<uint8_t>(640 * 480, 0)};
  for (int y = 250; y < 290; ++y)
    for (int x = 300; x < 320; ++x) d.values[y * 640 + x] = 160, fg.pixels[y * 640 + x] = 255;
  const std::vector<tmpl::ScanWindow> w = tmpl::foreground_windows(d, fg, rig, floor, {});
  ASSERT_FALSE(w.empty());
  EXPECT_LE(w.size(), 5u * 10u);  // one per stride-4 pixel at most (5 x 10 of them)
  for (const tmpl::ScanWindow& s : w) {
    EXPECT_NEAR(s.floor_point.z(), 5.0, 1e-6);
    EXPECT_NEAR(floor.height_of(s.floor_point), 0.0, 1e-9);
    EXPECT_NEAR(s.box.h, 170, 1);
  }
  // Foreground without disparity, or disparity off the foreground, gives none.
  std::fill(fg.pixels.begin(), fg.pixels.end(), 0);
  EXPECT_TRUE(tmpl::foreground_windows(d, fg, rig, floor, {}).empty());
}

TEST(Cascade, TemplateAboveTh1AscInTheBandNothingBelowTh2) {
  tmpl::Model m;
  m.th1 = 0.25;  // exact in float, so that R = th1 is tested exactly
  m.th2 = 0.0;
  m.asc.min_kinds = 8;
  EXPECT_TRUE(tmpl::is_positive({0.26f, 0, 0, 0}, m, Classifier::Both));
  EXPECT_TRUE(tmpl::is_positive({0.2f, 0, 8, 20}, m, Classifier::Both));
  EXPECT_FALSE(tmpl::is_positive({0.2f, 0, 7, 20}, m, Classifier::Both));
  EXPECT_FALSE(tmpl::is_positive({0.0f, 0, 15, 20}, m, Classifier::Both));  // R <= th2
  EXPECT_FALSE(tmpl::is_positive({0.25f, 0, 0, 0}, m, Classifier::Both));   // R = th1: the band, no asc
  m.template_only_th = 0.1;
  EXPECT_TRUE(tmpl::is_positive({0.11f, 0, 0, 0}, m, Classifier::TemplateOnly));
  EXPECT_FALSE(tmpl::is_positive({0.9f, 0, 0, 0}, m, Classifier::AscOnly));
  EXPECT_TRUE(tmpl::is_positive({-0.9f, 0, 9, 0}, m, Classifier::AscOnly));
  EXPECT_EQ(tmpl::asc_band(m, Classifier::Both), std::make_pair(0.0f, 0.25f));
}

TEST(WindowClusters, TwoGroupsOfOverlappingWindowsAreTwoPeople) {
  std::vector<TemplateWindow> w;
  for (int k = 0; k < 6; ++k) w.push_back({100 + k, 50 + k % 3, 40, 100});
  for (int k = 0; k < 4; ++k) w.push_back({300 - k, 60, 42, 104});
  const std::vector<tmpl::WindowCluster> c = tmpl::cluster_windows(w);
  ASSERT_EQ(c.size(), 2u);
  const auto& first = c[0].members.size() == 6 ? c[0] : c[1];
  const auto& second = c[0].members.size() == 6 ? c[1] : c[0];
  EXPECT_EQ(first.members.size(), 6u);
  EXPECT_EQ(second.members.size(), 4u);
  EXPECT_NEAR(first.box.x, 102.5, 1);
  EXPECT_NEAR(second.box.x, 298.5, 1);
  EXPECT_TRUE(tmpl::cluster_windows({}).empty());
}

tmpl::Model small_model() {
  tmpl::Model m;
  tmpl::PoseTemplate t;
  t.pose = "walking";
  for (int k = 0; k < kTemplateFeatureLength; ++k) t.feature[k] = (k % 5) / 4.0f;
  t.samples = 3;
  m.templates = {t};
  m.codebook = {1, 2, 3};
  m.asc.min_kinds = 2;
  return m;
}

TEST(TemplateModel, RoundTripsAndNamesABadField) {
  const std::filesystem::path dir = test::temp_dir("template-model");
  const std::string path = (dir / "m.json").string();
  tmpl::write_model(path, small_model());
  const tmpl::Model back = tmpl::read_model(path);
  EXPECT_EQ(back.templates.size(), 1u);
  EXPECT_EQ(back.templates[0].feature, small_model().templates[0].feature);
  EXPECT_EQ(back.codebook, small_model().codebook);
  tmpl::Model bad = small_model();
  bad.codebook = {4, 4};
  expect_error([&] { bad.validate("m.json"); }, {"m.json", "codebook", "twice"});
  bad = small_model();
  bad.th2 = 0.5;  // above th1
  expect_error([&] { bad.validate("m.json"); }, {"m.json", "th2"});
  bad = small_model();
  bad.asc.min_kinds = 4;  // more than the codebook has
  expect_error([&] { bad.validate("m.json"); }, {"asc.min_kinds"});
  expect_error([] { tmpl::parse_model(R"({"format":"vkpeople-template-asc","version":1})", "x.json"); },
                     {"x.json", "templates"});
}

TEST(TemplateTrainer, TheCodebookTakesTheCodesThatTellPeopleApart) {
  std::vector<int> person(kAscCodes, 0), negative(kAscCodes, 0);
  person[5] = 9, negative[5] = 0;    // gain 0.9
  person[6] = 10, negative[6] = 10;  // gain 0.0 (everywhere)
  person[7] = 5, negative[7] = 1;    // gain 0.4
  person[0] = 10;                    // no foreground at all: never a kind
  person[511] = 10;                  // all foreground: never a kind
  EXPECT_EQ(tmpl::choose_codebook(person, 10, negative, 10, 2), (std::vector<uint16_t>{5, 7}));
  EXPECT_EQ(tmpl::pose_class("front", 0), 0);
  EXPECT_EQ(tmpl::pose_class("side", 90), 1);
  EXPECT_EQ(tmpl::pose_class("carrying", 90), 2);
  EXPECT_EQ(tmpl::pose_class("waving", 100), 1);
  EXPECT_EQ(tmpl::pose_class("sitting", 0), -1);
}

// --- trained on a few simulated frames ---

std::string simulated(const std::string& name, uint64_t seed, int frames) {
  const std::filesystem::path dir = test::temp_dir("template-train-" + name + std::to_string(seed)) / "data";
  sim::write_dataset(sim::make_scenario(name, seed, frames), dir.string(), {});
  return dir.string();
}

// The correlation R of the person window standing at `foot`, on the gradient of the frame's left
// view masked as the detector masks it by its foreground: here by `mask` (nonzero).
float score_at(const Eigen::Vector3d& foot, const cv::Mat& mask, const SimDataset& d, int frame, const tmpl::Model& m) {
  const GrayImage left = read_gray_image(d.frames.at(frame).path("left"));
  const ImageShape s = left.shape;
  std::vector<uint16_t> v(s.pixels()), h(s.pixels());
  cpu::edge_gradients(left.pixels, {mask.data, s.pixels()}, s, v, h);
  std::vector<uint32_t> gi(integral_image_bytes(s) / 4), mi(gi.size(), 0);
  cpu::integral_image({reinterpret_cast<const uint8_t*>(v.data()), v.size() * 2}, {s, IntegralInput::Plane16}, gi);
  const std::optional<TemplateWindow> w = tmpl::person_window(foot, d.camera.stereo->left, *d.truth.ground_plane, m.windows);
  if (!w) return -2;
  std::vector<std::array<float, kTemplateFeatureLength>> features;
  for (const tmpl::PoseTemplate& t : m.templates) features.push_back(t.feature);
  const std::vector<float> packed = pack_templates(features);
  const auto codebook = pack_codebook(m.codebook);
  const std::vector<TemplateWindow> windows = {*w};
  TemplateScoreParams p;
  p.image = s;
  p.windows = 1;
  p.templates = static_cast<int>(features.size());
  p.asc_low = p.asc_high = 2;
  std::vector<TemplateScore> out(1);
  cpu::template_scores({gi, mi, h, windows, packed, codebook}, p, out);
  return out[0].best;
}

// Each well-seen person of frame 0 with their silhouette from the simulator's label image.
void people_scores(const SimDataset& d, const tmpl::Model& m, std::vector<float>& out) {
  const cv::Mat labels = cv::imread(d.frames.at(0).path("labels"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(labels.type(), CV_16U);
  for (const Detection& t : d.truth.frames.at(0).detections) {
    if (t.visible.value_or(1) < 0.8) continue;
    const cv::Mat mask = labels == (t.id.value_or(0) + 1);
    out.push_back(score_at(d.truth.ground_plane->project(t.center), mask, d, 0, m));
  }
}

// The scene's boxes, poles and plant pots, each with its silhouette (the hull of its projected
// corners) as the mask, as if it had moved and subtraction stereo had kept it.
void object_scores(const SimDataset& d, uint64_t seed, const tmpl::Model& m, std::vector<float>& out) {
  const sim::Scenario s = sim::make_scenario("overhead", seed, 1);
  const Pose to_camera = s.setup.camera_to_world->inverse();
  const PinholeCamera& camera = d.camera.stereo->left;
  for (const sim::Primitive& p : s.scene.prims) {
    if (p.owner >= 0 || (p.shape != sim::Shape::kBox && p.shape != sim::Shape::kCylinder)) continue;
    const std::string& name = s.scene.materials.at(p.material).name;
    if (name != "box" && name != "pole" && name != "pot") continue;
    std::vector<Eigen::Vector3d> corners;
    if (p.shape == sim::Shape::kBox) {
      for (int k = 0; k < 8; ++k)
        corners.push_back(p.a + p.rotation * Eigen::Vector3d((k & 1 ? 1 : -1) * p.b.x(), (k & 2 ? 1 : -1) * p.b.y(),
                                                             (k & 4 ? 1 : -1) * p.b.z()));
    } else {
      for (const Eigen::Vector3d& end : {p.a, p.b})
        for (int k = 0; k < 4; ++k) corners.push_back(end + p.radius * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, 0));
    }
    std::vector<cv::Point> px;
    for (const Eigen::Vector3d& c : corners)
      if (const auto q = camera.project(to_camera.apply(c))) px.emplace_back(static_cast<int>(q->x()), static_cast<int>(q->y()));
    if (px.size() != corners.size()) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(px, hull);
    cv::Mat mask = cv::Mat::zeros(camera.height(), camera.width(), CV_8U);
    cv::fillConvexPoly(mask, hull, cv::Scalar(255));
    if (cv::countNonZero(mask) < 50) continue;  // outside the view
    const Eigen::Vector3d foot = d.truth.ground_plane->project(to_camera.apply({p.a.x(), p.a.y(), 0.0}));
    out.push_back(score_at(foot, mask, d, 0, m));
  }
}

// Of every (person, object) pair, the share where the person scores higher: the AUC.
double separation(const std::vector<float>& people, const std::vector<float>& objects) {
  double above = 0;
  for (float p : people)
    for (float o : objects) above += p > o ? 1.0 : p == o ? 0.5 : 0.0;
  return above / (static_cast<double>(people.size()) * static_cast<double>(objects.size()));
}

TEST(TemplateTrainEndToEnd, ATemplateFromAFewPeopleTellsThemFromBoxesOnHeldOutFrames) {
  CpuBackend backend;
  tmpl::TrainOptions o;
  o.data = {simulated("overhead", 4101, 4), simulated("overhead", 4102, 4), simulated("overhead", 4103, 4)};
  o.calibration = {simulated("overhead", 4201, 4)};
  // The foreground's gradients, which the separation below computes (each object or person masked
  // by its own silhouette).
  o.mask_choices = {true};
  const tmpl::TrainResult r = tmpl::train_template(backend, o, nullptr);
  ASSERT_FALSE(r.model.templates.empty());
  EXPECT_EQ(r.model.codebook.size(), 15u);
  EXPECT_EQ(r.model.asc.min_kinds, 8);
  EXPECT_GT(r.report["training"]["person_windows"].get<int>(), 20);

  std::vector<float> people, objects;
  std::map<uint64_t, std::string> held_out;
  for (uint64_t seed : {4301, 4302, 4303}) held_out[seed] = simulated("overhead", seed, 2);
  for (uint64_t seed : {4301, 4302, 4303}) {
    const SimDataset d = open_dataset(held_out[seed]);
    people_scores(d, r.model, people);
    object_scores(d, seed, r.model, objects);
  }
  ASSERT_GE(people.size(), 8u);
  ASSERT_GE(objects.size(), 6u);
  // At least three in four (person, object) pairs ordered rightly; chance orders one in two.
  EXPECT_GT(separation(people, objects), 0.75) << ::testing::PrintToString(people) << " vs "
                                               << ::testing::PrintToString(objects);

  // And the detector with the model finds most of the held-out people at IoU 0.5.
  const SimDataset d = open_dataset(held_out[4301]);
  tmpl::Detector det(backend, r.model);
  det.learn(read_background_views(d));
  int found = 0, people_seen = 0;
  for (int f = 0; f < 2; ++f) {
    const tmpl::FrameResult fr = det.detect(read_stereo_pair(d.frames[f].path("left"), d.frames[f].path("right")),
                                            *d.camera.stereo, *d.truth.ground_plane);
    for (const Detection& t : d.truth.frames.at(f).detections) {
      if (t.visible.value_or(1) < 0.5) continue;
      ++people_seen;
      found += std::any_of(fr.detections.begin(), fr.detections.end(),
                           [&](const Detection& p) { return box_iou(p.box, t.box) >= 0.5; });
    }
  }
  ASSERT_GT(people_seen, 4);
  EXPECT_GE(found, people_seen / 2);
}

}  // namespace
}  // namespace vkp
