// detect_people --input FILE [--camera FILE] [--backend auto|cpu|vulkan]
// The people in one depth frame (an organized .pcd, or a 16-bit depth .png with its camera
// file), printed as the detections JSON of DESIGN.md.
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

#include <vkpeople/vkpeople.hpp>

namespace {

struct Args {
  std::string input;
  std::optional<std::string> camera;
  vkp::BackendKind backend = vkp::BackendKind::Auto;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw vkp::Error(flag + ": needs a value");
    const std::string value = argv[++i];
    if (flag == "--input") a.input = value;
    else if (flag == "--camera") a.camera = value;
    else if (flag == "--backend" && value == "auto") a.backend = vkp::BackendKind::Auto;
    else if (flag == "--backend" && value == "cpu") a.backend = vkp::BackendKind::Cpu;
    else if (flag == "--backend" && value == "vulkan") a.backend = vkp::BackendKind::Vulkan;
    else throw vkp::Error(flag + " " + value + ": unknown option (see the top of detect_people.cpp)");
  }
  if (a.input.empty()) throw vkp::Error("--input: required");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  vkp::set_log_callback([](vkp::LogLevel level, std::string_view message) {
    if (level != vkp::LogLevel::Debug) std::cerr << "detect_people: " << message << "\n";
  });
  try {
    const Args args = parse(argc, argv);
    vkp::DetectorParams params;
    params.backend = vkp::create_backend(args.backend).backend;
    auto detector = vkp::PeopleDetector::create("rdsf", params);

    const vkp::DepthFrame depth = vkp::load_depth_frame(args.input, args.camera);
    const vkp::Detections found = detector->detect(vkp::SensorFrame::from_depth(depth));

    vkp::DetectionsFile out;
    out.camera = depth.camera;
    out.ground_plane = found.floor;
    out.backend = detector->backend().description;
    out.frames.push_back({0, args.input, found.people});
    std::cout << vkp::detections_to_json(out, 1) << "\n";
    return 0;
  } catch (const vkp::Error& e) {
    std::cerr << "detect_people: " << e.what() << "\n";
    return 1;
  }
}
