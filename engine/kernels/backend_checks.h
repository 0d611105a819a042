// Argument checks shared by the kernel families' engine/backend_<family>.cpp, so every kernel
// words the same mistake the same way on both backends.
#pragma once
#include <cstddef>
#include <string>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"

namespace vkp::checks {

inline void require_bytes(const Buffer& b, size_t bytes, const std::string& what) {
  require(bytes <= b.size(),
          what + ": needs " + std::to_string(bytes) + " bytes but the buffer holds " + std::to_string(b.size()));
}

// 16384 per side keeps pixel counts times any per-pixel factor the image kernels use (16 x 256
// disparities, 8 bytes of background state, census words) inside the uint32 invocation counts
// and loop counters of the shaders.
constexpr int kMaxImageSide = 16384;
inline void check_image_shape(const ImageShape& s, const std::string& kernel) {
  require(s.width > 0 && s.height > 0 && s.width <= kMaxImageSide && s.height <= kMaxImageSide,
          kernel + ": image size must be 1.." + std::to_string(kMaxImageSide) + " per side, got " +
              std::to_string(s.width) + "x" + std::to_string(s.height));
}

}  // namespace vkp::checks
