// Organized PCD clouds (ascii, binary, binary_compressed), as `vkpeople detect` reads one without a
// camera file: parsed from memory, made a depth frame, and the camera recovered from its points.
#include <vkpeople/io.hpp>

#include "engine/geometry/intrinsics_recovery.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.pcd";
  const std::string bytes = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean(
      [&] {
        const vkp::OrganizedCloud cloud = vkp::parse_pcd(bytes, name);
        vkp::depth_from_cloud(cloud);
        vkp::recover_intrinsics(cloud);
      },
      name);
  return 0;
}
