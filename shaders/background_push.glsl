// The push constants of background_classify and background_update, mirrored by
// BackgroundPush in host/vulkan_backend_background.cpp and explained at BackgroundKernelParams
// (engine/kernels/background_kernels.h). Also the byte and state accessors both share.
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint channels;
  uint k2;
  uint floor2;
  uint shadow_lo;
  uint shadow_hi;
  uint shadow_spread;
  uint shadow_min_mean;
  uint alpha_bg;
  uint alpha_fg;
  uint var_min;
  uint var_max;
} pc;

// (x*256 - mean + 8) >> 4 with an arithmetic shift, as kernels_cpu/background_classify.h.
int background_d4(uint x, uint mean) { return (int(x << 8u) - int(mean) + 8) >> 4; }

bool background_outside(uint x, uint mean, uint var) {
  int d4 = background_d4(x, mean);
  uint d2 = uint(d4 * d4);
  return d2 > max((pc.k2 * var) >> 8u, pc.floor2);
}
