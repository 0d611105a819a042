#include "sim/dataset_writer.h"

#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "engine/io/file_io.h"
#include "engine/io/thermal_points_csv.h"
#include "sim/background_views.h"
#include "sim/simulator.h"
#include "sim/truth.h"

namespace vkp::sim {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* sensor_name(DepthSensor d) {
  switch (d) {
    case DepthSensor::kKinect: return "kinect_v1";
    case DepthSensor::kTof: return "tof";
    case DepthSensor::kStereo: return "stereo";
  }
  return "";
}

// What every scenario.json starts with: which run of the simulator made the dataset.
json run_json(const Scenario& s) {
  json j;
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["frames"] = s.frames;
  j["fps"] = s.fps;
  return j;
}

json noise_json(const Scenario& s) {
  json n;
  switch (s.depth_sensor) {
    case DepthSensor::kKinect:
      n["kinect_v1"] = {{"baseline_m", s.kinect.baseline_m}, {"disparity_sigma_px", s.kinect.disparity_sigma_px},
                        {"disparity_step_px", s.kinect.disparity_step_px}, {"min_range_m", s.kinect.min_range_m},
                        {"max_range_m", s.kinect.max_range_m}, {"min_cos_incidence", s.kinect.min_cos_incidence},
                        {"return_min", s.kinect.return_min}, {"dropout_blotch_px", s.kinect.dropout_blotch_px},
                        {"edge_jump", s.kinect.edge_jump}, {"edge_dropout", s.kinect.edge_dropout},
                        {"edge_bleed", s.kinect.edge_bleed},
                        {"margin", {{"left", s.kinect.margin.left}, {"top", s.kinect.margin.top},
                                    {"right", s.kinect.margin.right}, {"bottom", s.kinect.margin.bottom}}}};
      n["color"] = {{"noise_sigma", s.shading.noise_sigma}};
      break;
    case DepthSensor::kTof:
      n["tof"] = {{"sigma_ref_m", s.tof.sigma_ref_m}, {"amplitude_min", s.tof.amplitude_min},
                  {"max_range_m", s.tof.max_range_m}, {"min_range_m", s.tof.min_range_m},
                  {"modulation_hz", s.tof.modulation_hz}, {"multipath_block", s.tof.multipath_block},
                  {"edge_jump_m", s.tof.edge_jump_m}, {"mixed_pixel_probability", s.tof.mixed_pixel_probability},
                  {"amplitude_scale", s.tof.amplitude_scale}};
      break;
    case DepthSensor::kStereo:
      n["stereo"] = {{"baseline_m", s.stereo.baseline_m}, {"image_noise_sigma", s.shading.noise_sigma},
                     {"depth", "true depth of the left view, no noise"}};
      break;
  }
  if (s.has_thermal) n["thermal"] = {{"netd_k", s.thermal.netd_k}, {"column_sigma_k", s.thermal.column_sigma_k}};
  return n;
}

void check_out_dir(const fs::path& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  require(fs::is_directory(out, ec), "write_dataset out_dir: " + out.string() + " exists and is not a directory");
  const bool empty = fs::is_empty(out, ec);
  require(empty || fs::exists(out / "scenario.json", ec),
          "write_dataset out_dir: " + out.string() + " is not empty and holds no scenario.json; refusing to overwrite it");
}

fs::path sibling(const fs::path& out, const char* tag) {
  std::random_device rd;  // only names the scratch folder; nothing written depends on it
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06x", static_cast<unsigned>(rd()) & 0xffffffu);
  fs::path p = out;
  p += std::string(tag) + buf;
  return p;
}

void write_png(const fs::path& path, const cv::Mat& img) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), img);
  } catch (const cv::Exception& e) {
    throw Error(path.string() + ": cannot write PNG: " + e.err);
  }
  require(ok, path.string() + ": cannot write PNG");
}

void write_frame(const Scenario& s, const RenderedFrame& f, const fs::path& dir) {
  for (const auto& [kind, name] : frame_files(s, f.index)) {
    const fs::path p = dir / name;
    if (kind == "depth") write_depth_png(p.string(), f.depth);
    else if (kind == "color") write_png(p, f.color);
    else if (kind == "amplitude") write_png(p, f.amplitude);
    else if (kind == "left") write_png(p, f.left);
    else if (kind == "right") write_png(p, f.right);
    else if (kind == "disparity") write_png(p, f.disparity);
    else if (kind == "thermal") write_png(p, f.thermal);
    else if (kind == "labels") write_png(p, f.labels);
    else if (kind == "thermal_labels") write_png(p, f.thermal_labels);
  }
}

// Frames on `threads` workers; each frame's truth lands at its own index, so the order of
// completion does not matter.
std::vector<FrameDetections> write_frames(const Scenario& s, const fs::path& dir, const WriteOptions& o) {
  std::vector<FrameDetections> truth(s.frames);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex m;
  int done = 0;
  std::exception_ptr error;
  auto worker = [&] {
    for (int i = next++; i < s.frames && !failed; i = next++) {
      try {
        RenderedFrame f = render_frame(s, i);
        write_frame(s, f, dir);
        std::lock_guard<std::mutex> lock(m);
        truth[i] = std::move(f.truth);
        ++done;
        if (o.progress) o.progress(done, s.frames);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, o.threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return truth;
}

// The person-free views (stereo scenarios), for background subtraction.
void write_background(const Scenario& s, const fs::path& dir) {
  if (background_files(s).empty()) return;
  const BackgroundViews v = render_background_views(s);
  for (const auto& [kind, name] : background_files(s)) write_png(dir / name, kind == "background_left" ? v.left : v.right);
}

void write_text(const fs::path& path, const std::string& text) {
  write_file_atomically(path, text);
}

void write_metadata(const Scenario& s, const fs::path& dir, const std::vector<FrameDetections>& frames) {
  write_camera_setup((dir / "camera.yml").string(), s.setup);
  DetectionsFile truth;
  truth.camera = s.setup.depth.intrinsics();
  truth.ground_plane = ground_plane_of(s);
  truth.backend = "simulate";
  truth.frames = frames;
  write_detections((dir / "truth.json").string(), truth);
  write_text(dir / "scenario.json", scenario_json(s));
  if (s.board)
    write_thermal_points_csv((dir / "thermal_points.csv").string(),
                             board_correspondences(s.setup, *s.board, sensor_seed(s)));
}

// One camera's dataset folder; returns its truth frames.
std::vector<FrameDetections> write_camera_dataset(const Scenario& s, const fs::path& dir, const WriteOptions& o) {
  write_background(s, dir);
  const std::vector<FrameDetections> truth = write_frames(s, dir, o);
  write_metadata(s, dir, truth);
  return truth;
}

// The scenario.json of a multi-camera dataset: what the run was and where its cameras' folders are.
std::string cameras_json(const Scenario& s) {
  json j = run_json(s);
  json folders = json::array();
  for (int k = 0; k < s.cameras; ++k) folders.push_back(camera_folder(k));
  j["cameras"] = folders;
  j["truth_world"] = "truth_world.json";
  j["people"] = s.people.size();
  return j.dump(1) + "\n";
}

// DIR/camK/ per camera, each an ordinary dataset of its own, and DIR/truth_world.json.
void write_cameras(const Scenario& s, const fs::path& dir, const WriteOptions& o) {
  std::vector<std::vector<FrameDetections>> truth;
  std::vector<Pose> poses;
  for (int k = 0; k < s.cameras; ++k) {
    const Scenario camera = camera_scenario(s, k);
    const fs::path folder = dir / camera_folder(k);
    std::error_code ec;
    fs::create_directory(folder, ec);
    require(!ec, "write_dataset out_dir: cannot create " + folder.string() + ": " + ec.message());
    WriteOptions part = o;
    if (o.progress) part.progress = [&o, k, n = s.cameras](int done, int total) { o.progress(k * total + done, n * total); };
    truth.push_back(write_camera_dataset(camera, folder, part));
    poses.push_back(*camera.setup.camera_to_world);
  }
  write_detections((dir / "truth_world.json").string(), world_truth(truth, poses));
  write_text(dir / "scenario.json", cameras_json(s));
}

// DIR.tmp-* becomes DIR; a dataset already at DIR moves aside first and is removed after.
void move_into_place(const fs::path& tmp, const fs::path& out) {
  std::error_code ec;
  fs::path old;
  if (fs::exists(out, ec)) {
    old = sibling(out, ".old-");
    fs::rename(out, old, ec);
    require(!ec, "write_dataset out_dir: cannot move the old dataset " + out.string() + " aside: " + ec.message());
  }
  fs::rename(tmp, out, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, out);
    throw Error("write_dataset out_dir: cannot rename " + tmp.string() + " to " + out.string() + ": " + ec.message());
  }
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace

std::string camera_folder(int k) { return "cam" + std::to_string(k); }

FloorPlane ground_plane_of(const Scenario& s) {
  const Pose& p = *s.setup.camera_to_world;
  const Eigen::Vector3d n = p.rotation.transpose() * Eigen::Vector3d::UnitZ();
  return FloorPlane{{n.x(), n.y(), n.z(), p.translation.z()}};
}

std::string scenario_json(const Scenario& s) {
  json j = run_json(s);
  j["depth_sensor"] = sensor_name(s.depth_sensor);
  json sensors = json::array({sensor_name(s.depth_sensor)});
  if (s.has_thermal) sensors.push_back("thermal");
  j["sensors"] = sensors;
  j["noise"] = noise_json(s);
  json files = json::array();
  for (const auto& [kind, name] : frame_files(s, 0)) files.push_back(kind);
  j["frame_files"] = files;
  j["frame_file_pattern"] = "NNNNNN_<kind>.png";
  if (!background_files(s).empty()) {
    json bg;
    for (const auto& [kind, name] : background_files(s)) bg[kind] = name;
    j["background_files"] = bg;
  }
  j["people"] = s.people.size();
  if (s.board) {
    const CalibrationBoardParams& b = *s.board;
    j["calibration_board"] = {{"file", "thermal_points.csv"},
                              {"markers", {b.cols, b.rows}},
                              {"pitch_m", b.pitch_m},
                              {"poses", b.poses},
                              {"depth_m", {b.near_m, b.far_m}},
                              {"stereo_sigma_px", b.stereo_sigma_px},
                              {"thermal_sigma_px", b.thermal_sigma_px},
                              {"model", "markers placed geometrically, not rendered"}};
  }
  if (s.path) {
    const RobotPath& p = *s.path;
    j["camera_path"] = {{"model", "ellipse, facing the way it drives"},
                        {"centre", {p.centre.x(), p.centre.y()}},
                        {"radius_x", p.radius_x},
                        {"radius_y", p.radius_y},
                        {"phase_rad", p.phase},
                        {"rate_rad_s", p.rate},
                        {"height_m", p.height},
                        {"tilt_rad", p.tilt}};
  }
  if (s.cameras > 1) {
    j["camera"] = camera_folder(s.camera);
    j["camera_count"] = s.cameras;
  }
  return j.dump(1) + "\n";
}

void write_dataset(const Scenario& s, const std::string& out_dir, const WriteOptions& o) {
  require(s.frames >= 1, "Scenario::frames: must be at least 1");
  fs::path out = fs::path(out_dir).lexically_normal();
  if (out.has_filename() == false) out = out.parent_path();
  check_out_dir(out);
  std::error_code ec;
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  require(fs::is_directory(parent, ec), "write_dataset out_dir: " + out.string() + ": no directory " + parent.string());
  const fs::path tmp = sibling(out, ".tmp-");
  fs::create_directory(tmp, ec);
  require(!ec, "write_dataset out_dir: cannot create " + tmp.string() + ": " + ec.message());
  try {
    if (s.cameras > 1) write_cameras(s, tmp, o);
    else write_camera_dataset(s, tmp, o);
    move_into_place(tmp, out);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace vkp::sim
