// Thermal images (single-channel 8- or 16-bit, `vkpeople thermal` and the stereo-thermal method)
// and colour images (a dataset's registered colour frames): the readers of sensor_images.cpp.
#include <vkpeople/io.hpp>

#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vkp::fuzz::scratch_file("image.png", vkp::fuzz::input_text(data, size));
  vkp::fuzz::expect_clean([&] { vkp::read_thermal_image(path, 0.01); }, path);
  vkp::fuzz::expect_clean([&] { vkp::read_color_image(path); }, path);
  return 0;
}
