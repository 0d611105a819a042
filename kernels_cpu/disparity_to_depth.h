// Stereo disparity to metric depth, so a stereo head feeds the same depth detectors as a
// depth sensor (engine/geometry/camera.h StereoRig: z = fx * baseline / d).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/block_matching.h"

namespace vkp::cpu {

// depth[p] = fx_baseline * 16 / v as float (fx_baseline rounded to float first, then one float
// multiply and one float divide: what the shader does), 0 where v = 0.
void disparity_to_depth(std::span<const uint16_t> disparity, const DisparityToDepthParams& params,
                        std::span<float> depth, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
