// Seed 000's gradient images (METHODS.md A.3): central differences Ii = I(x+1, y) - I(x-1, y)
// and Ij = I(x, y+1) - I(x, y-1) (coordinates clamped to the image) and the magnitude
// floor(sqrt(Ii^2 + Ij^2)), kept in one of two planes by orientation: `vertical` where
// |Ij| <= |Ii| (the orientation atan(Ij / Ii) within +-pi/4: vertical edges, what the pose
// templates match), `horizontal` elsewhere (the head and shoulder edges where asc keypoints sit).
// The other plane is 0 there. With a mask, both planes are 0 at pixels whose 3x3 neighbourhood
// (clamped) holds no mask pixel: the gradient of the foreground and its outline only, what the
// seed's "procedures applied only to the extracted foreground regions" leave. Integer
// throughout, so both backends agree bit for bit.
#pragma once
#include <cstdint>
#include <span>

#include <vkpeople/frames.hpp>

#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

// image: shape.pixels() bytes; mask: empty (the whole image) or shape.pixels() bytes (nonzero =
// foreground); vertical, horizontal: shape.pixels() uint16 each.
void edge_gradients(std::span<const uint8_t> image, std::span<const uint8_t> mask, const ImageShape& shape,
                    std::span<uint16_t> vertical, std::span<uint16_t> horizontal, ThreadPool* pool = nullptr);

// floor(sqrt(v)) exactly, for v < 2^24.
uint32_t integer_sqrt(uint32_t v);

}  // namespace vkp::cpu
