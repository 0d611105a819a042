#include "sim/simulator.h"

#include <cstdio>

#include "sim/random.h"
#include "sim/truth.h"

namespace vkp::sim {

Scene scene_at(const Scenario& s, int frame) {
  Scene scene = s.scene;
  const double t = frame_time(s, frame);
  const Eigen::Vector2d camera = camera_pose(s, frame).translation.head<2>();
  for (const PersonPlan& plan : s.people) {
    const auto state = person_at(s, plan, t);
    if (!state) continue;
    const int owner = static_cast<int>(scene.people.size());
    scene.people.push_back({});
    const BodyPrims body = add_body(scene, plan.body, *state, owner);
    PersonInstance& p = scene.people.back();
    p.id = plan.id;
    p.height = plan.body.height;
    p.first_prim = body.first;
    p.end_prim = body.end;
    p.extent = body.extent;
    p.pose = pose_name(*state, camera);
    p.facing_deg = facing_deg(*state, camera);
  }
  return scene;
}

namespace {

DepthFrame to_depth_frame(std::vector<float> metres, const Intrinsics& k) {
  DepthFrame f;
  f.width = k.width;
  f.height = k.height;
  f.depth_m = std::move(metres);
  f.camera = k;
  return f;
}

std::string name(int frame, const char* kind) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%06d_%s.png", frame, kind);
  return buf;
}

void render_depth_sensor(const Scenario& s, const View& view, RenderedFrame& out) {
  const Intrinsics& k = s.setup.depth.intrinsics();
  const uint64_t seed = sensor_seed(s);
  switch (s.depth_sensor) {
    case DepthSensor::kKinect: {
      std::mt19937_64 noise = make_rng(seed, out.index, Stream::kDepthNoise);
      std::mt19937_64 colour = make_rng(seed, out.index, Stream::kColorNoise);
      out.depth = to_depth_frame(kinect_depth(out.scene, out.view, k.fx, s.kinect, noise), k);
      out.color = color_image(out.scene, out.view, s.shading, colour);
      break;
    }
    case DepthSensor::kTof: {
      std::mt19937_64 noise = make_rng(seed, out.index, Stream::kDepthNoise);
      TofFrame t = tof_measure(out.scene, out.view, view, s.tof, noise);
      out.depth = to_depth_frame(std::move(t.depth_m), k);
      out.amplitude = cv::Mat(k.height, k.width, CV_16UC1, t.amplitude.data()).clone();
      break;
    }
    case DepthSensor::kStereo: {
      std::mt19937_64 ln = make_rng(seed, out.index, Stream::kLeftNoise);
      std::mt19937_64 rn = make_rng(seed, out.index, Stream::kRightNoise);
      out.depth = to_depth_frame(out.view.depth, k);
      out.left = grey_image(out.scene, out.view, s.shading, ln);
      const GBuffer right = render(out.scene, right_view(view, s.stereo.baseline_m));
      out.right = grey_image(out.scene, right, s.shading, rn);
      out.right_labels = person_labels(out.scene, right);
      out.disparity = true_disparity16(out.view, k.fx, s.stereo.baseline_m);
      break;
    }
  }
}

}  // namespace

RenderedFrame render_frame(const Scenario& s, int frame) {
  RenderedFrame out;
  out.index = frame;
  out.scene = scene_at(s, frame);
  const View view = depth_view(s, frame);
  out.view = render(out.scene, view);
  render_depth_sensor(s, view, out);
  if (s.has_thermal) {
    std::mt19937_64 pattern = make_rng(sensor_seed(s), kWholeRun, Stream::kThermalPattern);
    std::mt19937_64 noise = make_rng(sensor_seed(s), frame, Stream::kThermalNoise);
    const GBuffer seen = render(out.scene, thermal_view(s, frame));
    out.thermal = thermal_image(out.scene, seen, s.thermal, pattern, noise);
    out.thermal_labels = person_labels(out.scene, seen);
  }
  out.labels = person_labels(out.scene, out.view);
  out.truth = frame_truth(out.scene, out.view, out.depth.depth_m, view, frame, name(frame, "depth"));
  out.truth.time_s = frame_time(s, frame);
  if (s.path) out.truth.camera_to_world = view.camera_to_world;  // a fixed camera's pose is in camera.yml
  return out;
}

std::vector<std::pair<std::string, std::string>> frame_files(const Scenario& s, int frame) {
  std::vector<std::pair<std::string, std::string>> f = {{"depth", name(frame, "depth")}};
  switch (s.depth_sensor) {
    case DepthSensor::kKinect: f.push_back({"color", name(frame, "color")}); break;
    case DepthSensor::kTof: f.push_back({"amplitude", name(frame, "amplitude")}); break;
    case DepthSensor::kStereo:
      f.push_back({"left", name(frame, "left")});
      f.push_back({"right", name(frame, "right")});
      f.push_back({"disparity", name(frame, "disparity")});
      break;
  }
  if (s.has_thermal) {
    f.push_back({"thermal", name(frame, "thermal")});
    f.push_back({"thermal_labels", name(frame, "thermal_labels")});
  }
  f.push_back({"labels", name(frame, "labels")});
  return f;
}

}  // namespace vkp::sim
