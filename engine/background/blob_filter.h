// Removal of small foreground blobs, a host step shared by both backends: the masks come back
// to the host anyway (to be written or handed to block matching's foreground mode), an
// 8-connected flood fill over a 640x480 mask takes about a millisecond, and a device version
// (label propagation) needs a data-dependent number of passes with a read-back to stop.
#pragma once
#include <cstdint>
#include <span>

#include "engine/kernels/image_layout.h"

namespace vkp {

// Clears (to 0) every 8-connected blob of kLabelForeground pixels with fewer than min_area
// pixels; other pixels are left as they are. Returns the number of blobs kept.
int remove_small_blobs(std::span<uint8_t> mask, ImageShape shape, int min_area);

}  // namespace vkp
