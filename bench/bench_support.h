// What every benchmark program shares: the backends under test, named, and each one's copy
// bandwidth, measured once before the benchmarks so kernels can be reported as a fraction of it.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "engine/kernels/backend.h"

namespace vkp::bench {

struct BenchBackend {
  std::string label;  // "cpu" or "vulkan"
  std::unique_ptr<Backend> backend;
  double copy_gbps = 0;  // bytes read + written per second by copy_buffer, 1e9 units
};

// The CPU backend, and the Vulkan backend when a device is present.
std::vector<BenchBackend>& backends();
BenchBackend* find_backend(const std::string& label);

// Median wall time of one recorded frame of copy_buffer over `bytes`, in GB/s (read + write).
double measure_copy_gbps(Backend& backend, size_t bytes, int runs);

}  // namespace vkp::bench
