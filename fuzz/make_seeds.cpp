// Writes the seed corpora fuzz/corpus/<target>/seed-* with the project's own writers (and
// OpenCV's, for the formats a user's tools write): tiny 4x3 frames in every encoding the readers
// take, camera files in each form, detections, models, frame lists and datasets.
//   build-fuzz/bin/make_fuzz_seeds fuzz/corpus
// Regression inputs (regression-*) are kept beside the seeds and never rewritten here.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <vkpeople/io.hpp>

#include "engine/io/file_io.h"
#include "engine/planview/planview_model.h"
#include "engine/slices/slices_model.h"
#include "engine/template_asc/template_model.h"
#include "engine/thermal/thermal_model.h"
#include "engine/io/thermal_points_csv.h"
#include "engine/rdsf/rdsf_model.h"
#include "fuzz/fuzz_support.h"

namespace fs = std::filesystem;

namespace {

const vkp::Intrinsics kCamera{3.5, 3.5, 1.5, 1.0, 4, 3};

fs::path g_root;
fs::path g_work;

std::string bytes_of(const fs::path& p) { return vkp::read_file_bytes(p.string()); }

void seed(const std::string& target, const std::string& name, const std::string& bytes) {
  const fs::path dir = g_root / target;
  fs::create_directories(dir);
  std::ofstream(dir / ("seed-" + name), std::ios::binary | std::ios::trunc) << bytes;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? std::string(vkp::fuzz::kPartMarker) : "") + parts[i];
  return out;
}

// Writes with `write` into a scratch file named `name` and returns its bytes.
template <typename Write>
std::string written(const std::string& name, Write write) {
  const fs::path p = g_work / name;
  write(p.string());
  return bytes_of(p);
}

std::string image(const std::string& name, const cv::Mat& img) {
  return written(name, [&](const std::string& p) { cv::imwrite(p, img); });
}

vkp::DepthFrame depth_frame() {
  vkp::DepthFrame f;
  f.width = kCamera.width;
  f.height = kCamera.height;
  f.depth_m = {1.0f, 1.5f, 2.0f, 2.5f, 0.0f, 3.0f, 1.2f, 1.4f, 1.6f, 1.8f, 2.2f, 2.4f};
  return f;
}

vkp::OrganizedCloud cloud(bool rgb) {
  const vkp::DepthFrame d = depth_frame();
  vkp::OrganizedCloud c;
  c.width = d.width;
  c.height = d.height;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const size_t i = static_cast<size_t>(v) * c.width + u;
      const float z = d.depth_m[i] > 0 ? d.depth_m[i] : std::numeric_limits<float>::quiet_NaN();
      c.x.push_back(static_cast<float>((u - kCamera.cx) * z / kCamera.fx));
      c.y.push_back(static_cast<float>((v - kCamera.cy) * z / kCamera.fy));
      c.z.push_back(z);
      if (rgb) c.rgb.insert(c.rgb.end(), {static_cast<uint8_t>(40 * u), static_cast<uint8_t>(80 * v), 200});
    }
  return c;
}

void pcd_seeds() {
  const std::pair<vkp::PcdEncoding, const char*> encodings[] = {
      {vkp::PcdEncoding::Ascii, "ascii"}, {vkp::PcdEncoding::Binary, "binary"}, {vkp::PcdEncoding::BinaryCompressed, "binary-compressed"}};
  for (const auto& e : encodings)
    for (bool rgb : {false, true})
      seed("pcd_reader_fuzz", std::string(e.second) + (rgb ? "-rgba" : "-xyz") + ".pcd",
           written("c.pcd", [&](const std::string& p) { vkp::write_pcd(p, cloud(rgb), e.first); }));
  // PCL's other layouts: an F-typed rgb, a field to step over, COUNT > 1, a v0.6 header.
  seed("pcd_reader_fuzz", "pcl-rgb-float-extra-fields.pcd",
       "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb normal_x curvature\nSIZE 4 4 4 4 4 8\nTYPE F F F F F F\n"
       "COUNT 1 1 1 1 3 1\nWIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n"
       "0 0 1 4808501 0 0 1 0.5\n0.1 0 1 4808501 0 0 1 0.5\n0 0.1 1 4808501 0 0 1 0.5\nnan nan nan 0 0 0 0 0\n");
  seed("pcd_reader_fuzz", "v06-header.pcd",
       "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nDATA ascii\n0 0 1\n0.1 0 1\n0 0.1 1\n0.1 0.1 1\n");
}

std::string camera_yaml() { return written("c.yml", [](const std::string& p) { vkp::write_camera_file(p, kCamera); }); }
std::string camera_json() { return written("c.json", [](const std::string& p) { vkp::write_camera_file(p, kCamera); }); }

vkp::CameraSetup full_setup() {
  vkp::CameraSetup s{vkp::PinholeCamera(kCamera, vkp::Distortion{0.1, -0.01, 0.001, 0.002, 0.0})};
  s.stereo = vkp::StereoRig{s.depth, 0.12};
  vkp::Pose to_thermal;
  to_thermal.translation = {0.05, 0, 0};
  s.thermal = vkp::ThermalCamera{vkp::PinholeCamera(vkp::Intrinsics{2.5, 2.5, 1.0, 0.5, 3, 2}), to_thermal};
  vkp::Pose to_world;
  to_world.rotation << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  to_world.translation = {0, 0, 1.2};
  s.camera_to_world = to_world;
  return s;
}

// The form OpenCV's calibration tools write: camera_matrix and distortion_coefficients matrices.
std::string opencv_calibration(const std::string& name) {
  return written(name, [](const std::string& p) {
    cv::FileStorage fs(p, cv::FileStorage::WRITE);
    fs << "image_width" << kCamera.width << "image_height" << kCamera.height;
    fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << kCamera.fx, 0, kCamera.cx, 0, kCamera.fy, kCamera.cy, 0, 0, 1);
    fs << "distortion_coefficients" << cv::Mat::zeros(1, 5, CV_64F);
  });
}

void camera_seeds() {
  const std::string t = "camera_file_fuzz";
  seed(t, "plain.yml", camera_yaml());
  seed(t, "plain.json", camera_json());
  for (const char* ext : {"yml", "json"}) {
    const std::string name = std::string("c.") + ext;
    seed(t, std::string("setup.") + ext, written(name, [](const std::string& p) { vkp::write_camera_setup(p, full_setup()); }));
  }
  for (const char* ext : {"yml", "json", "xml"}) seed(t, std::string("calibration.") + ext, opencv_calibration(std::string("c.") + ext));
  seed(t, "hand-written.yml", "%YAML:1.0\n# a hand-written camera\nfx: 3.5\nfy: 3.5\ncx: 1.5\ncy: 1\nwidth: 4\nheight: 3\n"
                              "stereo:\n  baseline: 0.1\ndistortion: [0, 0, 0, 0, 0]\n");
}

void depth_pair_seeds() {
  const std::string png = written("d.png", [](const std::string& p) { vkp::write_depth_png(p, depth_frame()); });
  seed("depth_png_camera_fuzz", "yaml-camera", joined({camera_yaml(), png}));
  seed("depth_png_camera_fuzz", "json-camera", joined({camera_json(), png}));
}

cv::Mat grey() { return (cv::Mat_<uint8_t>(3, 4) << 0, 30, 60, 90, 120, 150, 180, 210, 240, 255, 1, 2); }

cv::Mat colour() {
  cv::Mat c(3, 4, CV_8UC3);
  for (int i = 0; i < 12; ++i) c.at<cv::Vec3b>(i / 4, i % 4) = cv::Vec3b(20 * i, 255 - 20 * i, 7 * i);
  return c;
}

void image_seeds() {
  const std::string s = "stereo_views_fuzz";
  for (const char* ext : {"png", "pgm"}) {
    const std::string name = std::string("g.") + ext;
    seed(s, std::string("grey-pair.") + ext, joined({image(name, grey()), image(name, grey() + 5)}));
  }
  seed(s, "colour-pair.ppm", joined({image("c.ppm", colour()), image("c.ppm", colour())}));
  seed(s, "grey-alone.jpg", image("g.jpg", grey()));
  vkp::DisparityMap d{{4, 3}, {0, 16, 32, 48, 64, 80, 96, 112, 128, 144, 160, 176}};
  seed(s, "disparity.png", written("d.png", [&](const std::string& p) { vkp::write_disparity_png(p, d); }));

  const std::string t = "sensor_images_fuzz";
  cv::Mat kelvin(3, 4, CV_16UC1);
  for (int i = 0; i < 12; ++i) kelvin.at<uint16_t>(i / 4, i % 4) = static_cast<uint16_t>(29315 + 100 * i);
  seed(t, "thermal-16bit.png", image("t.png", kelvin));
  seed(t, "thermal-16bit.pgm", image("t.pgm", kelvin));
  seed(t, "thermal-8bit.png", image("t.png", grey()));
  seed(t, "infrared.jpg", image("t.jpg", colour()));
  seed(t, "colour.png", image("c.png", colour()));
  seed(t, "colour.ppm", image("c.ppm", colour()));
  seed(t, "bitmap.pbm", "P1\n4 3\n1010\n0101\n1100\n");
}

void detections_seeds() {
  vkp::DetectionsFile f;
  f.camera = kCamera;
  f.ground_plane = vkp::FloorPlane{{0, -1, 0, 1.2}};
  f.backend = "cpu";
  f.timing_ms = vkp::TimingStats{1.5, 2.0, 3};
  vkp::FrameDetections fr;
  fr.frame = 0;
  fr.source = "frame.pcd";
  fr.time_s = 0.1;
  fr.camera_to_world = full_setup().camera_to_world;
  vkp::Detection d;
  d.center = {0.1, 0.2, 2.5};
  d.height = 1.7;
  d.box = {1, 0, 2, 3};
  d.score = 0.9;
  d.method = "rdsf";
  d.track_id = 4;
  d.velocity = Eigen::Vector3d(0.5, 0, 0);
  d.sources.push_back(vkp::DetectionSource{0, "rdsf", {0.1, 0.2, 2.5}, 0.9});
  d.id = 7;
  d.visible = 0.8;
  d.facing_deg = 30;
  d.pose = "walking";
  fr.detections = {d, vkp::Detection{}};
  f.frames = {fr, vkp::FrameDetections{1, "frame1.pcd", {}, {}, {}}};
  seed("detections_fuzz", "detections.json", vkp::detections_to_json(f, 1));
  seed("detections_fuzz", "recorded-truth.json",
       R"({"frames": [{"name": "a", "depth": "a/depth.png", "camera": "a/camera.yml", "persons": [)"
       R"({"box": [2, 0, 1, 3], "center_depth_m": 2.5, "truncated": false, "occluded": false}]},)"
       R"( {"name": "b", "persons": [{"box": [0, 0, 1, 2], "center_depth_m": 1.5, "truncated": true}]}]})" "\n");
}

void model_seeds(const fs::path& repo_model) {
  vkp::rdsf::Model small;
  small.lut_bins = 4;
  small.threshold = 0.25f;
  small.weak = {{3, 17, {0.1f, -0.2f, 0.3f, -0.4f}, -1.5f}, {491, 0, {1, 2, 3, 4}, -std::numeric_limits<float>::infinity()}};
  seed("rdsf_model_fuzz", "small.json", written("m.json", [&](const std::string& p) { vkp::rdsf::write_model(p, small); }));
  // models/rdsf.json cut to its first weak classifiers: the real settings at a seed's size.
  vkp::rdsf::Model real = vkp::rdsf::read_model(repo_model.string());
  real.weak.resize(std::min<size_t>(real.weak.size(), 3));
  seed("rdsf_model_fuzz", "rdsf-first-3.json", written("m.json", [&](const std::string& p) { vkp::rdsf::write_model(p, real); }));
}

// A plan-view model with one support vector per class, and the shipped one cut to the support
// vectors its decision functions name first.
vkp::planview::Model small_planview() {
  vkp::planview::Model m;
  m.scale_min.assign(16, 0.0);
  m.scale_max.assign(16, 1.0);
  m.svm.gamma = 0.5;
  for (int c = 0; c < 3; ++c) m.svm.support_vectors.push_back(std::vector<double>(16, c - 1.0));
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      vkp::planview::DecisionFunction f;
      f.classes[0] = i;
      f.classes[1] = j;
      f.rho = 0.1;
      f.alpha = {1.0, -1.0};
      f.index = {i, j};
      m.svm.decisions.push_back(f);
    }
  return m;
}

void planview_model_seeds(const fs::path& repo_model) {
  const vkp::planview::Model small = small_planview();
  seed("planview_model_fuzz", "small.json",
       written("m.json", [&](const std::string& p) { vkp::planview::write_model(p, small); }));
  if (!fs::exists(repo_model)) return;
  vkp::planview::Model real = vkp::planview::read_model(repo_model.string());
  constexpr size_t kKeep = 4;
  real.svm.support_vectors.resize(std::min(real.svm.support_vectors.size(), kKeep));
  for (auto& f : real.svm.decisions) {
    vkp::planview::DecisionFunction kept = f;
    kept.alpha.clear();
    kept.index.clear();
    for (size_t k = 0; k < f.index.size(); ++k)
      if (static_cast<size_t>(f.index[k]) < kKeep) kept.alpha.push_back(f.alpha[k]), kept.index.push_back(f.index[k]);
    f = kept;
  }
  seed("planview_model_fuzz", "planview-first-4.json",
       written("m.json", [&](const std::string& p) { vkp::planview::write_model(p, real); }));
}

void frame_list_seeds() {
  seed("frame_list_fuzz", "depth-png.json",
       R"({"frames": [{"name": "one", "depth": "depth.png", "camera": "camera.yml", "time_s": 0.5},)"
       R"( {"depth": "depth.png", "camera": "camera.yml", "time_s": null}]})" "\n");
  seed("frame_list_fuzz", "pcd.json", R"({"frames": [{"depth": "cloud.pcd", "camera": "camera.yml"}]})" "\n");
}

void dataset_seeds() {
  const std::string scenario =
      R"({"scenario": "fuzz", "seed": 1, "frames": 2, "fps": 10.0, "depth_sensor": "kinect_v1",)"
      R"( "sensors": ["kinect_v1"], "frame_files": ["depth", "color"], "frame_file_pattern": "NNNNNN_<kind>.png"})";
  vkp::DetectionsFile truth;
  truth.camera = kCamera;
  vkp::Detection d;
  d.center = {0.1, 0.2, 2.5};
  d.id = 1;
  d.visible = 1.0;
  truth.frames = {vkp::FrameDetections{0, "000000_depth.png", {d}, 0.0, full_setup().camera_to_world},
                  vkp::FrameDetections{1, "000001_depth.png", {d}, 0.1, {}}};
  seed("dataset_fuzz", "two-frames", joined({scenario, camera_yaml(), vkp::detections_to_json(truth, 1)}));
  seed("dataset_fuzz", "several-cameras", joined({R"({"cameras": ["cam0", "cam1"]})", "", ""}));
}

}  // namespace

// The default depth-slice model and the shipped one.
void slices_model_seeds(const fs::path& repo_model) {
  seed("slices_model_fuzz", "defaults.json",
       written("m.json", [](const std::string& p) { vkp::slices::write_model(p, vkp::slices::Model{}); }));
  if (!fs::exists(repo_model)) return;
  const vkp::slices::Model real = vkp::slices::read_model(repo_model.string());
  seed("slices_model_fuzz", "slices.json", written("m.json", [&](const std::string& p) { vkp::slices::write_model(p, real); }));
}

// A small template model (one template, three codes) and the shipped one.
void template_model_seeds(const fs::path& repo_model) {
  vkp::tmpl::Model small;
  vkp::tmpl::PoseTemplate t;
  t.pose = "walking";
  for (int k = 0; k < vkp::kTemplateFeatureLength; ++k) t.feature[k] = static_cast<float>(k % 4) / 3.0f;
  t.samples = 1;
  small.templates = {t};
  small.codebook = {1, 72, 510};
  small.asc.min_kinds = 2;
  seed("template_model_fuzz", "small.json",
       written("m.json", [&](const std::string& p) { vkp::tmpl::write_model(p, small); }));
  if (!fs::exists(repo_model)) return;
  const vkp::tmpl::Model real = vkp::tmpl::read_model(repo_model.string());
  seed("template_model_fuzz", "template.json",
       written("m.json", [&](const std::string& p) { vkp::tmpl::write_model(p, real); }));
}

// A one-part thermal model, the shipped one, and a few correspondences.
void thermal_seeds(const fs::path& repo_model) {
  vkp::thermal::Model small;
  small.intensity = vkp::thermal::Part{{{200, 60, 100, 255}}, {}};
  small.fusion = vkp::thermal::Fusion{0.1, 0.2};
  seed("thermal_model_fuzz", "small.json", written("m.json", [&](const std::string& p) { vkp::thermal::write_model(p, small); }));
  if (fs::exists(repo_model)) {
    const vkp::thermal::Model real = vkp::thermal::read_model(repo_model.string());
    seed("thermal_model_fuzz", "thermal.json",
         written("m.json", [&](const std::string& p) { vkp::thermal::write_model(p, real); }));
  }
  std::vector<vkp::ThermalCorrespondence> points;
  for (int i = 0; i < 9; ++i)
    points.push_back({Eigen::Vector3d(0.1 * i - 0.4, 0.05 * (i % 3), 2.0 + 0.1 * i), Eigen::Vector2d(100.0 + 7 * i, 90.5 + i)});
  seed("thermal_points_fuzz", "nine.csv", vkp::thermal_points_csv(points));
  seed("thermal_points_fuzz", "crlf.csv", "x,y,z,u,v\r\n 0.1, 0.2 ,2,100,100\r\n\r\n");
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds CORPUS_DIR (fuzz/corpus)\n");
    return 2;
  }
  g_root = argv[1];
  g_work = vkp::fuzz::scratch_dir();
  try {
    pcd_seeds();
    camera_seeds();
    depth_pair_seeds();
    image_seeds();
    detections_seeds();
    model_seeds(fs::path(VKP_SOURCE_DIR) / "models" / "rdsf.json");
    planview_model_seeds(fs::path(VKP_SOURCE_DIR) / "models" / "planview.json");
    slices_model_seeds(fs::path(VKP_SOURCE_DIR) / "models" / "slices.json");
    template_model_seeds(fs::path(VKP_SOURCE_DIR) / "models" / "template.json");
    thermal_seeds(fs::path(VKP_SOURCE_DIR) / "models" / "thermal.json");
    frame_list_seeds();
    dataset_seeds();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
