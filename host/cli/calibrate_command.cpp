// vkpeople calibrate stereo-thermal: the thermal camera's pose and focal length relative to the
// stereo rig from marker correspondences (seed 002, docs/methods/stereo_thermal.md).
#include <cstdio>
#include <iostream>
#include <optional>
#include <regex>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/geometry/stereo_thermal_calibration.h"
#include "engine/io/thermal_points_csv.h"
#include <vkpeople/io.hpp>
#include "host/cli/commands.h"

namespace vkp::cli {

namespace {

struct StereoThermalOptions {
  std::string points;
  std::optional<std::string> camera;
  std::optional<std::string> out;
  std::optional<std::string> thermal_size;
  bool json = false;
  bool linear = false;
};

struct Size {
  int width = 0, height = 0;
};

Size parse_size(const std::string& text) {
  std::smatch m;
  static const std::regex size_re(R"((\d{1,5})x(\d{1,5}))");
  require(std::regex_match(text, m, size_re), "--thermal-size: expected WxH in pixels (e.g. 320x240), got '" + text + "'");
  const Size s{std::stoi(m[1]), std::stoi(m[2])};
  require(s.width > 0 && s.height > 0 && s.width <= 8192 && s.height <= 8192,
          "--thermal-size: must be 1..8192 pixels on each side");
  return s;
}

// The thermal image size --out writes: --thermal-size, else the --camera file's thermal section.
std::optional<Size> thermal_size(const StereoThermalOptions& o, const std::optional<CameraSetup>& setup) {
  if (o.thermal_size) return parse_size(*o.thermal_size);
  if (setup && setup->thermal) return Size{setup->thermal->camera.width(), setup->thermal->camera.height()};
  return std::nullopt;
}

nlohmann::json registration_json(const ThermalRegistration& r) {
  const Eigen::Matrix3d& m = r.to_thermal.rotation;
  const Eigen::Vector3d& t = r.to_thermal.translation;
  return {{"rotation", {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}}},
          {"translation", {t.x(), t.y(), t.z()}},
          {"focal", r.focal},
          {"principal_point", {r.principal_point.x(), r.principal_point.y()}},
          {"rms_px", r.rms_px}};
}

void print_registration(const char* what, const ThermalRegistration& r) {
  const Eigen::AngleAxisd aa(r.to_thermal.rotation);
  const Eigen::Vector3d& t = r.to_thermal.translation;
  std::printf("%s: rotation %.3f deg about (%.3f, %.3f, %.3f), translation (%.4f, %.4f, %.4f) m, focal %.2f px, "
              "principal point (%.2f, %.2f) px, rms %.3f px\n",
              what, aa.angle() * 180 / M_PI, aa.axis().x(), aa.axis().y(), aa.axis().z(), t.x(), t.y(), t.z(), r.focal,
              r.principal_point.x(), r.principal_point.y(), r.rms_px);
}

CameraSetup with_thermal(CameraSetup setup, const ThermalRegistration& r, const Size& size) {
  const Intrinsics k{r.focal, r.focal, r.principal_point.x(), r.principal_point.y(), size.width, size.height};
  setup.thermal = ThermalCamera{PinholeCamera(k), r.to_thermal};
  return setup;
}

StereoThermalCalibration calibrate(const StereoThermalOptions& o, const std::optional<CameraSetup>& setup) {
  const std::vector<ThermalCorrespondence> points = read_thermal_points_csv(o.points);
  std::optional<Eigen::Vector2d> pp;
  if (setup && setup->thermal) {
    const Intrinsics& k = setup->thermal->camera.intrinsics();
    pp = Eigen::Vector2d(k.cx, k.cy);
  }
  try {
    return calibrate_stereo_thermal(points, pp);
  } catch (const Error& e) {
    throw Error(o.points + ": " + e.what(), e.code());
  }
}

int run_stereo_thermal(const StereoThermalOptions& o) {
  std::optional<CameraSetup> setup;
  if (o.camera) setup = read_camera_setup(*o.camera);
  std::optional<Size> size;
  if (o.out) {
    require(setup.has_value(), "--out: needs --camera (the setup the calibrated thermal section is written into)");
    size = thermal_size(o, setup);
    require(size.has_value(), "--out: needs the thermal image size: give --thermal-size WxH (" + *o.camera +
                                  " has no thermal section)");
  }
  const StereoThermalCalibration c = calibrate(o, setup);
  const ThermalRegistration& result = o.linear ? c.linear : c.refined;
  if (o.out) write_camera_setup(*o.out, with_thermal(*setup, result, *size));
  if (o.json) {
    nlohmann::json j = registration_json(result);
    j["linear"] = registration_json(c.linear);
    j["principal_point_given"] = c.principal_point_given;
    std::cout << j.dump(2) << "\n";
  } else {
    print_registration(o.linear ? "linear (seed 002)" : "refined", result);
    if (!o.linear) print_registration("linear (seed 002)", c.linear);
  }
  return 0;
}

CommandRunner add_stereo_thermal(CLI::App& calibrate) {
  auto o = std::make_shared<StereoThermalOptions>();
  CLI::App* cmd = calibrate.add_subcommand(
      "stereo-thermal", "the thermal camera's pose and focal length relative to the stereo rig (seed 002, eqs. 46-63)");
  cmd->add_option("--points", o->points, "correspondences CSV: header x,y,z,u,v (stereo point in m, thermal pixel)")
      ->required();
  cmd->add_option("--camera", o->camera,
                  "camera file: its thermal section gives the principal point (else it is estimated) and the size");
  cmd->add_option("--out", o->out, "write --camera's setup with the calibrated thermal section (.yml, .yaml, .json)")
      ->check(writable_output_file());
  cmd->add_option("--thermal-size", o->thermal_size, "thermal image size WxH for --out (default: --camera's)");
  cmd->add_flag("--linear", o->linear, "report and write the seed's linear solution instead of the refined one");
  cmd->add_flag("--json", o->json, "print JSON");
  return [o] { return run_stereo_thermal(*o); };
}

CommandRunner add_calibrate_command(CLI::App& app) {
  CLI::App* calibrate = app.add_subcommand("calibrate", "Calibrate a sensor head from recorded correspondences");
  calibrate->require_subcommand(1);
  return add_stereo_thermal(*calibrate);
}

const CommandRegistration kRegistration("calibrate", add_calibrate_command);

}  // namespace
}  // namespace vkp::cli
