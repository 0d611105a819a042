// vkpeople ground: the floor plane found automatically in one depth frame.
#include <cstdio>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/floor/floor_plane_estimator.h"
#include <vkpeople/io.hpp>
#include "host/cli/commands.h"

namespace vkp::cli {

namespace {

struct GroundOptions {
  std::string input;
  std::optional<std::string> camera;
  bool json = false;
};

void print_text(const DepthFrame& frame, const FloorPlaneEstimate& e) {
  const Eigen::Vector4d& p = e.plane.coeffs;
  std::printf("%s: floor %.5f x %+.5f y %+.5f z %+.5f = 0: camera %.3f m above it, tilted %.2f deg down; "
              "%zu of %zu sampled points on it (rms %.1f mm)\n",
              frame.source.c_str(), p[0], p[1], p[2], p[3], e.plane.camera_height(), e.plane.tilt_deg(), e.inliers,
              e.samples, 1000 * e.rms_m);
}

int run_ground(const GroundOptions& o) {
  const DepthFrame frame = load_depth_frame(o.input, o.camera);
  const FloorPlaneOptions options;
  const auto floor = estimate_floor_plane(frame, options);
  char why[160];
  std::snprintf(why, sizeof why, "no plane below the camera within %.0f deg of the image's up direction is supported "
                "by %.1f%% of the sampled points", options.max_angle_from_up_deg, 100 * options.min_support);
  require(floor.has_value(), o.input + ": no floor plane found (" + why + ")");
  if (!o.json) {
    print_text(frame, *floor);
    return 0;
  }
  const Eigen::Vector4d& p = floor->plane.coeffs;
  const nlohmann::json j = {{"source", frame.source},
                            {"ground_plane", {p[0], p[1], p[2], p[3]}},
                            {"camera_height", floor->plane.camera_height()},
                            {"tilt_deg", floor->plane.tilt_deg()},
                            {"inliers", floor->inliers},
                            {"support", floor->support},
                            {"samples", floor->samples},
                            {"rms_m", floor->rms_m}};
  std::cout << j.dump(2) << "\n";
  return 0;
}

CommandRunner add_ground_command(CLI::App& app) {
  auto o = std::make_shared<GroundOptions>();
  CLI::App* cmd = app.add_subcommand("ground", "the floor plane found in a depth frame");
  cmd->add_option("--input", o->input, "depth frame: organized .pcd, or 16-bit depth .png with --camera")->required();
  cmd->add_option("--camera", o->camera, "camera file (OpenCV YAML/JSON) for a depth PNG, or to override a PCD's");
  cmd->add_flag("--json", o->json, "print JSON");
  return [o] { return run_ground(*o); };
}

const CommandRegistration kRegistration("ground", add_ground_command);

}  // namespace
}  // namespace vkp::cli
