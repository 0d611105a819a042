// Stereo views as `vkpeople disparity --left L --right R` reads them (8-bit grey, or colour made
// grey; any format OpenCV decodes), and a disparity PNG. Input: the left view's bytes, the marker
// line "--8<--", the right view's bytes; without a marker both views are the same file. The
// left view is also read as a disparity PNG.
#include <vkpeople/io.hpp>

#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = vkp::fuzz::split_parts(data, size, 2);
  const bool one_file = parts[1].empty() && parts[0].size() == size;
  const std::string left = vkp::fuzz::scratch_file("left.png", parts[0]);
  const std::string right = one_file ? left : vkp::fuzz::scratch_file("right.png", parts[1]);
  const std::string names = vkp::fuzz::scratch_dir().string();
  vkp::fuzz::expect_clean([&] { vkp::read_stereo_pair(left, right); }, names);
  vkp::fuzz::expect_clean([&] { vkp::read_disparity_png(left); }, names);
  return 0;
}
