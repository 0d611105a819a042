// stereo_depth --left L.png --right R.png --out DEPTH.png --max-disparity N
//              (--camera CAM.yml | --fx PX --baseline M) [--method bm|sgm] [--backend auto|cpu|vulkan]
// A rectified stereo pair to a 16-bit depth PNG in millimetres: the left view's disparity d
// (StereoMatcher), then z = fx * baseline / d per pixel, 0 where there is no match.
#include <iostream>
#include <optional>
#include <string>

#include <vkpeople/vkpeople.hpp>

namespace {

struct Args {
  std::string left, right, out, camera;
  int max_disparity = 64;
  std::optional<double> fx, baseline_m;
  vkp::StereoMethod method = vkp::StereoMethod::BlockMatching;
  vkp::BackendKind backend = vkp::BackendKind::Auto;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw vkp::Error(flag + ": needs a value");
    const std::string v = argv[++i];
    if (flag == "--left") a.left = v;
    else if (flag == "--right") a.right = v;
    else if (flag == "--out") a.out = v;
    else if (flag == "--camera") a.camera = v;
    else if (flag == "--max-disparity") a.max_disparity = std::stoi(v);
    else if (flag == "--fx") a.fx = std::stod(v);
    else if (flag == "--baseline") a.baseline_m = std::stod(v);
    else if (flag == "--method" && (v == "bm" || v == "sgm"))
      a.method = v == "sgm" ? vkp::StereoMethod::Sgm : vkp::StereoMethod::BlockMatching;
    else if (flag == "--backend" && (v == "auto" || v == "cpu" || v == "vulkan"))
      a.backend = v == "cpu" ? vkp::BackendKind::Cpu : v == "vulkan" ? vkp::BackendKind::Vulkan : vkp::BackendKind::Auto;
    else throw vkp::Error(flag + " " + v + ": unknown option (see the top of stereo_depth.cpp)");
  }
  if (a.left.empty() || a.right.empty() || a.out.empty()) throw vkp::Error("--left, --right and --out are required");
  return a;
}

// fx (pixels) * baseline (metres), from the camera file's stereo section or the two flags.
double fx_baseline(const Args& a) {
  if (!a.camera.empty()) {
    const vkp::CameraSetup setup = vkp::read_camera_setup(a.camera);
    if (!setup.stereo) throw vkp::Error(a.camera + ": the camera file has no stereo section (baseline)");
    return setup.stereo->left.intrinsics().fx * setup.stereo->baseline_m;
  }
  if (!a.fx || !a.baseline_m || *a.fx <= 0 || *a.baseline_m <= 0)
    throw vkp::Error("--camera, or --fx and --baseline (both positive), are required");
  return *a.fx * *a.baseline_m;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args args = parse(argc, argv);
    const double fb = fx_baseline(args);
    const vkp::StereoPair pair = vkp::read_stereo_pair(args.left, args.right);

    vkp::StereoParams params;
    params.backend = vkp::create_backend(args.backend).backend;
    params.max_disparity = args.max_disparity;
    auto matcher = vkp::StereoMatcher::create(args.method, params);
    const vkp::DisparityMap disparity = matcher->compute(pair.left, pair.right);

    vkp::DepthFrame depth;
    depth.width = disparity.shape.width;
    depth.height = disparity.shape.height;
    depth.depth_m.resize(disparity.values.size(), 0.0f);
    size_t valid = 0;
    for (size_t i = 0; i < disparity.values.size(); ++i) {
      const double d = disparity.values[i] / static_cast<double>(vkp::kDisparityScale);
      if (d > 0) depth.depth_m[i] = static_cast<float>(fb / d), ++valid;
    }
    vkp::write_depth_png(args.out, depth);
    std::cout << args.out << ": " << depth.width << "x" << depth.height << ", " << valid << " pixels with a depth ("
              << vkp::to_string(matcher->method()) << " on " << matcher->backend().description << ")\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "stereo_depth: " << e.what() << "\n";
    return 1;
  }
}
