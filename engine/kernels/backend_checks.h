// Argument checks shared by the kernel families' engine/backend_<family>.cpp, so every kernel
// words the same mistake the same way on both backends.
#pragma once
#include <cstddef>
#include <string>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"

namespace vkp::checks {

// b must hold bytes [offset, offset + bytes); written so that no sum can overflow.
inline void require_bytes(const Buffer& b, size_t bytes, const std::string& what, size_t offset = 0) {
  require(offset <= b.size() && bytes <= b.size() - offset,
          what + ": needs " + std::to_string(bytes) + " bytes" +
              (offset != 0 ? " at offset " + std::to_string(offset) : std::string()) + " but the buffer holds " +
              std::to_string(b.size()));
}

inline void check_image_shape(const ImageShape& s, const std::string& kernel) {
  require(s.width > 0 && s.height > 0 && s.width <= kMaxImageSide && s.height <= kMaxImageSide,
          kernel + ": image size must be 1.." + std::to_string(kMaxImageSide) + " per side, got " +
              std::to_string(s.width) + "x" + std::to_string(s.height));
}

}  // namespace vkp::checks
