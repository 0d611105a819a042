// Frame lists (a .json whose "frames" name each frame's depth and camera files, docs/formats.md),
// as `vkpeople detect --input LIST.json` reads one: the list itself, then each of its first
// frames loaded with its camera setup. The list's folder holds a valid 4x3 frame to name:
// depth.png, cloud.pcd and camera.yml.
#include <algorithm>

#include <vkpeople/io.hpp>

#include "fuzz/fuzz_support.h"

namespace {

void write_frame_files() {
  const vkp::Intrinsics camera{3.5, 3.5, 1.5, 1.0, 4, 3};
  vkp::write_camera_file((vkp::fuzz::scratch_dir() / "camera.yml").string(), camera);
  vkp::DepthFrame depth;
  depth.width = camera.width;
  depth.height = camera.height;
  depth.depth_m = {1.0f, 1.5f, 2.0f, 2.5f, 0.0f, 3.0f, 1.2f, 1.4f, 1.6f, 1.8f, 2.2f, 2.4f};
  vkp::write_depth_png((vkp::fuzz::scratch_dir() / "depth.png").string(), depth);
  vkp::OrganizedCloud cloud;
  cloud.width = camera.width;
  cloud.height = camera.height;
  for (int v = 0; v < cloud.height; ++v)
    for (int u = 0; u < cloud.width; ++u) {
      const float z = depth.depth_m[static_cast<std::size_t>(v) * cloud.width + u] + 0.5f;
      cloud.x.push_back(static_cast<float>((u - camera.cx) * z / camera.fx));
      cloud.y.push_back(static_cast<float>((v - camera.cy) * z / camera.fy));
      cloud.z.push_back(z);
    }
  vkp::write_pcd((vkp::fuzz::scratch_dir() / "cloud.pcd").string(), cloud, vkp::PcdEncoding::Binary);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  write_frame_files();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string list = vkp::fuzz::scratch_file("list.json", vkp::fuzz::input_text(data, size));
  vkp::fuzz::expect_clean(
      [&] {
        const vkp::FrameSource frames(list, std::nullopt);
        for (std::size_t i = 0; i < std::min<std::size_t>(frames.size(), 4); ++i) {
          frames.name(i);
          frames.time_s(i);
          frames.load_frame(i);
        }
      },
      vkp::fuzz::scratch_dir().string());
  return 0;
}
