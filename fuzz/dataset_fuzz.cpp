// Datasets written by `vkpeople simulate`, as `vkpeople detect --input DIR` reads one: its
// scenario, camera and truth, then each of its first frames with its time, pose and colour.
// Input: scenario.json, the marker line "--8<--", camera.yml, the marker, truth.json. The folder
// also holds valid 4x3 frames 0 and 1 (000000_depth.png, 000000_color.png, ...) to name.
#include <algorithm>

#include <opencv2/core.hpp>

#include <vkpeople/io.hpp>

#include "engine/io/image_file.h"
#include "fuzz/fuzz_support.h"

namespace {

void write_frame_files() {
  vkp::DepthFrame depth;
  depth.width = 4;
  depth.height = 3;
  depth.depth_m = {1.0f, 1.5f, 2.0f, 2.5f, 0.0f, 3.0f, 1.2f, 1.4f, 1.6f, 1.8f, 2.2f, 2.4f};
  const cv::Mat colour(3, 4, CV_8UC3, cv::Scalar(40, 120, 200));
  for (const char* frame : {"000000", "000001"}) {
    vkp::write_depth_png((vkp::fuzz::scratch_dir() / (std::string(frame) + "_depth.png")).string(), depth);
    vkp::write_image_atomically((vkp::fuzz::scratch_dir() / (std::string(frame) + "_color.png")).string(), colour);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  write_frame_files();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = vkp::fuzz::split_parts(data, size, 3);
  vkp::fuzz::scratch_file("scenario.json", parts[0]);
  vkp::fuzz::scratch_file("camera.yml", parts[1]);
  vkp::fuzz::scratch_file("truth.json", parts[2]);
  const std::string dir = vkp::fuzz::scratch_dir().string();
  vkp::fuzz::expect_clean(
      [&] {
        vkp::open_dataset(dir);
        const vkp::FrameSource frames(dir, std::nullopt);
        for (std::size_t i = 0; i < std::min<std::size_t>(frames.size(), 4); ++i) {
          frames.name(i);
          frames.load_frame(i);
        }
      },
      dir);
  return 0;
}
