// Speck removal on a foreground mask (DespeckleParams, engine/kernels/background_kernels.h):
// dst = kLabelForeground where src is kLabelForeground and at least min_neighbours of its 8
// neighbours inside the image are too; 0 elsewhere (shadow and background bytes included).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/background_kernels.h"

namespace vkp::cpu {

void mask_despeckle(std::span<const uint8_t> src, const DespeckleParams& p, std::span<uint8_t> dst, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
