// Camera files alone (OpenCV FileStorage, which picks YAML, JSON or XML by the first bytes), read
// as every command reads --camera: the whole setup with its optional sections.
#include <vkpeople/io.hpp>

#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vkp::fuzz::scratch_file("camera.yml", vkp::fuzz::input_text(data, size));
  vkp::fuzz::expect_clean([&] { vkp::read_camera_setup(path); }, path);
  return 0;
}
