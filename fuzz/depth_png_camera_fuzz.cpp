// A 16-bit depth PNG with its camera file, as `vkpeople detect --input D.png --camera C.yml` reads
// them. Input: the camera file's text, the marker line "--8<--", then the PNG's bytes.
#include <vkpeople/io.hpp>

#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = vkp::fuzz::split_parts(data, size, 2);
  const std::string camera = vkp::fuzz::scratch_file("camera.yml", parts[0]);
  const std::string depth = vkp::fuzz::scratch_file("depth.png", parts[1]);
  vkp::fuzz::expect_clean([&] { vkp::load_depth_frame(depth, camera); }, vkp::fuzz::scratch_dir().string());
  return 0;
}
