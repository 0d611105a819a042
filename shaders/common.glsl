// Shared by every kernel. Dispatches larger than maxComputeWorkGroupCount are split by the
// host into several vkCmdDispatch calls; each passes the index of its first invocation in
// `base`, so a kernel's invocation index is gl_GlobalInvocationID.x + base and it returns
// when that index reaches `count`. Every push-constant block starts with these two words.
#define VKP_PUSH_HEADER uint base; uint count;
#define VKP_INVOCATION (gl_GlobalInvocationID.x + pc.base)

// A depth reading is a positive, normal, finite float. Tested on the bits because Vulkan does
// not promise IEEE NaN/Inf/denormal behaviour in float comparisons unless asked for.
bool vkp_is_reading(float z) {
  uint u = floatBitsToUint(z);
  uint e = (u >> 23) & 0xffu;
  return (u >> 31) == 0u && e != 0u && e != 0xffu;
}
